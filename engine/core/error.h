#pragma once
// The engine's result of an operation that can fail: success, or what kind of failure (so a
// caller can act on it: wait and retry when busy, ask for space, point at the input) with the
// sentence for the user (what and where). The kinds are an enum table with their names
// (kErrorKindNames), as the Python module's SeekerError.kind reports them.
#include <iosfwd>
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
    Denied,    // the permissions forbid it (a file this user may not read, a folder it may not write)
    Count
};
extern const char* const kErrorKindNames[int(ErrorKind::Count)];  // "bad-input", "not-found", ...
inline const char* errorKindName(ErrorKind k) { return kErrorKindNames[int(k)]; }

// The kind an operating-system error number stands for: ENOENT not-found, ENOSPC/EDQUOT/EFBIG
// no-space, EROFS read-only, EACCES/EPERM denied, EBUSY/EAGAIN/ETXTBSY busy, the rest io.
ErrorKind errnoKind(int err);

struct Status {
    bool ok = true;
    std::string error;                     // the sentence, when !ok
    ErrorKind kind = ErrorKind::Internal;  // when !ok
    static Status failure(std::string e, ErrorKind k = ErrorKind::Internal) { return {false, std::move(e), k}; }
    // A failure of the operating system's call: the sentence followed by strerror(err) and the
    // kind errnoKind(err).
    static Status fromErrno(const std::string& sentence, int err);
    explicit operator bool() const { return ok; }
    // The same failure with "where: " before its sentence (a file's name); success unchanged.
    Status at(const std::string& where) const { return ok ? *this : Status{false, where + ": " + error, kind}; }
};

// "ok", or the sentence followed by " [kind]" (for logs and test messages).
std::ostream& operator<<(std::ostream& o, const Status& s);

}  // namespace seeker
