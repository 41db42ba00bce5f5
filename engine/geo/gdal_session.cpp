#include "geo/gdal_session.h"

#include <cpl_error.h>
#include <gdal.h>

#include <mutex>

namespace seeker::gdal {

void registerDrivers() {
    static std::once_flag once;
    std::call_once(once, [] { GDALAllRegister(); });
}

QuietErrors::QuietErrors() {
    CPLPushErrorHandler(CPLQuietErrorHandler);
    CPLErrorReset();
}

QuietErrors::~QuietErrors() { CPLPopErrorHandler(); }

std::string lastError(const std::string& fallback) {
    const char* m = CPLGetLastErrorMsg();
    return m && *m ? std::string(m) : fallback;
}

}  // namespace seeker::gdal
