#pragma once
// Numbers in messages: the shortest "%g" form that reads back as the same number (1, 0.25,
// 1e+06, 180.0001), as a file's author wrote them.
#include <cstdio>
#include <cstdlib>
#include <string>

namespace seeker {

inline std::string fmtNumber(double v) {
    char buf[32];
    // The fewest significant digits (6 at least) that give the number back: 180.0001 stays
    // 180.0001 where "%g" alone would say 180.
    for (int digits = 6; digits <= 17; ++digits) {
        std::snprintf(buf, sizeof buf, "%.*g", digits, v);
        if (std::strtod(buf, nullptr) == v) break;
    }
    return buf;
}

}  // namespace seeker
