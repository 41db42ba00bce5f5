#pragma once
// GDAL for the geo library's readers: drivers registered once per process, and its messages
// collected instead of printed (the last explains a failure).
#include <string>
#include <vector>

namespace seeker::gdal {

void registerDrivers();

// While it lives (on this thread), GDAL prints nothing; the failures it reports are kept, also
// those it then reads past and clears (an unknown CRS in a GeoJSON file).
class QuietErrors {
public:
    QuietErrors();
    ~QuietErrors();
    QuietErrors(const QuietErrors&) = delete;
    QuietErrors& operator=(const QuietErrors&) = delete;
    const std::vector<std::string>& failures() const { return failures_; }

private:
    std::vector<std::string> failures_;
};

// GDAL's last message, or fallback when it gave none.
std::string lastError(const std::string& fallback);

}  // namespace seeker::gdal
