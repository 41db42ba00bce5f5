// The one writer of every output and the reader of every input: special files are refused,
// symbolic links followed, protected files left alone, FIFOs never waited on (issue 16, 1 and 7).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <tuple>

#include "core/file_io.h"
#include "store/store.h"
#include "scenario_io/scenario_io.h"
#include "test_util.h"

using namespace seeker;
using namespace seeker::test;

namespace {
std::string slurp(const std::string& p) {
    std::ifstream f(p);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}
bool isRegular(const std::string& p) {
    struct stat st {};
    return ::lstat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}
}  // namespace

TEST(Outputs, ARegularFileIsReplacedKeepingItsPermissions) {
    TempDir d;
    const std::string p = d.path + "/out.txt";
    std::string err;
    ASSERT_TRUE(writeFileAtomic(p, "one", err)) << err;
    ::chmod(p.c_str(), 0600);
    ASSERT_TRUE(writeFileAtomic(p, "two", err)) << err;
    EXPECT_EQ(slurp(p), "two");
    struct stat st {};
    ::stat(p.c_str(), &st);
    EXPECT_EQ(st.st_mode & 0777, 0600u);
}

TEST(Outputs, ASymlinkIsFollowedAndItsTargetReplaced) {
    TempDir d;
    const std::string target = d.path + "/real.svg", link = d.path + "/link.svg";
    std::string err;
    ASSERT_TRUE(writeFileAtomic(target, "old", err));
    ASSERT_EQ(::symlink(target.c_str(), link.c_str()), 0);
    ASSERT_TRUE(writeFileAtomic(link, "new", err)) << err;
    struct stat st {};
    ASSERT_EQ(::lstat(link.c_str(), &st), 0);
    EXPECT_TRUE(S_ISLNK(st.st_mode)) << "the link itself was replaced";
    EXPECT_EQ(slurp(target), "new");
    // A link to nowhere is refused, nothing created.
    const std::string dangling = d.path + "/dangling.svg";
    ASSERT_EQ(::symlink((d.path + "/missing/x.svg").c_str(), dangling.c_str()), 0);
    EXPECT_FALSE(writeFileAtomic(dangling, "x", err));
    EXPECT_NE(err.find("symbolic link to a missing file"), std::string::npos) << err;
}

TEST(Outputs, SpecialFilesAreRefusedAndLeftAsTheyAre) {
    TempDir d;
    std::string err;
    const std::string fifo = d.path + "/fifo";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
    EXPECT_FALSE(writeFileAtomic(fifo, "x", err));
    EXPECT_NE(err.find("FIFO"), std::string::npos) << err;
    struct stat st {};
    ::lstat(fifo.c_str(), &st);
    EXPECT_TRUE(S_ISFIFO(st.st_mode));
    EXPECT_FALSE(writeFileAtomic(d.path, "x", err));
    EXPECT_NE(err.find("directory"), std::string::npos) << err;
    EXPECT_FALSE(writeFileAtomic("/dev/null", "x", err));
    EXPECT_NE(err.find("device"), std::string::npos) << err;
    ::lstat("/dev/null", &st);
    EXPECT_TRUE(S_ISCHR(st.st_mode));
    if (::geteuid() == 0) {  // mknod needs root (CI runs as root)
        const std::string dev = d.path + "/null";
        ASSERT_EQ(::mknod(dev.c_str(), S_IFCHR | 0666, makedev(1, 3)), 0);
        EXPECT_FALSE(writeFileAtomic(dev, "x", err));
        ::lstat(dev.c_str(), &st);
        EXPECT_TRUE(S_ISCHR(st.st_mode)) << "the device was replaced by a file";
    }
    // Nothing left behind beside them.
    EXPECT_FALSE(isRegular(fifo + ".tmp-" + std::to_string(::getpid())));
}

TEST(Outputs, AProtectedFileIsNotReplacedEvenByRoot) {
    TempDir d;
    const std::string p = d.path + "/protected.json";
    std::string err;
    ASSERT_TRUE(writeFileAtomic(p, "keep", err));
    ::chmod(p.c_str(), 0444);
    EXPECT_FALSE(writeFileAtomic(p, "lost", err));
    EXPECT_NE(err.find("not writable by you"), std::string::npos) << err;
    EXPECT_EQ(slurp(p), "keep");
}

TEST(Inputs, AFifoIsRefusedWithoutWaitingForAWriter) {
    TempDir d;
    const std::string fifo = d.path + "/scenario.json";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
    const auto t0 = std::chrono::steady_clock::now();
    auto r = loadScenarioFile(fifo);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.errors.front().str().find("FIFO"), std::string::npos) << r.errors.front().str();
    std::string out, err;
    EXPECT_FALSE(readFileLimited("/dev/zero", 1 << 20, out, err));
    EXPECT_NE(err.find("device"), std::string::npos) << err;
}

#include "oracle/dijkstra_planner.h"
#include "eval/trajectories.h"

namespace {
// A one-episode trajectory file of env1 flown by dijkstra, with one field replaced.
std::string trajectoryWith(const std::string& field, const std::string& value) {
    Environment env(loadShipped("env1.json"));
    DijkstraPlanner p(env);
    EvalConfig c;
    c.episodes = 1;
    c.keepTraces = true;
    const EvalResult r = evaluate(env, p, c);
    auto j = nlohmann::json::parse(trajectoriesToText(env.scenario(), {trajectoryFromEpisode("dijkstra", r.episodes[0])}));
    j["episodes"][0][field] = nlohmann::json::parse(value);
    return j.dump();
}
}  // namespace

TEST(Trajectories, StepsAndCountsMustBeWhatAnEpisodeCanHold) {
    EXPECT_TRUE(parseTrajectories(trajectoryWith("obstacle_hits", "0"), "t.json").ok());
    for (const auto& [field, value, message] : std::vector<std::tuple<std::string, std::string, std::string>>{
             {"visited_step", R"(["x", 1, 2])", "visited_step[0]: must be a step from 0 to"},
             {"visited_step", "[-2, 1, 2]", "visited_step[0]: must be a step from 0 to"},
             {"visited_step", "[1, 1, 99999]", "visited_step[2]: must be a step from 0 to"},
             {"obstacle_hits", "-3", "obstacle_hits: must be a count from 0 to"},
             {"obstacle_hits", "\"many\"", "obstacle_hits: must be a count from 0 to"},
             {"hit_steps", "[0]", "hit_steps[0]: must be a step from 1 to"},
             {"hit_steps", "{}", "hit_steps: must be an array of steps"}}) {
        auto r = parseTrajectories(trajectoryWith(field, value), "t.json");
        ASSERT_FALSE(r.ok()) << field << " = " << value;
        EXPECT_NE(r.errors.front().str().find(message), std::string::npos) << r.errors.front().str();
    }
}

TEST(Scenario, AbsurdSensorScalesAreRefused) {
    auto r = parseScenario(R"({"format": "seeker-scenario", "version": 2, "sensing": {"k": 1e308}})", "k.json");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.errors.front().str().find("sensing.k: must be > 0 and <= 1e+06"), std::string::npos) << r.errors.front().str();
}

TEST(Dijkstra, ExactOrderSaysWhenItFallsBackToGreedy) {
    DijkstraConfig c;
    c.exactOrder = true;
    Environment three(loadShipped("env3.json")), twelve(loadShipped("env3-targets-12.json"));
    EXPECT_EQ(DijkstraPlanner(three, c).name(), "dijkstra-exact");
    EXPECT_EQ(DijkstraPlanner(twelve, c).name(), "dijkstra-exact (greedy above 8 targets)");
    EXPECT_EQ(DijkstraPlanner(three).name(), "dijkstra");
}

// A read-only folder is refused for every output, root included (docs/quality.md): root's
// override of permissions is not used to write where the owner protected a folder.
TEST(Outputs, AReadOnlyFolderIsRefusedEvenForRoot) {
    TempDir dir;
    const std::string ro = dir.path + "/ro";
    ASSERT_EQ(::mkdir(ro.c_str(), 0555), 0);
    std::string err;
    EXPECT_FALSE(writeFileAtomic(ro + "/out.json", "{}", err));
    EXPECT_NE(err.find("ro"), std::string::npos) << err;
    EXPECT_FALSE(checkOutputWritable(ro + "/out.json", err));
    EXPECT_NE(outputFolderProblem(ro + "/x"), "");
    struct stat st {};
    EXPECT_NE(::stat((ro + "/out.json").c_str(), &st), 0);  // nothing written
    EXPECT_EQ(outputFolderProblem(dir.path + "/x"), "");
    auto store = Store::open(ro + "/seeker.db", Store::Mode::ReadWrite, err);
    EXPECT_EQ(store, nullptr);
    EXPECT_NE(err.find("read-only"), std::string::npos) << err;
    ::chmod(ro.c_str(), 0755);
}
