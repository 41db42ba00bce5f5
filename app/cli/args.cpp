#include "cli/args.h"

#include <cctype>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace seeker::cli {

bool Args::parse(const std::vector<std::string>& argv, const std::vector<OptionSpec>& spec, std::string& error) {
    bool onlyPositional = false;
    for (size_t i = 0; i < argv.size(); ++i) {
        const std::string& a = argv[i];
        if (onlyPositional || a.size() < 2 || a[0] != '-') {
            positional_.push_back(a);
            continue;
        }
        if (a == "--") {
            onlyPositional = true;
            continue;
        }
        std::string name = a, inlineValue;
        bool hasInline = false;
        if (a.rfind("--", 0) == 0) {
            auto eq = a.find('=');
            if (eq != std::string::npos) {
                name = a.substr(0, eq);
                inlineValue = a.substr(eq + 1);
                hasInline = true;
            }
        }
        const OptionSpec* found = nullptr;
        for (const auto& s : spec)
            if (s.name == name || (!s.shortName.empty() && s.shortName == name)) found = &s;
        if (!found) {
            error = "unknown option " + name;
            return false;
        }
        if (!found->takesValue) {
            if (hasInline) {
                error = found->name + " takes no value";
                return false;
            }
            flags_.insert(found->name);
            continue;
        }
        if (hasInline) {
            values_[found->name] = inlineValue;
        } else {
            if (i + 1 >= argv.size()) {
                error = found->name + " needs a value";
                return false;
            }
            values_[found->name] = argv[++i];
        }
    }
    return true;
}

std::optional<std::string> Args::value(const std::string& name) const {
    auto it = values_.find(name);
    if (it == values_.end()) return std::nullopt;
    return it->second;
}

bool parseRunId(const std::string& s, int64_t& id) {
    errno = 0;
    char* end = nullptr;
    const long long v = std::strtoll(s.c_str(), &end, 10);
    if (s.empty() || *end || errno == ERANGE || v <= 0 || !std::isdigit(static_cast<unsigned char>(s[0]))) return false;
    id = v;
    return true;
}

bool Args::integer(const std::string& name, long long& out, long long lo, long long hi, std::string& error) const {
    auto v = value(name);
    if (!v) return true;
    errno = 0;
    char* end = nullptr;
    long long x = std::strtoll(v->c_str(), &end, 10);
    if (v->empty() || *end || errno == ERANGE || x < lo || x > hi) {
        // Unbounded here (the settings' own check names the range): say only what was wrong.
        const bool any = lo <= -std::numeric_limits<long long>::max() && hi == std::numeric_limits<long long>::max();
        error = name + " must be an integer" + (any ? "" : " from " + std::to_string(lo) + " to " + std::to_string(hi)) + ", got '" + *v + "'";
        return false;
    }
    out = x;
    return true;
}

bool Args::unsignedInt(const std::string& name, unsigned long long& out, std::string& error) const {
    auto v = value(name);
    if (!v) return true;
    errno = 0;
    char* end = nullptr;
    if (v->empty() || (*v)[0] == '-') {
        error = name + " must be a non-negative integer, got '" + *v + "'";
        return false;
    }
    unsigned long long x = std::strtoull(v->c_str(), &end, 10);
    if (*end || errno == ERANGE) {
        error = name + " must be a non-negative integer, got '" + *v + "'";
        return false;
    }
    // The results database stores seeds as signed 64-bit integers: keep them below 2^63.
    if (x > 9223372036854775807ull) {
        error = name + " must be below 2^63 (9223372036854775808), got '" + *v + "'";
        return false;
    }
    out = x;
    return true;
}

bool Args::number(const std::string& name, double& out, std::string& error) const {
    auto v = value(name);
    if (!v) return true;
    char* end = nullptr;
    double x = std::strtod(v->c_str(), &end);
    if (v->empty() || *end || !std::isfinite(x)) {
        error = name + " must be a finite number, got '" + *v + "'";
        return false;
    }
    out = x;
    return true;
}

}  // namespace seeker::cli
