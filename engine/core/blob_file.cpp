#include "core/blob_file.h"

#include <array>
#include <cstring>

namespace seeker {

namespace {

constexpr size_t kMagicSize = 8;
constexpr uint64_t kMaxHeaderBytes = 16u << 20;

std::array<uint32_t, 256> makeCrcTable() {
    std::array<uint32_t, 256> t{};
    for (uint32_t n = 0; n < 256; ++n) {
        uint32_t c = n;
        for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
        t[n] = c;
    }
    return t;
}

uint64_t readLe(std::string_view b, size_t at, int bytes) {
    uint64_t v = 0;
    for (int k = bytes - 1; k >= 0; --k) v = (v << 8) | uint8_t(b[at + size_t(k)]);
    return v;
}

void writeLe(std::string& out, uint64_t v, int bytes) {
    for (int k = 0; k < bytes; ++k) out.push_back(char((v >> (8 * k)) & 0xFF));
}

const char* typeName(BlobType t) { return t == BlobType::F32 ? "f32" : "u8"; }
size_t typeSize(BlobType t) { return t == BlobType::F32 ? 4 : 1; }

}  // namespace

// Fuzzing builds skip the checksums (the libFuzzer convention), so that mutated inputs reach
// the header and the checkpoint reader behind them instead of stopping here.
#ifdef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
constexpr bool kVerifyChecksums = false;
#else
constexpr bool kVerifyChecksums = true;
#endif

uint32_t crc32(std::string_view data) {
    static const std::array<uint32_t, 256> table = makeCrcTable();
    uint32_t c = 0xFFFFFFFFu;
    for (char ch : data) c = table[(c ^ uint8_t(ch)) & 0xFF] ^ (c >> 8);
    return c ^ 0xFFFFFFFFu;
}

void BlobFileWriter::addF32(const std::string& name, const float* data, size_t count) {
    static_assert(sizeof(float) == 4, "f32 blobs are IEEE single precision");
    entries_.push_back({name, BlobType::F32, std::string(reinterpret_cast<const char*>(data), count * 4)});
}

void BlobFileWriter::addU8(const std::string& name, const uint8_t* data, size_t count) {
    entries_.push_back({name, BlobType::U8, std::string(reinterpret_cast<const char*>(data), count)});
}

std::string BlobFileWriter::finish(std::string_view magic, nlohmann::json header) const {
    nlohmann::json table = nlohmann::json::array();
    uint64_t offset = 0;
    for (const Entry& e : entries_) {
        table.push_back({{"name", e.name}, {"type", typeName(e.type)}, {"offset", offset}, {"bytes", e.bytes.size()}, {"crc32", crc32(e.bytes)}});
        offset += e.bytes.size();
    }
    header["blobs"] = table;
    const std::string text = header.dump();
    std::string out(magic.substr(0, kMagicSize));
    out.resize(kMagicSize, '\0');
    writeLe(out, text.size(), 8);
    out += text;
    writeLe(out, crc32(text), 4);
    out.reserve(out.size() + offset);
    for (const Entry& e : entries_) out += e.bytes;
    return out;
}

bool BlobFile::parseHead(std::string_view b, uint64_t fileSize, std::string_view magic, std::string& why) {
    header_ = nlohmann::json();
    entries_.clear();
    read_.clear();
    if (b.size() < kMagicSize + 12 || b.substr(0, magic.size()) != magic) return why = "it does not begin as this kind of file", false;
    const uint64_t headerBytes = readLe(b, kMagicSize, 8);
    if (headerBytes > kMaxHeaderBytes || headerBytes > fileSize - kMagicSize - 12 || headerBytes > b.size() - kMagicSize - 12)
        return why = "its header is cut short", false;
    const std::string_view text = b.substr(kMagicSize + 8, size_t(headerBytes));
    if (kVerifyChecksums && readLe(b, kMagicSize + 8 + size_t(headerBytes), 4) != crc32(text)) return why = "its header fails its checksum", false;
    nlohmann::json h = nlohmann::json::parse(text, nullptr, false);
    if (!h.is_object()) return why = "its header is not a JSON object", false;
    const auto table = h.find("blobs");
    if (table == h.end() || !table->is_array()) return why = "its header has no table of contents", false;
    dataStart_ = kMagicSize + 12 + headerBytes;
    const uint64_t dataSize = fileSize - dataStart_;
    uint64_t end = 0;
    for (const auto& e : *table) {
        const auto name = e.is_object() ? e.find("name") : e.end();
        if (!e.is_object() || name == e.end() || !name->is_string()) return why = "its table of contents is malformed", false;
        const std::string n = name->get<std::string>();
        auto field = [&](const char* key, uint64_t& v) {
            const auto f = e.find(key);
            if (f == e.end() || !f->is_number_unsigned()) return false;
            v = f->get<uint64_t>();
            return true;
        };
        uint64_t offset = 0, bytes = 0, crc = 0;
        const auto type = e.find("type");
        if (!field("offset", offset) || !field("bytes", bytes) || !field("crc32", crc) || type == e.end() || !type->is_string())
            return why = "the table entry of '" + n + "' is malformed", false;
        const BlobType t = type->get<std::string>() == "f32" ? BlobType::F32 : BlobType::U8;
        if (type->get<std::string>() != typeName(t)) return why = "'" + n + "' has an unknown type", false;
        if (bytes % typeSize(t) != 0) return why = "'" + n + "' holds a partial element", false;
        if (offset > dataSize || bytes > dataSize - offset) return why = "'" + n + "' lies past the end of the file (cut short?)", false;
        if (!entries_.emplace(n, Entry{t, offset, bytes, uint32_t(crc)}).second) return why = "'" + n + "' appears twice", false;
        end = std::max(end, offset + bytes);
    }
    if (end != dataSize) return why = "it has " + std::to_string(dataSize - end) + " bytes beyond its last array", false;
    h.erase("blobs");
    header_ = std::move(h);
    return true;
}

bool BlobFile::parse(std::string_view b, std::string_view magic, std::string& why) {
    file_ = nullptr;
    bytes_ = {};
    if (!parseHead(b, b.size(), magic, why)) return false;
    for (const auto& [name, e] : entries_) {
        if (kVerifyChecksums && crc32(b.substr(size_t(dataStart_ + e.offset), size_t(e.bytes))) != e.crc) {
            why = "'" + name + "' fails its checksum";  // before the entries (and name) go
            header_ = nlohmann::json();
            entries_.clear();
            return false;
        }
    }
    bytes_ = b;
    return true;
}

bool BlobFile::parseHeaderOf(const InputFile& file, std::string_view magic, std::string& why) {
    file_ = nullptr;
    bytes_ = {};
    std::string head;
    if (Status st = file.readAt(0, kMagicSize + 8, head); !st) return why = st.error, false;
    // The header as long as it says it is, when that is not more than a header may be (parseHead
    // then says so).
    const uint64_t headerBytes = head.size() == kMagicSize + 8 ? readLe(head, kMagicSize, 8) : 0;
    const uint64_t headBytes = kMagicSize + 12 + (headerBytes <= kMaxHeaderBytes ? headerBytes : 0);
    if (Status st = file.readAt(0, size_t(headBytes), head); !st) return why = st.error, false;
    if (!parseHead(head, file.size(), magic, why)) return false;
    file_ = &file;
    return true;
}

bool BlobFile::get(const std::string& name, BlobType type, size_t count, std::string_view& out, std::string& why) const {
    const auto it = entries_.find(name);
    if (it == entries_.end()) return why = "it has no \"" + name + "\"", false;
    const Entry& e = it->second;
    const size_t have = size_t(e.bytes / typeSize(e.type));
    if (e.type != type || have != count)
        return why = "its \"" + name + "\" has " + std::to_string(have) + " " + typeName(e.type) + " values where " + std::to_string(count) + " " +
                     typeName(type) + " belong",
               false;
    if (!file_) {
        out = bytes_.substr(size_t(dataStart_ + e.offset), size_t(e.bytes));
        return true;
    }
    auto cached = read_.find(name);
    if (cached == read_.end()) {
        std::string content;
        if (Status st = file_->readAt(dataStart_ + e.offset, size_t(e.bytes), content); !st) return why = "'" + name + "' " + st.error, false;
        if (content.size() != e.bytes) return why = "'" + name + "' lies past the end of the file (cut short while it was read?)", false;
        if (kVerifyChecksums && crc32(content) != e.crc) return why = "'" + name + "' fails its checksum", false;
        cached = read_.emplace(name, std::move(content)).first;
    }
    out = cached->second;
    return true;
}

}  // namespace seeker
