#pragma once
// A strict JSON reader that remembers where every value stood, so that a semantic error
// found later ("obstacles[3].radius: must be > 0") can still point at line and column.
// nlohmann::json does the representation; this does the parsing with limits of its own:
// nesting depth, duplicate keys, numbers out of double range, control bytes in strings.
#include <nlohmann/json.hpp>

#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "core/diagnostic.h"

namespace seeker {

struct TextPos {
    int line = 1;
    int column = 1;
};

struct JsonDocument {
    nlohmann::json root;
    // Field path ("", "world.width", "obstacles[2].center") -> where its value starts.
    std::unordered_map<std::string, TextPos> positions;

    // The position of path, or of its nearest ancestor that the text contains.
    TextPos locate(const std::string& path) const;
};

struct JsonLimits {
    int maxDepth = 64;
    size_t maxStringBytes = 1 << 20;
};

// Parses text; on failure returns false and fills error (file left empty for the caller).
bool parseJson(std::string_view text, JsonDocument& doc, Diagnostic& error, const JsonLimits& limits = {});

// Gives each diagnostic the file label and the line and column of its field path.
void placeDiagnostics(std::vector<Diagnostic>& ds, const JsonDocument& doc, const std::string& label);

// "a.b" + "c" -> "a.b.c"; "" + "c" -> "c"; "a" + 3 -> "a[3]".
std::string jsonPathJoin(const std::string& parent, const std::string& key);
// A seed: an integer from 0 to 2^63 - 1, what the results database stores (signed or unsigned in
// the document); false otherwise.
bool jsonSeed(const nlohmann::json& v, uint64_t& out);
// j[key] when j is an object holding a string there, else `otherwise`: for the checks that
// compare a field ("format") and must not throw when a crafted file gives it another type.
std::string jsonStringField(const nlohmann::json& j, const char* key, const std::string& otherwise = "");
std::string jsonPathIndex(const std::string& parent, size_t index);

}  // namespace seeker
