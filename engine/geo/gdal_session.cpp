#include "geo/gdal_session.h"

#include <cpl_error.h>
#include <gdal.h>

#include <mutex>

namespace seeker::gdal {

void registerDrivers() {
    static std::once_flag once;
    std::call_once(once, [] { GDALAllRegister(); });
}

namespace {
void keepFailures(CPLErr kind, CPLErrorNum, const char* message) {
    if (kind < CE_Failure) return;
    auto* kept = static_cast<std::vector<std::string>*>(CPLGetErrorHandlerUserData());
    if (kept && kept->size() < 100) kept->push_back(message ? message : "");
}
}  // namespace

QuietErrors::QuietErrors() {
    CPLPushErrorHandlerEx(keepFailures, &failures_);
    CPLErrorReset();
}

QuietErrors::~QuietErrors() { CPLPopErrorHandler(); }

std::string lastError(const std::string& fallback) {
    const char* m = CPLGetLastErrorMsg();
    return m && *m ? std::string(m) : fallback;
}

}  // namespace seeker::gdal
