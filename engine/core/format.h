#pragma once
// Numbers in messages: the shortest "%g" form that reads back as the same number (1, 0.25,
// 1e+06, 180.0001), as a file's author wrote them.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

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

// A duration for progress lines and ETAs: "42s", "3m07s", "1h05m"; "?" when unknown (negative,
// not finite or over a hundred days). The pre-flight checks word theirs for a plan's reader.
inline std::string durationText(double seconds) {
    if (!(seconds >= 0) || seconds > 1e7) return "?";
    const long t = long(seconds + 0.5);
    char buf[32];
    if (t >= 3600)
        std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t % 3600) / 60);
    else if (t >= 60)
        std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
    else
        std::snprintf(buf, sizeof buf, "%lds", t);
    return buf;
}

// A number JSON cannot hold, in the words Seeker's files and database store it as: "nan", "inf"
// or "-inf" (for a finite number, "nan": callers write finite numbers as numbers).
inline const char* nonFiniteWord(double v) { return v == v && v > 0 ? "inf" : v == v && v < 0 ? "-inf" : "nan"; }

// Items in words for a message: "a", "a or b", "a, b or c" ("and" in place of "or" on request).
inline std::string wordList(const std::vector<std::string>& items, const char* last = "or") {
    std::string out;
    for (size_t i = 0; i < items.size(); ++i)
        out += (i == 0 ? std::string() : i + 1 == items.size() ? std::string(" ") + last + " " : std::string(", ")) + items[i];
    return out;
}

}  // namespace seeker
