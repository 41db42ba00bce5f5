#pragma once
// A small, strict argument parser: every command declares its options, anything else
// is a usage error (exit 2) that says what was wrong.
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace seeker::cli {

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitUsage = 2;

struct OptionSpec {
    std::string name;       // "--episodes"
    std::string shortName;  // "-o" or empty
    bool takesValue = true;
};

class Args {
public:
    // Parses argv[first..]; on error returns false with a message.
    bool parse(const std::vector<std::string>& argv, const std::vector<OptionSpec>& spec, std::string& error);

    const std::vector<std::string>& positional() const { return positional_; }
    bool has(const std::string& name) const { return values_.count(name) || flags_.count(name); }
    std::optional<std::string> value(const std::string& name) const;
    // Typed reads with validation; on failure, error is set and false returned.
    bool integer(const std::string& name, long long& out, long long lo, long long hi, std::string& error) const;
    bool unsignedInt(const std::string& name, unsigned long long& out, std::string& error) const;
    bool number(const std::string& name, double& out, std::string& error) const;

private:
    std::vector<std::string> positional_;
    std::map<std::string, std::string> values_;
    std::set<std::string> flags_;
};

// A run id as the user typed it: 1 .. 2^63 - 1, digits only (no overflow to the largest id).
bool parseRunId(const std::string& s, int64_t& id);

}  // namespace seeker::cli
