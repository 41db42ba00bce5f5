#include "core/install_paths.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>

namespace seeker {

namespace {

std::string executableDirectory() {
    char exe[4096];
    const ssize_t n = ::readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (n <= 0) return {};
    exe[n] = 0;
    std::string dir(exe);
    return dir.substr(0, dir.rfind('/'));
}

bool isDirectory(const std::string& p) {
    struct stat st {};
    return ::stat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

}  // namespace

std::string shippedDirectory(ShippedData what) {
    if (what == ShippedData::Scenarios)
        if (const char* env = std::getenv("SEEKER_SCENARIO_DIR"); env && *env) return env;
    const char* installed = what == ShippedData::Scenarios ? "scenarios" : what == ShippedData::Policies ? "policies" : "docs";
    const char* source = what == ShippedData::Scenarios ? "scenarios" : what == ShippedData::Policies ? "resources/policies" : "docs";
    const std::string exe = executableDirectory();
    if (!exe.empty()) {
        const std::string dir = exe + "/../share/seeker/" + installed;
        if (isDirectory(dir)) return dir;
    }
    return std::string(SEEKER_SOURCE_DIR) + "/" + source;
}

std::string shippedGeneralistPolicy() { return shippedDirectory(ShippedData::Policies) + "/generalist.policy"; }

std::string userFolder(UserFolder which) {
    auto base = [](const char* var, const char* fallback) {
        const char* v = std::getenv(var);
        if (v && *v == '/') return std::string(v);
        const char* home = std::getenv("HOME");
        return std::string(home && *home ? home : "/tmp") + fallback;
    };
    switch (which) {
        case UserFolder::Data: return base("XDG_DATA_HOME", "/.local/share") + "/seeker";
        case UserFolder::Policies: return base("XDG_DATA_HOME", "/.local/share") + "/seeker/policies";
        default: return base("XDG_CACHE_HOME", "/.cache") + "/seeker-train";
    }
}

}  // namespace seeker
