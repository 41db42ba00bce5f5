// Where Seeker finds its shipped files and puts the user's own (engine/core/install_paths.h).
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "core/install_paths.h"

using namespace seeker;

namespace {
// Sets an environment variable for one scope, then puts back what was there.
struct ScopedEnv {
    std::string name;
    bool had = false;
    std::string old;
    ScopedEnv(const char* n, const char* value) : name(n) {
        if (const char* v = std::getenv(n)) had = true, old = v;
        if (value)
            ::setenv(n, value, 1);
        else
            ::unsetenv(n);
    }
    ~ScopedEnv() {
        if (had)
            ::setenv(name.c_str(), old.c_str(), 1);
        else
            ::unsetenv(name.c_str());
    }
};
}  // namespace

// Policies and checkpoints follow the XDG Base Directory variables (the generalist's checkpoint
// went to ~/.cache whatever XDG_CACHE_HOME said, policies loose into $HOME).
TEST(UserFolders, FollowXdgAndIgnoreRelativeValues) {
    ScopedEnv home("HOME", "/home/pilot");
    {
        ScopedEnv data("XDG_DATA_HOME", "/srv/data"), cache("XDG_CACHE_HOME", "/srv/cache");
        EXPECT_EQ(userFolder(UserFolder::Data), "/srv/data/seeker");
        EXPECT_EQ(userFolder(UserFolder::Policies), "/srv/data/seeker/policies");
        EXPECT_EQ(userFolder(UserFolder::TrainingCache), "/srv/cache/seeker-train");
    }
    ScopedEnv data("XDG_DATA_HOME", "relative/data"), cache("XDG_CACHE_HOME", nullptr);
    EXPECT_EQ(userFolder(UserFolder::Data), "/home/pilot/.local/share/seeker");
    EXPECT_EQ(userFolder(UserFolder::TrainingCache), "/home/pilot/.cache/seeker-train");
}
