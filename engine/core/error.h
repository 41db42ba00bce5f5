#pragma once
// The engine's result of an operation that can fail: success, or what kind of failure (so a
// caller can act on it: wait and retry when busy, ask for space, point at the input) with the
// sentence for the user (what and where). The kinds are an enum table with their names
// (kErrorKindNames), as the Python module's SeekerError.kind reports them.
#include <string>

namespace seeker {

enum class ErrorKind : int {
    BadInput,     // the input breaks a rule (a file's field, an argument)
    NotFound,     // no such file, run or entry
    Damaged,      // a file or database that is not what it claims (checksums, format)
    NoSpace,      // the disk or a size limit is full
    ReadOnly,     // the file, folder or database cannot be written
    Busy,         // another program holds it (a lock); trying again later may succeed
    Io,           // the operating system could not read or write
    Unsupported,  // a newer format or a kind this build does not know
    Cancelled,
    Internal,  // a broken promise inside Seeker
    Count
};
extern const char* const kErrorKindNames[int(ErrorKind::Count)];  // "bad-input", "not-found", ...
inline const char* errorKindName(ErrorKind k) { return kErrorKindNames[int(k)]; }

struct Status {
    bool ok = true;
    std::string error;                     // the sentence, when !ok
    ErrorKind kind = ErrorKind::Internal;  // when !ok
    static Status failure(std::string e, ErrorKind k = ErrorKind::Internal) { return {false, std::move(e), k}; }
    explicit operator bool() const { return ok; }
};

}  // namespace seeker
