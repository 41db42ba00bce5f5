// The one writer of every output and the reader of every input: special files are refused,
// symbolic links followed, protected files left alone, FIFOs never waited on (issue 16, 1 and 7).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <tuple>

#include "core/file_io.h"
#include "fs_faults.h"
#include "store/store.h"
#include "env/environment.h"
#include "scenario_io/scenario_io.h"
#include "scenario_io/validate.h"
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
    Status err;
    ASSERT_TRUE(err = writeFileAtomic(p, "one")) << err;
    ::chmod(p.c_str(), 0600);
    ASSERT_TRUE(err = writeFileAtomic(p, "two")) << err;
    EXPECT_EQ(slurp(p), "two");
    struct stat st {};
    ::stat(p.c_str(), &st);
    EXPECT_EQ(st.st_mode & 0777, 0600u);
}

TEST(Outputs, ASymlinkIsFollowedAndItsTargetReplaced) {
    TempDir d;
    const std::string target = d.path + "/real.svg", link = d.path + "/link.svg";
    Status err;
    ASSERT_TRUE(err = writeFileAtomic(target, "old"));
    ASSERT_EQ(::symlink(target.c_str(), link.c_str()), 0);
    ASSERT_TRUE(err = writeFileAtomic(link, "new")) << err;
    struct stat st {};
    ASSERT_EQ(::lstat(link.c_str(), &st), 0);
    EXPECT_TRUE(S_ISLNK(st.st_mode)) << "the link itself was replaced";
    EXPECT_EQ(slurp(target), "new");
    // A link to nowhere is refused, nothing created.
    const std::string dangling = d.path + "/dangling.svg";
    ASSERT_EQ(::symlink((d.path + "/missing/x.svg").c_str(), dangling.c_str()), 0);
    EXPECT_FALSE(err = writeFileAtomic(dangling, "x"));
    EXPECT_NE(err.error.find("symbolic link to a missing file"), std::string::npos) << err;
    EXPECT_EQ(err.kind, ErrorKind::NotFound) << err;
}

TEST(Outputs, SpecialFilesAreRefusedAndLeftAsTheyAre) {
    TempDir d;
    Status err;
    const std::string fifo = d.path + "/fifo";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
    EXPECT_FALSE(err = writeFileAtomic(fifo, "x"));
    EXPECT_NE(err.error.find("FIFO"), std::string::npos) << err;
    EXPECT_EQ(err.kind, ErrorKind::BadInput) << err;
    struct stat st {};
    ::lstat(fifo.c_str(), &st);
    EXPECT_TRUE(S_ISFIFO(st.st_mode));
    EXPECT_FALSE(err = writeFileAtomic(d.path, "x"));
    EXPECT_NE(err.error.find("directory"), std::string::npos) << err;
    EXPECT_FALSE(err = writeFileAtomic("/dev/null", "x"));
    EXPECT_NE(err.error.find("device"), std::string::npos) << err;
    ::lstat("/dev/null", &st);
    EXPECT_TRUE(S_ISCHR(st.st_mode));
    if (::geteuid() == 0) {  // mknod needs root (CI runs as root)
        const std::string dev = d.path + "/null";
        ASSERT_EQ(::mknod(dev.c_str(), S_IFCHR | 0666, makedev(1, 3)), 0);
        EXPECT_FALSE(err = writeFileAtomic(dev, "x"));
        ::lstat(dev.c_str(), &st);
        EXPECT_TRUE(S_ISCHR(st.st_mode)) << "the device was replaced by a file";
    }
    // Nothing left behind beside them.
    EXPECT_FALSE(isRegular(fifo + ".tmp-" + std::to_string(::getpid())));
}

TEST(Outputs, AProtectedFileIsNotReplacedEvenByRoot) {
    TempDir d;
    const std::string p = d.path + "/protected.json";
    Status err;
    ASSERT_TRUE(err = writeFileAtomic(p, "keep"));
    ::chmod(p.c_str(), 0444);
    EXPECT_FALSE(err = writeFileAtomic(p, "lost"));
    EXPECT_NE(err.error.find("not writable by you"), std::string::npos) << err;
    EXPECT_EQ(err.kind, ErrorKind::Denied) << err;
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
    std::string out;
    Status err;
    EXPECT_FALSE(err = readFileLimited("/dev/zero", 1 << 20, out));
    EXPECT_NE(err.error.find("device"), std::string::npos) << err;
    EXPECT_EQ(err.kind, ErrorKind::BadInput) << err;
    err = readFileLimited(d.path + "/missing.json", 1 << 20, out);
    EXPECT_EQ(err.kind, ErrorKind::NotFound) << err;
    EXPECT_EQ(loadScenarioFile(d.path + "/missing.json").kind, ErrorKind::NotFound);
    EXPECT_EQ(loadScenarioFile(fifo).kind, ErrorKind::BadInput);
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

// Numbers that overflowed training's rewards to -inf ("diverged at update 1") are refused by range.
TEST(Scenario, RewardsThatWouldOverflowAreRefused) {
    for (const auto& [field, path] :
         std::vector<std::pair<std::string, std::string>>{{R"("sensing": {"d0": 1e-300})", "sensing.d0"},
                                                          {R"("reward": {"chi": 1e308})", "reward.chi"},
                                                          {R"("reward": {"boundary_factor": 1e308})", "reward.boundary_factor"},
                                                          {R"("reward": {"visit_bonus": 1e300})", "reward.visit_bonus"}}) {
        auto r = parseScenario(R"({"format": "seeker-scenario", "version": 2, )" + field + "}", "r.json");
        ASSERT_FALSE(r.ok()) << field;
        EXPECT_EQ(r.errors.front().path, path) << r.errors.front().str();
    }
    // The largest accepted values give finite rewards at every distance.
    Scenario s = loadShipped("env1.json");
    s.sensing.d0 = 1e-3;
    s.sensing.k = 1e6;
    s.reward.chi = 1e6;
    s.reward.boundaryFactor = 1e3;
    ASSERT_TRUE(validateScenario(s, 2).empty());
    Environment env(s);
    env.reset(1);
    for (int k = 0; k < 50 && !env.done(); ++k) EXPECT_TRUE(std::isfinite(env.step(Action{1.0, 0.3 * k}).reward)) << k;
}

TEST(Dijkstra, ExactOrderSaysWhenItFallsBackToGreedy) {
    DijkstraConfig c;
    c.exactOrder = true;
    Environment three(loadShipped("env3.json")), twelve(loadShipped("env3-targets-12.json"));
    EXPECT_EQ(DijkstraPlanner(three, c).name(), "dijkstra-exact");
    EXPECT_EQ(DijkstraPlanner(twelve, c).name(), "dijkstra-exact (greedy above 8 targets)");
    EXPECT_EQ(DijkstraPlanner(three).name(), "dijkstra");
    // On a large world the exact order keeps within its work budget (before: 121 s per episode on
    // 500 x 500 with 8 targets, and still silent after 420 s on 2 000 x 2 000).
    Scenario wide = loadShipped("env3-targets-8.json");
    wide.world.width = wide.world.height = 500;
    Environment big(wide);
    DijkstraPlanner p(big, c);
    EXPECT_EQ(p.name(), "dijkstra-exact (greedy above 4 targets)");
    big.reset(1);
    p.beginEpisode(1);
    wide.world.width = wide.world.height = 120;
    EXPECT_EQ(DijkstraPlanner(Environment(wide), c).name(), "dijkstra-exact");
}

// A read-only folder is refused for every output, root included (docs/quality.md): root's
// override of permissions is not used to write where the owner protected a folder.
TEST(Outputs, AReadOnlyFolderIsRefusedEvenForRoot) {
    TempDir dir;
    const std::string ro = dir.path + "/ro";
    ASSERT_EQ(::mkdir(ro.c_str(), 0555), 0);
    Status err = writeFileAtomic(ro + "/out.json", "{}");
    EXPECT_FALSE(err);
    EXPECT_NE(err.error.find("ro"), std::string::npos) << err;
    EXPECT_EQ(err.kind, ErrorKind::Denied) << err;
    EXPECT_FALSE(checkOutputWritable(ro + "/out.json"));
    EXPECT_FALSE(checkOutputFolder(ro + "/x"));
    struct stat st {};
    EXPECT_NE(::stat((ro + "/out.json").c_str(), &st), 0);  // nothing written
    EXPECT_TRUE(checkOutputFolder(dir.path + "/x"));
    EXPECT_EQ(checkOutputFolder(dir.path + "/missing/x").kind, ErrorKind::NotFound);
    auto store = Store::open(ro + "/seeker.db", Store::Mode::ReadWrite, err);
    EXPECT_EQ(store, nullptr);
    EXPECT_NE(err.error.find("read-only"), std::string::npos) << err;
    EXPECT_EQ(err.kind, ErrorKind::ReadOnly) << err;
    ::chmod(ro.c_str(), 0755);
}

// The engine's one error value: each kind has its name (the Python module's SeekerError.kind),
// and an operating system's error number says which kind a failed read or write is.
TEST(Errors, EveryKindHasANameAndEveryErrnoAKind) {
    std::set<std::string> names;
    for (int k = 0; k < int(ErrorKind::Count); ++k) {
        const std::string n = errorKindName(ErrorKind(k));
        EXPECT_FALSE(n.empty());
        EXPECT_TRUE(names.insert(n).second) << n << " twice";
    }
    EXPECT_EQ(errnoKind(ENOENT), ErrorKind::NotFound);
    EXPECT_EQ(errnoKind(ENOSPC), ErrorKind::NoSpace);
    EXPECT_EQ(errnoKind(EFBIG), ErrorKind::NoSpace);
    EXPECT_EQ(errnoKind(EROFS), ErrorKind::ReadOnly);
    EXPECT_EQ(errnoKind(EACCES), ErrorKind::Denied);
    EXPECT_EQ(errnoKind(EAGAIN), ErrorKind::Busy);
    EXPECT_EQ(errnoKind(EIO), ErrorKind::Io);
    const Status s = Status::fromErrno("write failed: ", ENOSPC);
    EXPECT_FALSE(s);
    EXPECT_EQ(s.kind, ErrorKind::NoSpace);
    EXPECT_EQ(s.error, std::string("write failed: ") + std::strerror(ENOSPC));
    EXPECT_EQ(s.at("out.json").error, "out.json: " + s.error);
    EXPECT_EQ(s.at("out.json").kind, ErrorKind::NoSpace);
    EXPECT_TRUE(Status{}.at("out.json"));
    EXPECT_EQ(Status{}.at("out.json").error, "");
    std::ostringstream o;
    o << s;
    EXPECT_EQ(o.str(), s.error + " [no-space]");
}

TEST(Errors, AFullDiskIsReportedAsNoSpaceAndTheOldFileKept) {
    TempDir d;
    const std::string p = d.path + "/big.json";
    ASSERT_TRUE(writeFileAtomic(p, "old"));
    Status st;
    {
        test::FileSizeCap cap(1024);
        st = writeFileAtomic(p, std::string(1 << 16, 'x'));
    }
    ASSERT_FALSE(st);
    EXPECT_EQ(st.kind, ErrorKind::NoSpace) << st;
    EXPECT_EQ(slurp(p), "old");
    // The writer of scenarios names the file and keeps the kind.
    {
        test::FileSizeCap cap(64);
        st = saveScenarioFile(p, loadShipped("env1.json"));
    }
    EXPECT_EQ(st.kind, ErrorKind::NoSpace) << st;
    EXPECT_EQ(st.error.rfind(p + ": ", 0), 0u) << st;
}

// A long job's lock on its output (core/file_io.h, lockOutputFile): a second holder of the same
// file is refused, by its own name or through a symbolic link to it (to a file there: the writers
// refuse a link to a missing one before they lock), with what to do; another file, or the same
// one once the first lock is gone, is not.
TEST(Outputs, AnOutputsLockRefusesASecondHolderOfThatFileAlone) {
    TempDir d;
    const std::string out = d.path + "/run.gckpt", link = d.path + "/alias.gckpt", other = d.path + "/other.gckpt";
    std::ofstream(out) << "a checkpoint being resumed";
    ASSERT_EQ(::symlink(out.c_str(), link.c_str()), 0) << std::strerror(errno);
    {
        FileLock first;
        ASSERT_TRUE(lockOutputFile(out, "the checkpoint " + out, first));
        ASSERT_TRUE(first.held());
        for (const std::string& same : {out, link, d.path + "/./run.gckpt"}) {
            FileLock second;
            const Status st = lockOutputFile(same, "the checkpoint " + same, second);
            EXPECT_EQ(st.kind, ErrorKind::Busy) << same;
            EXPECT_NE(st.error.find("the checkpoint " + same + " is in use by another process"), std::string::npos) << st.error;
            EXPECT_NE(st.error.find("wait for that training to end, or train to another file"), std::string::npos) << st.error;
            EXPECT_FALSE(second.held()) << same;
        }
        FileLock elsewhere;
        EXPECT_TRUE(lockOutputFile(other, "the checkpoint " + other, elsewhere));
    }
    FileLock after;
    EXPECT_TRUE(lockOutputFile(link, "the checkpoint " + link, after));
    EXPECT_TRUE(after.held());
}
