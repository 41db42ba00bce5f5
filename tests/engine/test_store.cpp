#include <gtest/gtest.h>

#include <sqlite3.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <fstream>
#include <sstream>
#include <thread>

#include "core/hash.h"
#include "store/store.h"
#include "fs_faults.h"
#include "test_util.h"

using namespace seeker;
using namespace seeker::test;

namespace {

std::unique_ptr<Store> openRw(const std::string& p) {
    Status err;
    auto s = Store::open(p, Store::Mode::ReadWrite, err);
    EXPECT_TRUE(s) << err;
    return s;
}

std::string fileBytes(const std::string& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

void rawExec(const std::string& path, const std::string& sql) {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    char* msg = nullptr;
    EXPECT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &msg), SQLITE_OK) << (msg ? msg : "");
    sqlite3_free(msg);
    sqlite3_close(db);
}

}  // namespace

TEST(Store, CreatesTheSchemaFromAnEmptyFile) {
    TempDir d;
    const std::string p = d.path + "/nested/dir/seeker.db";
    auto s = openRw(p);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->schemaVersion(), Store::kSchemaVersion);
    EXPECT_EQ(s->integrityCheck(), "ok");
    int64_t sc = 0, run = 0;
    ASSERT_TRUE(s->upsertScenario("env1", "abc", "{}", sc));
    int64_t again = 0;
    ASSERT_TRUE(s->upsertScenario("env1", "abc", "{}", again));
    EXPECT_EQ(sc, again);  // content-addressed: stored once
    ASSERT_TRUE(s->beginRun(RunKind::Evaluate, sc, 7, R"({"planner":"dijkstra"})", run));
    ASSERT_TRUE(s->setParams(run, {{"lr", "0.001"}, {"batch", "64"}}));
    ASSERT_TRUE(s->appendMetrics(run, "reward", {{0, 1.5}, {1, NAN}, {2, INFINITY}, {3, -INFINITY}}));
    int64_t ep = 0;
    ASSERT_TRUE(s->addEpisode(run, "dijkstra", 0, 7, R"({"steps":6})", R"({"uav":[]})", ep));
    ASSERT_TRUE(s->addArtifact(run, "report", "/tmp/r.pdf", sha256Hex("x")));
    ASSERT_EQ(s->artifacts(run).size(), 1u);
    EXPECT_EQ(s->artifacts(run)[0].path, "/tmp/r.pdf");
    ASSERT_TRUE(s->finishRun(run, RunStatus::Completed));
    auto r = s->run(run);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, "completed");
    EXPECT_EQ(r->scenarioName, "env1");
    EXPECT_EQ(r->seed, 7);
    EXPECT_FALSE(r->finishedAt.empty());
    const auto series = s->metricSeries(run, "reward");
    ASSERT_EQ(series.size(), 4u);
    EXPECT_EQ(series[0].value, 1.5);
    EXPECT_TRUE(std::isnan(series[1].value));  // stored explicitly, not as a silent NULL
    EXPECT_EQ(series[2].value, INFINITY);
    EXPECT_EQ(series[3].value, -INFINITY);
    EXPECT_EQ(s->params(run).at("batch"), "64");
    EXPECT_EQ(*s->trajectory(ep), R"({"uav":[]})");
    // Foreign keys are enforced.
    int64_t bad = 0;
    EXPECT_FALSE(s->addEpisode(999, "x", 0, 0, "{}", "", bad));
    // Every status and kind of the enum tables is one the schema's CHECK constraints accept.
    for (int k = 0; k < int(RunStatus::Count); ++k) EXPECT_TRUE(s->finishRun(run, RunStatus(k))) << kRunStatusNames[k];
}

TEST(Store, MigratesAVersionOneDatabaseAndKeepsItsRows) {
    TempDir d;
    const std::string p = d.path + "/v1.db";
    rawExec(p, std::string(Store::migrations()[0]) +
                   "PRAGMA user_version = 1;"
                   "INSERT INTO runs (kind, status, program_version) VALUES ('eval', 'completed', '0.0.1');");
    auto s = openRw(p);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->schemaVersion(), Store::kSchemaVersion);
    auto runs = s->runs();
    ASSERT_EQ(runs.size(), 1u);
    EXPECT_EQ(runs[0].programVersion, "0.0.1");
    EXPECT_EQ(runs[0].label, "");  // the column version 2 added
}

TEST(Store, MigratesAVersionThreeDatabaseKeepingEpisodesAndTakesBenchmarkRuns) {
    TempDir d;
    const std::string p = d.path + "/v3.db";
    rawExec(p, std::string(Store::migrations()[0]) + Store::migrations()[1] + Store::migrations()[2] +
                   "PRAGMA user_version = 3;"
                   "INSERT INTO scenarios (hash, name, content) VALUES ('h', 'env1', '{}');"
                   "INSERT INTO runs (kind, status, scenario_id, program_version, label) VALUES ('eval', 'completed', 1, '0.0.3', 'kept');"
                   "INSERT INTO episodes (run_id, planner, episode_index, seed, metrics) VALUES (1, 'dijkstra', 0, 1, '{}');"
                   "INSERT INTO params (run_id, key, value) VALUES (1, 'k', 'v');");
    auto s = openRw(p);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->schemaVersion(), Store::kSchemaVersion);
    auto runs = s->runs();
    ASSERT_EQ(runs.size(), 1u);
    EXPECT_EQ(runs[0].label, "kept");
    EXPECT_EQ(s->episodes(1).size(), 1u);  // the rebuilt runs table cascaded nothing
    int64_t id = 0;
    for (int k = 0; k < int(RunKind::Count); ++k) EXPECT_TRUE(s->beginRun(RunKind(k), 1, 1, "{}", id)) << kRunKindNames[k];
    s.reset();
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(p.c_str(), &db), SQLITE_OK);
    sqlite3_stmt* q = nullptr;
    sqlite3_prepare_v2(db, "SELECT count(*) FROM params", -1, &q, nullptr);
    ASSERT_EQ(sqlite3_step(q), SQLITE_ROW);
    EXPECT_EQ(sqlite3_column_int(q, 0), 1);
    sqlite3_finalize(q);
    sqlite3_prepare_v2(db, "PRAGMA foreign_key_check", -1, &q, nullptr);
    EXPECT_EQ(sqlite3_step(q), SQLITE_DONE);
    sqlite3_finalize(q);
    sqlite3_close(db);
}

TEST(Store, RefusesADatabaseFromANewerSeekerAndLeavesItUntouched) {
    TempDir d;
    const std::string p = d.path + "/future.db";
    rawExec(p, "CREATE TABLE runs (a); CREATE TABLE scenarios (b); PRAGMA user_version = 99;");
    const std::string before = fileBytes(p);
    Status err;
    EXPECT_FALSE(Store::open(p, Store::Mode::ReadWrite, err));
    EXPECT_NE(err.error.find("made by a newer Seeker (schema version 99"), std::string::npos) << err;
    EXPECT_NE(err.error.find(p), std::string::npos);
    EXPECT_EQ(err.kind, ErrorKind::Unsupported) << err;
    EXPECT_EQ(fileBytes(p), before);
}

TEST(Store, AFifoOrADeviceIsRefusedAtOnceInEitherMode) {
    TempDir dir;
    const std::string fifo = dir.path + "/runs.db";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
    for (Store::Mode mode : {Store::Mode::ReadOnly, Store::Mode::ReadWrite}) {
        Status error;
        EXPECT_EQ(Store::open(fifo, mode, error), nullptr);  // before: waited for a writer for ever
        EXPECT_EQ(error.error, fifo + ": is a FIFO (named pipe), not a regular file");
        EXPECT_EQ(error.kind, ErrorKind::BadInput);
        EXPECT_EQ(Store::open("/dev/null", mode, error), nullptr);
        EXPECT_EQ(error.error, "/dev/null: is a device, not a regular file");
    }
}

TEST(Store, AnotherProgramsDatabaseIsRefusedUntouched) {
    TempDir d;
    for (const char* sql : {"CREATE TABLE inventory (item TEXT, count INTEGER); INSERT INTO inventory VALUES ('bolt', 3);",
                            "CREATE TABLE runs (x); PRAGMA user_version = 2;",  // a schema version, not Seeker's tables
                            "CREATE TABLE runs (x); CREATE TABLE scenarios (y);"}) {
        const std::string p = d.path + "/foreign.db";
        ::unlink(p.c_str());
        rawExec(p, sql);
        const std::string before = fileBytes(p);
        for (Store::Mode mode : {Store::Mode::ReadWrite, Store::Mode::ReadOnly}) {
            Status err;
            EXPECT_FALSE(Store::open(p, mode, err)) << sql;
            EXPECT_NE(err.error.find("not a Seeker database"), std::string::npos) << err;
            EXPECT_NE(err.error.find("not changed"), std::string::npos) << err;
        }
        EXPECT_EQ(fileBytes(p), before) << sql;  // journal mode and tables as they were
        std::ifstream wal(p + "-wal");
        EXPECT_FALSE(wal.good()) << "a WAL file appeared beside " << p;
    }
}

TEST(Store, ReadsInAReadOnlyFolder) {
    TempDir d;
    const std::string dir = d.path + "/ro";
    ::mkdir(dir.c_str(), 0755);
    const std::string p = dir + "/seeker.db";
    {
        auto s = openRw(p);
        int64_t run = 0;
        ASSERT_TRUE(s->beginRun(RunKind::Evaluate, 0, 1, "{}", run));
        ASSERT_TRUE(s->finishRun(run, RunStatus::Completed, ""));
    }
    // As an unprivileged user: the folder 0555 and this thread without root's overrides.
    seeker::test::ReadOnlyDir ro(dir);
    Status err;
    auto r = Store::open(p, Store::Mode::ReadOnly, err);
    ASSERT_TRUE(r) << "error: " << err;
    Status rerr;
    const auto runs = r->runs(&rerr);
    EXPECT_TRUE(rerr) << rerr;
    ASSERT_EQ(runs.size(), 1u);
    EXPECT_EQ(runs[0].status, "completed");
    EXPECT_FALSE(Store::open(p, Store::Mode::ReadWrite, err));
}

TEST(Store, NotADatabaseAndDamagedDatabase) {
    TempDir d;
    const std::string junk = d.path + "/junk.db";
    {
        std::ofstream f(junk, std::ios::binary);
        for (int k = 0; k < 5000; ++k) f << "this is not sqlite ";
    }
    Status err;
    EXPECT_FALSE(Store::open(junk, Store::Mode::ReadWrite, err));
    EXPECT_NE(err.error.find("not a SQLite database"), std::string::npos) << err;
    EXPECT_EQ(err.kind, ErrorKind::Damaged) << err;
    // A real database with pages overwritten in the middle.
    const std::string p = d.path + "/damaged.db";
    {
        auto s = openRw(p);
        int64_t run = 0;
        ASSERT_TRUE(s->beginRun(RunKind::Evaluate, 0, 1, "{}", run));
        std::vector<MetricPoint> pts;
        for (int k = 0; k < 20000; ++k) pts.push_back({k, double(k)});
        ASSERT_TRUE(s->appendMetrics(run, "m", pts));
    }
    rawExec(p, "PRAGMA wal_checkpoint(TRUNCATE);");
    {
        std::fstream f(p, std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(4096 * 3);
        const std::string garbage(4096 * 4, '\x5a');
        f.write(garbage.data(), std::streamsize(garbage.size()));
    }
    EXPECT_FALSE(Store::open(p, Store::Mode::ReadWrite, err));
    EXPECT_NE(err.error.find("damaged"), std::string::npos) << err;
}

TEST(Store, ReadOnlyDatabase) {
    TempDir d;
    const std::string p = d.path + "/ro.db";
    { openRw(p); }
    Status err;
    // Read-only mode reads but never writes.
    auto ro = Store::open(p, Store::Mode::ReadOnly, err);
    ASSERT_TRUE(ro) << err;
    int64_t run = 0;
    Status st = ro->beginRun(RunKind::Evaluate, 0, 1, "{}", run);
    EXPECT_FALSE(st);
    EXPECT_NE(st.error.find("read-only"), std::string::npos) << st.error;
    EXPECT_EQ(st.kind, ErrorKind::ReadOnly) << errorKindName(st.kind);
    EXPECT_FALSE(Store::open(d.path + "/missing.db", Store::Mode::ReadOnly, err));
    EXPECT_NE(err.error.find("no database here"), std::string::npos);
    EXPECT_EQ(err.kind, ErrorKind::NotFound) << err;
    ::chmod(p.c_str(), 0444);
    if (::geteuid() != 0) {
        EXPECT_FALSE(Store::open(p, Store::Mode::ReadWrite, err));
        EXPECT_NE(err.error.find("read-only"), std::string::npos) << err;
        return;
    }
    // Root writes through permissions: try as "nobody" in a child process.
    ::chmod(d.path.c_str(), 0755);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        if (setgid(65534) != 0 || setuid(65534) != 0) _exit(10);
        Status e;
        auto s = Store::open(p, Store::Mode::ReadWrite, e);
        _exit(s ? 11 : e.error.find("read-only") != std::string::npos ? 0 : 12);
    }
    int status = 0;
    waitpid(child, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << "10: could not drop privileges, 11: opened for writing, 12: unclear message";
}

TEST(Store, LockedDatabaseGivesAClearError) {
    TempDir d;
    const std::string p = d.path + "/locked.db";
    auto s = openRw(p);
    sqlite3* other = nullptr;
    ASSERT_EQ(sqlite3_open(p.c_str(), &other), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(other, "BEGIN EXCLUSIVE", nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_busy_timeout(s->handle(), 200);  // no need to wait the full 5 s here
    int64_t run = 0;
    Status st = s->beginRun(RunKind::Evaluate, 0, 1, "{}", run);
    EXPECT_FALSE(st);
    EXPECT_NE(st.error.find("locked"), std::string::npos) << st.error;
    EXPECT_EQ(st.kind, ErrorKind::Busy) << errorKindName(st.kind);  // worth trying again
    sqlite3_exec(other, "ROLLBACK", nullptr, nullptr, nullptr);
    sqlite3_close(other);
    EXPECT_TRUE(s->beginRun(RunKind::Evaluate, 0, 1, "{}", run));
}

TEST(Store, DiskFullFailsTheWriteAndKeepsEarlierRows) {
    TempDir d;
    const std::string p = d.path + "/full.db";
    auto s = openRw(p);
    int64_t run = 0;
    ASSERT_TRUE(s->beginRun(RunKind::Train, 0, 1, "{}", run));
    ASSERT_TRUE(s->appendMetrics(run, "early", {{0, 1.0}, {1, 2.0}}));
    // Cap the file at its current size: the next growth is a "disk full".
    sqlite3_exec(s->handle(), "PRAGMA wal_checkpoint(TRUNCATE)", nullptr, nullptr, nullptr);
    sqlite3_stmt* q = nullptr;
    sqlite3_prepare_v2(s->handle(), "PRAGMA page_count", -1, &q, nullptr);
    sqlite3_step(q);
    const int pages = sqlite3_column_int(q, 0);
    sqlite3_finalize(q);
    sqlite3_exec(s->handle(), ("PRAGMA max_page_count = " + std::to_string(pages)).c_str(), nullptr, nullptr, nullptr);
    std::vector<MetricPoint> many;
    for (int k = 0; k < 50000; ++k) many.push_back({k, double(k)});
    Status st = s->appendMetrics(run, "late", many);
    ASSERT_FALSE(st);
    EXPECT_NE(st.error.find("disk is full"), std::string::npos) << st.error;
    EXPECT_EQ(st.kind, ErrorKind::NoSpace) << errorKindName(st.kind);
    EXPECT_TRUE(s->finishRun(run, RunStatus::Failed, st.error));  // marking fits in the existing pages
    EXPECT_EQ(s->metricSeries(run, "early").size(), 2u);
    EXPECT_TRUE(s->metricSeries(run, "late").empty());  // the failed batch left nothing half-written
    EXPECT_EQ(s->run(run)->status, "failed");
    EXPECT_EQ(s->integrityCheck(), "ok");
}

TEST(Store, ConcurrentReaderWhileOneThreadWrites) {
    TempDir d;
    const std::string p = d.path + "/conc.db";
    auto w = openRw(p);
    int64_t run = 0;
    ASSERT_TRUE(w->beginRun(RunKind::Train, 0, 1, "{}", run));
    std::atomic<bool> done{false};
    std::atomic<int> readerErrors{0}, reads{0};
    std::thread reader([&] {
        Status err;
        auto r = Store::open(p, Store::Mode::ReadOnly, err);
        if (!r) {
            ++readerErrors;
            return;
        }
        size_t last = 0;
        while (!done) {
            const size_t n = r->metricSeries(run, "loss").size();
            if (n < last) ++readerErrors;  // committed rows never disappear
            last = n;
            ++reads;
        }
    });
    for (int batch = 0; batch < 200; ++batch) {
        std::vector<MetricPoint> pts;
        for (int k = 0; k < 10; ++k) pts.push_back({batch * 10 + k, 0.5 * k});
        ASSERT_TRUE(w->appendMetrics(run, "loss", pts));
    }
    done = true;
    reader.join();
    EXPECT_EQ(readerErrors, 0);
    EXPECT_GT(reads, 0);
    EXPECT_EQ(w->metricSeries(run, "loss").size(), 2000u);
}

TEST(Store, ARunKilledMidWriteLeavesAConsistentDatabase) {
    TempDir d;
    const std::string p = d.path + "/killed.db";
    { openRw(p); }
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        Status err;
        auto s = Store::open(p, Store::Mode::ReadWrite, err);
        int64_t run = 0;
        if (!s || !s->beginRun(RunKind::Train, 0, 1, "{}", run)) _exit(3);
        for (int batch = 0;; ++batch) {
            std::vector<MetricPoint> pts;
            for (int k = 0; k < 100; ++k) pts.push_back({batch * 100 + k, double(k)});
            s->appendMetrics(run, "reward", pts);
        }
    }
    // Let it write for a while, then kill it without warning.
    for (int k = 0; k < 200; ++k) {
        usleep(10000);
        Status err;
        auto r = Store::open(p, Store::Mode::ReadOnly, err);
        if (r && !r->runs().empty() && r->metricSeries(r->runs()[0].id, "reward").size() >= 1000) break;
    }
    ::kill(child, SIGKILL);
    int status = 0;
    waitpid(child, &status, 0);
    {
        // Read-only commands, which may not write it down, see the run as interrupted too.
        Status err;
        auto r = Store::open(p, Store::Mode::ReadOnly, err);
        ASSERT_TRUE(r) << err;
        ASSERT_EQ(r->runs().size(), 1u);
        EXPECT_EQ(r->runs()[0].status, "interrupted");
        EXPECT_EQ(r->run(r->runs()[0].id)->status, "interrupted");
    }
    auto s = openRw(p);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->integrityCheck(), "ok");
    auto runs = s->runs();
    ASSERT_EQ(runs.size(), 1u);
    EXPECT_EQ(runs[0].status, "interrupted");
    const size_t n = s->metricSeries(runs[0].id, "reward").size();
    EXPECT_GE(n, 1000u);
    EXPECT_EQ(n % 100, 0u);  // whole batches only: each was one transaction
}

TEST(Store, ScenarioLibrary) {
    TempDir d;
    auto s = openRw(d.path + "/lib.db");
    int64_t a = 0, b = 0, c = 0;
    ASSERT_TRUE(s->saveToLibrary("alpha", "h1", "{\"a\":1}", "PNG", a));
    ASSERT_TRUE(s->saveToLibrary("beta_1", "h2", "{\"b\":2}", "", b));
    ASSERT_TRUE(s->saveToLibrary("alpha", "h3", "{\"a\":3}", "", c));  // saving under a name replaces it
    EXPECT_EQ(c, a);
    EXPECT_EQ(*s->libraryContent(a), "{\"a\":3}");
    EXPECT_EQ(s->library().size(), 2u);
    EXPECT_EQ(s->library("ALP").size(), 1u);  // search is case-insensitive
    EXPECT_EQ(s->library("_").size(), 1u);    // wildcards are literal
    Status clash = s->renameLibraryEntry(b, "alpha");
    EXPECT_FALSE(clash);
    EXPECT_NE(clash.error.find("already in the library"), std::string::npos);
    ASSERT_TRUE(s->renameLibraryEntry(b, "gamma"));
    int64_t dup = 0;
    ASSERT_TRUE(s->duplicateLibraryEntry(b, "gamma copy", dup));
    EXPECT_EQ(*s->libraryContent(dup), "{\"b\":2}");
    ASSERT_TRUE(s->deleteLibraryEntry(b));
    EXPECT_FALSE(s->libraryContent(b));
    EXPECT_TRUE(s->libraryContent(dup));
    EXPECT_EQ(s->library().size(), 2u);
}

TEST(Store, DefaultPathFollowsXdg) {
    ::setenv("XDG_DATA_HOME", "/tmp/xdg-test", 1);
    EXPECT_EQ(Store::defaultPath(), "/tmp/xdg-test/seeker/seeker.db");
    ::unsetenv("XDG_DATA_HOME");
    ::setenv("HOME", "/home/pilot", 1);
    EXPECT_EQ(Store::defaultPath(), "/home/pilot/.local/share/seeker/seeker.db");
}
