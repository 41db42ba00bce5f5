#include "test_util.h"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace seeker::test {

TempDir::TempDir() {
    char tmpl[] = "/tmp/seeker-test-XXXXXX";
    if (!mkdtemp(tmpl)) throw std::runtime_error("mkdtemp failed");
    path = tmpl;
}

TempDir::~TempDir() {
    std::error_code ec;
    std::filesystem::permissions(path, std::filesystem::perms::owner_all, ec);
    std::filesystem::remove_all(path, ec);
}

}  // namespace seeker::test
