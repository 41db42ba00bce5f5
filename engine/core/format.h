#pragma once
// Numbers in messages: the shortest "%g" form (1, 0.25, 1e+06), as a file's author wrote them.
#include <cstdio>
#include <string>

namespace seeker {

inline std::string fmtNumber(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

}  // namespace seeker
