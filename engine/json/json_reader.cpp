#include "json/json_reader.h"

#include <cerrno>
#include <cstdint>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace seeker {

bool jsonSeed(const nlohmann::json& v, uint64_t& out) {
    if (v.is_number_unsigned()) return v.get<uint64_t>() <= uint64_t(INT64_MAX) && (out = v.get<uint64_t>(), true);
    if (v.is_number_integer() && v.get<int64_t>() >= 0) return out = uint64_t(v.get<int64_t>()), true;
    return false;
}

std::string jsonPathJoin(const std::string& parent, const std::string& key) { return parent.empty() ? key : parent + "." + key; }

std::string jsonStringField(const nlohmann::json& j, const char* key, const std::string& otherwise) {
    if (!j.is_object()) return otherwise;
    const auto it = j.find(key);
    return it != j.end() && it->is_string() ? it->get<std::string>() : otherwise;
}

std::string jsonPathIndex(const std::string& parent, size_t index) { return parent + "[" + std::to_string(index) + "]"; }

void placeDiagnostics(std::vector<Diagnostic>& ds, const JsonDocument& doc, const std::string& label) {
    for (auto& d : ds) {
        d.file = label;
        const bool written = doc.positions.count(d.path) > 0;
        const TextPos p = doc.locate(!written && !d.related.empty() ? d.related : d.path);
        d.line = p.line;
        d.column = p.column;
    }
}

TextPos JsonDocument::locate(const std::string& path) const {
    std::string p = path;
    while (true) {
        auto it = positions.find(p);
        if (it != positions.end()) return it->second;
        if (p.empty()) return {};
        size_t cut = p.find_last_of(".[");
        p = cut == std::string::npos ? std::string() : p.substr(0, cut);
    }
}

namespace {

struct ParseFailure {
    TextPos pos;
    std::string message;
};

class Parser {
public:
    Parser(std::string_view text, JsonDocument& doc, const JsonLimits& limits) : s_(text), doc_(doc), limits_(limits) {}

    void run() {
        // A UTF-8 byte order mark, as some editors write, is skipped (RFC 8259 8.1 allows it);
        // columns on the first line count from after it, as editors show them.
        if (s_.substr(0, 3) == "\xEF\xBB\xBF") i_ = lineStart_ = 3;
        if (s_.substr(0, 2) == "\xFF\xFE" || s_.substr(0, 2) == "\xFE\xFF") fail("the file is UTF-16: save it as UTF-8");
        skipWs();
        if (i_ >= s_.size()) fail("empty input: expected a JSON document");
        doc_.root = value("", 0);
        skipWs();
        if (i_ < s_.size()) fail("unexpected " + describe(i_) + " after the end of the document");
    }

private:
    [[noreturn]] void fail(const std::string& msg) { throw ParseFailure{pos(), msg}; }
    [[noreturn]] void failAt(TextPos p, const std::string& msg) { throw ParseFailure{p, msg}; }

    TextPos pos() const { return {line_, int(i_ - lineStart_) + 1}; }

    std::string describe(size_t at) const {
        if (at >= s_.size()) return "end of input";
        unsigned char c = static_cast<unsigned char>(s_[at]);
        char buf[32];
        if (c >= 0x20 && c < 0x7f)
            std::snprintf(buf, sizeof buf, "'%c'", c);
        else
            std::snprintf(buf, sizeof buf, "byte 0x%02x", c);
        return buf;
    }

    void advance() {
        if (s_[i_] == '\n') {
            ++line_;
            lineStart_ = i_ + 1;
        }
        ++i_;
    }

    void skipWs() {
        while (i_ < s_.size()) {
            char c = s_[i_];
            if (c == ' ' || c == '\t' || c == '\r' || c == '\n')
                advance();
            else
                break;
        }
    }

    void expectLiteral(const char* lit) {
        for (const char* p = lit; *p; ++p) {
            if (i_ >= s_.size() || s_[i_] != *p) fail(std::string("invalid literal, expected '") + lit + "'");
            advance();
        }
    }

    nlohmann::json value(const std::string& path, int depth) {
        if (depth > limits_.maxDepth) fail("nesting deeper than " + std::to_string(limits_.maxDepth) + " levels");
        skipWs();
        doc_.positions[path] = pos();
        if (i_ >= s_.size()) fail("unexpected end of input, expected a value");
        char c = s_[i_];
        switch (c) {
            case '{': return object(path, depth);
            case '[': return array(path, depth);
            case '"': return nlohmann::json(string());
            case 't': expectLiteral("true"); return true;
            case 'f': expectLiteral("false"); return false;
            case 'n': expectLiteral("null"); return nullptr;
            default:
                if (c == '-' || (c >= '0' && c <= '9')) return number();
                fail("unexpected " + describe(i_) + ", expected a value");
        }
    }

    nlohmann::json object(const std::string& path, int depth) {
        nlohmann::json obj = nlohmann::json::object();
        advance();  // {
        skipWs();
        if (i_ < s_.size() && s_[i_] == '}') {
            advance();
            return obj;
        }
        while (true) {
            skipWs();
            if (i_ >= s_.size() || s_[i_] != '"') fail("unexpected " + describe(i_) + ", expected a field name in quotes");
            TextPos keyPos = pos();
            std::string key = string();
            if (obj.contains(key)) failAt(keyPos, "duplicate field \"" + key + "\"");
            skipWs();
            if (i_ >= s_.size() || s_[i_] != ':') fail("unexpected " + describe(i_) + ", expected ':'");
            advance();
            obj[key] = value(jsonPathJoin(path, key), depth + 1);
            skipWs();
            if (i_ < s_.size() && s_[i_] == ',') {
                advance();
                continue;
            }
            if (i_ < s_.size() && s_[i_] == '}') {
                advance();
                return obj;
            }
            fail("unexpected " + describe(i_) + ", expected ',' or '}'");
        }
    }

    nlohmann::json array(const std::string& path, int depth) {
        nlohmann::json arr = nlohmann::json::array();
        advance();  // [
        skipWs();
        if (i_ < s_.size() && s_[i_] == ']') {
            advance();
            return arr;
        }
        while (true) {
            arr.push_back(value(jsonPathIndex(path, arr.size()), depth + 1));
            skipWs();
            if (i_ < s_.size() && s_[i_] == ',') {
                advance();
                continue;
            }
            if (i_ < s_.size() && s_[i_] == ']') {
                advance();
                return arr;
            }
            fail("unexpected " + describe(i_) + ", expected ',' or ']'");
        }
    }

    static int hexValue(char c) {
        if (c >= '0' && c <= '9') return c - '0';
        if (c >= 'a' && c <= 'f') return c - 'a' + 10;
        if (c >= 'A' && c <= 'F') return c - 'A' + 10;
        return -1;
    }

    uint32_t hex4() {
        uint32_t v = 0;
        for (int k = 0; k < 4; ++k) {
            if (i_ >= s_.size() || hexValue(s_[i_]) < 0) fail("invalid \\u escape");
            v = v * 16 + uint32_t(hexValue(s_[i_]));
            advance();
        }
        return v;
    }

    static void appendUtf8(std::string& out, uint32_t cp) {
        if (cp < 0x80) {
            out += char(cp);
        } else if (cp < 0x800) {
            out += char(0xC0 | (cp >> 6));
            out += char(0x80 | (cp & 0x3F));
        } else if (cp < 0x10000) {
            out += char(0xE0 | (cp >> 12));
            out += char(0x80 | ((cp >> 6) & 0x3F));
            out += char(0x80 | (cp & 0x3F));
        } else {
            out += char(0xF0 | (cp >> 18));
            out += char(0x80 | ((cp >> 12) & 0x3F));
            out += char(0x80 | ((cp >> 6) & 0x3F));
            out += char(0x80 | (cp & 0x3F));
        }
    }

    // Length of a valid UTF-8 sequence starting at i_, or 0 (RFC 3629, 4: no lead byte above
    // 0xF4, no overlong form, no surrogate, nothing past U+10FFFF; nlohmann::json refuses to
    // write anything else, so nothing else may be read).
    size_t utf8Length() const {
        auto b = [&](size_t k) { return static_cast<unsigned char>(s_[i_ + k]); };
        const unsigned char c = b(0);
        const size_t n = c >= 0xC2 && c <= 0xDF ? 2 : c >= 0xE0 && c <= 0xEF ? 3 : c >= 0xF0 && c <= 0xF4 ? 4 : 0;
        if (n == 0 || i_ + n > s_.size()) return 0;
        // The second byte's range depends on the first; the others are 0x80 to 0xBF.
        const unsigned char lo = c == 0xE0 ? 0xA0 : c == 0xF0 ? 0x90 : 0x80;
        const unsigned char hi = c == 0xED ? 0x9F : c == 0xF4 ? 0x8F : 0xBF;
        if (b(1) < lo || b(1) > hi) return 0;
        for (size_t k = 2; k < n; ++k)
            if ((b(k) & 0xC0) != 0x80) return 0;
        return n;
    }

    std::string string() {
        TextPos start = pos();
        advance();  // "
        std::string out;
        while (true) {
            if (i_ >= s_.size()) failAt(start, "unterminated string");
            unsigned char c = static_cast<unsigned char>(s_[i_]);
            if (c == '"') {
                advance();
                return out;
            }
            if (out.size() > limits_.maxStringBytes) failAt(start, "string longer than the limit");
            if (c < 0x20) fail("control " + describe(i_) + " inside a string");
            if (c == '\\') {
                advance();
                if (i_ >= s_.size()) failAt(start, "unterminated string");
                char e = s_[i_];
                advance();
                switch (e) {
                    case '"': out += '"'; break;
                    case '\\': out += '\\'; break;
                    case '/': out += '/'; break;
                    case 'b': out += '\b'; break;
                    case 'f': out += '\f'; break;
                    case 'n': out += '\n'; break;
                    case 'r': out += '\r'; break;
                    case 't': out += '\t'; break;
                    case 'u': {
                        uint32_t cp = hex4();
                        if (cp >= 0xD800 && cp < 0xDC00) {
                            if (i_ + 1 >= s_.size() || s_[i_] != '\\' || s_[i_ + 1] != 'u') fail("unpaired surrogate in \\u escape");
                            advance();
                            advance();
                            uint32_t lo = hex4();
                            if (lo < 0xDC00 || lo >= 0xE000) fail("unpaired surrogate in \\u escape");
                            cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
                        } else if (cp >= 0xDC00 && cp < 0xE000) {
                            fail("unpaired surrogate in \\u escape");
                        }
                        appendUtf8(out, cp);
                        break;
                    }
                    default: fail("invalid escape sequence");
                }
                continue;
            }
            if (c < 0x80) {
                out += char(c);
                advance();
                continue;
            }
            size_t n = utf8Length();
            if (n == 0) fail("invalid UTF-8 " + describe(i_) + " inside a string");
            out.append(s_.substr(i_, n));
            i_ += n;  // multi-byte characters count as one column
            lineStart_ += n - 1;
        }
    }

    nlohmann::json number() {
        TextPos start = pos();
        size_t b = i_;
        bool isInt = true;
        if (s_[i_] == '-') advance();
        if (i_ >= s_.size() || !(s_[i_] >= '0' && s_[i_] <= '9')) failAt(start, "invalid number");
        if (s_[i_] == '0') {
            advance();
        } else {
            while (i_ < s_.size() && s_[i_] >= '0' && s_[i_] <= '9') advance();
        }
        if (i_ < s_.size() && s_[i_] == '.') {
            isInt = false;
            advance();
            if (i_ >= s_.size() || !(s_[i_] >= '0' && s_[i_] <= '9')) failAt(start, "invalid number: digits expected after '.'");
            while (i_ < s_.size() && s_[i_] >= '0' && s_[i_] <= '9') advance();
        }
        if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E')) {
            isInt = false;
            advance();
            if (i_ < s_.size() && (s_[i_] == '+' || s_[i_] == '-')) advance();
            if (i_ >= s_.size() || !(s_[i_] >= '0' && s_[i_] <= '9')) failAt(start, "invalid number: digits expected in the exponent");
            while (i_ < s_.size() && s_[i_] >= '0' && s_[i_] <= '9') advance();
        }
        std::string text(s_.substr(b, i_ - b));
        if (isInt && text.size() < 19) return nlohmann::json(std::strtoll(text.c_str(), nullptr, 10));
        errno = 0;
        if (isInt && text[0] != '-') {
            // Up to 2^64 - 1 stays an exact integer (a seed of 2^60 was read as a double and refused).
            const unsigned long long u = std::strtoull(text.c_str(), nullptr, 10);
            if (errno != ERANGE) return nlohmann::json(uint64_t(u));
            errno = 0;
        }
        double v = std::strtod(text.c_str(), nullptr);
        if (!std::isfinite(v) || errno == ERANGE) {
            if (std::isfinite(v) && std::fabs(v) < 1.0) return nlohmann::json(0.0);  // underflow: harmless
            failAt(start, "number " + text + " is out of range");
        }
        return nlohmann::json(v);
    }

    std::string_view s_;
    JsonDocument& doc_;
    const JsonLimits& limits_;
    size_t i_ = 0;
    int line_ = 1;
    size_t lineStart_ = 0;
};

}  // namespace

bool parseJson(std::string_view text, JsonDocument& doc, Diagnostic& error, const JsonLimits& limits) {
    doc = JsonDocument{};
    try {
        Parser(text, doc, limits).run();
        return true;
    } catch (const ParseFailure& f) {
        error = Diagnostic{};
        error.line = f.pos.line;
        error.column = f.pos.column;
        error.message = f.message;
        doc = JsonDocument{};
        return false;
    }
}

}  // namespace seeker
