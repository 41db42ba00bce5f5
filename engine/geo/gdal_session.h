#pragma once
// GDAL for the geo library's readers: drivers registered once per process, and its messages
// collected instead of printed (the last explains a failure).
#include <string>

namespace seeker::gdal {

void registerDrivers();

class QuietErrors {
public:
    QuietErrors();
    ~QuietErrors();
    QuietErrors(const QuietErrors&) = delete;
    QuietErrors& operator=(const QuietErrors&) = delete;
};

// GDAL's last message, or fallback when it gave none.
std::string lastError(const std::string& fallback);

}  // namespace seeker::gdal
