#include "core/error.h"

namespace seeker {

const char* const kErrorKindNames[int(ErrorKind::Count)] = {"bad-input", "not-found", "damaged",     "no-space",  "read-only",
                                                            "busy",      "io",        "unsupported", "cancelled", "internal"};

}  // namespace seeker
