#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"

namespace seeker {

// One problem found in an input, located as precisely as the input allows:
// "env9.json:14:7: error: obstacles[3].radius: must be > 0".
struct Diagnostic {
    std::string file;  // as the user named it; empty for in-memory input
    int line = 0;      // 1-based; 0 when unknown
    int column = 0;    // 1-based; 0 when unknown
    std::string path;  // field path such as "obstacles[3].radius"; empty for syntax errors
    std::string message;
    // Where to point when path itself is not written in the file (a default value):
    // e.g. "uav.start: lies inside obstacles[3]" points at obstacles[3].
    std::string related;

    std::string str() const {
        std::string s = file.empty() ? std::string("<input>") : file;
        if (line > 0) s += ":" + std::to_string(line) + ":" + std::to_string(column);
        s += ": error: ";
        if (!path.empty()) s += path + ": ";
        return s + message;
    }
};

// An expected outcome (bad input) is a value, not an exception: OMPL's status style. kind says
// what sort of failure it is: bad-input when the content breaks a rule (the diagnostics point at
// it), the file's own kind (not-found, denied, ...) when it could not be read.
template <class T> struct Loaded {
    std::optional<T> value;
    std::vector<Diagnostic> errors;
    ErrorKind kind = ErrorKind::BadInput;  // when !ok()
    bool ok() const { return value.has_value() && errors.empty(); }
    // The failure as the engine's one error value: every diagnostic's line, and the kind.
    Status status() const {
        if (ok()) return {};
        std::string text;
        for (const Diagnostic& d : errors) text += (text.empty() ? "" : "\n") + d.str();
        return Status::failure(text.empty() ? "could not be loaded" : text, kind);
    }
};

// A load that failed before parsing (the file could not be read): one diagnostic naming it, and
// the read's kind.
template <class T> Loaded<T> loadFailure(const std::string& file, const Status& why) {
    Loaded<T> out;
    Diagnostic d;
    d.file = file;
    d.message = why.error;
    out.errors.push_back(std::move(d));
    out.kind = why.kind;
    return out;
}

}  // namespace seeker
