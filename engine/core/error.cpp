#include "core/error.h"

#include <cerrno>
#include <cstring>
#include <ostream>

namespace seeker {

const char* const kErrorKindNames[int(ErrorKind::Count)] = {"bad-input", "not-found",   "damaged",   "no-space", "read-only", "busy",
                                                            "io",        "unsupported", "cancelled", "internal", "denied"};

ErrorKind errnoKind(int err) {
    switch (err) {
        case ENOENT:
        case ENOTDIR: return ErrorKind::NotFound;
        case ENOSPC:
        case EDQUOT:
        case EFBIG: return ErrorKind::NoSpace;
        case EROFS: return ErrorKind::ReadOnly;
        case EACCES:
        case EPERM: return ErrorKind::Denied;
        case EBUSY:
        case EAGAIN:
        case ETXTBSY: return ErrorKind::Busy;
        default: return ErrorKind::Io;
    }
}

std::ostream& operator<<(std::ostream& o, const Status& s) { return s.ok ? o << "ok" : o << s.error << " [" << errorKindName(s.kind) << "]"; }

Status Status::fromErrno(const std::string& sentence, int err) { return failure(sentence + std::strerror(err), errnoKind(err)); }

}  // namespace seeker
