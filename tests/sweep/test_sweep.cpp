// Sweep files: what is refused before anything runs, the plan, a cell run, and statistics.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "eval/seed_table.h"
#include "store/store.h"
#include "sweep/sweep.h"

using namespace seeker;
namespace fs = std::filesystem;

namespace {

struct TempDir {
    fs::path path;
    TempDir() {
        char tmpl[] = "/tmp/seeker-sweep-XXXXXX";
        path = mkdtemp(tmpl);
    }
    ~TempDir() { fs::remove_all(path); }
};

std::string write(const TempDir& d, const std::string& body) {
    const std::string p = (d.path / "s.json").string();
    std::ofstream(p) << R"({"format": "seeker-sweep", "version": 1, )" << body << "}";
    return p;
}

const std::string kScenario = std::string("\"scenarios\": [\"") + SEEKER_SCENARIO_DIR + "/env1.json\"]";
const std::string kTiny =
    R"("train": {"episodes": 4, "hidden_units": 16, "batch_size": 8, "warmup_steps": 20, "buffer_size": 500, "eval_every": 4, "eval_episodes": 2, "checkpoint_every": 2})";

std::string problems(const Loaded<SweepSpec>& l) {
    std::string all;
    for (const auto& d : l.errors) all += d.str() + "\n";
    return all;
}

}  // namespace

TEST(SweepFile, RefusedBeforeAnythingRunsWithTheFieldNamed) {
    TempDir d;
    const std::pair<std::string, std::string> cases[] = {
        {R"("scenarios": ["nowhere.json"], "training_seeds": [1])", "scenarios[0]: cannot use"},
        {kScenario + R"(, "training_seeds": [1], "grid": {"actor_lr": []})", "grid.actor_lr: is empty"},
        {kScenario +
             R"(, "training_seeds": {"first": 1, "count": 100000}, "grid": {"actor_lr": [1,2,3,4,5,6,7,8,9,10], "gamma": [0.1,0.2,0.3,0.4,0.5,0.6,0.7,0.8,0.9,0.95]})",
         "grid: makes more than 100000 cells"},
        {kScenario + R"(, "training_seeds": [1], "grid": {"learning_rate": [0.1]})", "grid.learning_rate: unknown training setting"},
        {kScenario + R"(, "training_seeds": [1], "train": {"seed": 3})", "train.seed: the training seed comes from training_seeds"},
        {kScenario + R"(, "training_seeds": [1], "grid": {"gamma": [0.5, 2.0]})", "grid.gamma: must be between 0 and 1"},
        {kScenario + R"(, "training_seeds": [1], "grid": {"gamma": [0.5]}, "configs": [{}])", "configs: give either grid or configs"},
        {kScenario + R"(, "training_seeds": [1], "evaluation": {"planners": ["dijkstra", "psychic"]})", "evaluation.planners[1]: unknown planner"},
        {kScenario + R"(, "training_seeds": [])", "training_seeds: must be a non-empty list"},
        {kScenario + R"(, "training_seeds": [1], "colour": "blue")", "colour: unknown field"},
        // Cells that would run twice and race for one folder, refused before anything runs.
        {kScenario + R"(, "training_seeds": [1, 1])", "training_seeds[1]: seed 1 is listed twice (also training_seeds[0])"},
        {std::string("\"scenarios\": [\"") + SEEKER_SCENARIO_DIR + "/env1.json\", \"" + SEEKER_SCENARIO_DIR +
             "/env1.json\"], \"training_seeds\": [1]",
         "scenarios[1]: the same scenario as scenarios[0]"},
        {kScenario + R"(, "training_seeds": [1], "configs": [{}, {}])", "configs[1]: trains as configs[0] does"},
        {kScenario + R"(, "training_seeds": [1], "grid": {"algorithm": ["ddpg", "ddpg"]})", "grid: trains as another combination does"},
        {kScenario + R"(, "training_seeds": [1], "evaluation": {"planners": ["dijkstra", "dijkstra"]})",
         "evaluation.planners[1]: 'dijkstra' is listed twice"},
        // Never the filesystem's root: an empty results name wrote /cells and /logs.
        {kScenario + R"(, "training_seeds": [1], "results": "")", "results: must be a folder name"},
        {kScenario + R"(, "training_seeds": [1], "results": "/")", "results: must not be the filesystem's root"},
        {kScenario + R"(, "training_seeds": [1], "results": 7)", "results: must be a folder name"},
        // Fields of the wrong type are named, not thrown (found by fuzzing: "internal error").
        {kScenario + R"(, "training_seeds": [1], "name": 4)", "name: must be a string"}};
    for (const auto& [body, says] : cases) {
        const auto l = loadSweepFile(write(d, body));
        EXPECT_FALSE(l.ok()) << body;
        EXPECT_NE(problems(l).find(says), std::string::npos) << body << "\n" << problems(l);
        EXPECT_FALSE(fs::exists(d.path / "s.results")) << body;
    }
    for (const char* format : {"[\"seeker-sweep\"]", "7", "null"}) {
        const std::string p = (d.path / "f.json").string();
        std::ofstream(p) << "{\"format\": " << format << ", \"version\": 1}";
        const auto l = loadSweepFile(p);
        EXPECT_NE(problems(l).find("not a sweep file"), std::string::npos) << format << ": " << problems(l);
    }
}

// Seeds span what the database stores, 0 to 2^63 - 1, as `train --seed` takes them (2^60 was
// refused: a 19-digit integer was read as a double).
TEST(SweepFile, SeedsSpanWhatTheDatabaseStores) {
    TempDir d;
    const auto l = loadSweepFile(
        write(d, kScenario + R"(, "training_seeds": [1152921504606846976, 9223372036854775807], "evaluation": {"seed": 4611686018427387904})"));
    ASSERT_TRUE(l.ok()) << problems(l);
    ASSERT_EQ(l.value->trainingSeeds.size(), 2u);
    EXPECT_EQ(l.value->trainingSeeds[0], uint64_t(1) << 60);
    EXPECT_EQ(l.value->trainingSeeds[1], uint64_t(INT64_MAX));
    EXPECT_EQ(l.value->evaluation.seed, uint64_t(1) << 62);
    EXPECT_EQ(planSweep(*l.value)[1].seed, uint64_t(INT64_MAX));
    for (const char* seed : {"9223372036854775808", "18446744073709551616"}) {
        const auto over = loadSweepFile(write(d, kScenario + ", \"training_seeds\": [" + seed + "]"));
        ASSERT_FALSE(over.ok()) << seed;
        EXPECT_NE(problems(over).find("training_seeds[0]: must be an integer from 0 to 2^63 - 1"), std::string::npos) << problems(over);
    }
}

TEST(SweepFile, PlanIsTheProductWithStableKeys) {
    TempDir d;
    const auto l = loadSweepFile(
        write(d, kScenario + R"(, "training_seeds": {"first": 5, "count": 3}, "grid": {"algorithm": ["ddpg", "td3"], "gamma": [0.9, 0.99]})"));
    ASSERT_TRUE(l.ok()) << problems(l);
    const auto cells = planSweep(*l.value);
    ASSERT_EQ(cells.size(), 12u);
    EXPECT_EQ(cells[0].seed, 5u);
    EXPECT_EQ(cells[0].overrides, "algorithm=ddpg, gamma=0.9");
    EXPECT_EQ(cells[3].overrides, "algorithm=td3, gamma=0.99");
    EXPECT_EQ(cells[3].train.algorithm, Algorithm::Td3);
    EXPECT_EQ(cells[4].seed, 6u);
    std::set<std::string> keys;
    for (const auto& c : cells) keys.insert(c.key);
    EXPECT_EQ(keys.size(), cells.size());
    // The same cells from a reordered file keep their keys (a cell is what it computes).
    const auto l2 =
        loadSweepFile(write(d, kScenario + R"(, "training_seeds": [7, 5, 6], "grid": {"gamma": [0.99, 0.9], "algorithm": ["td3", "ddpg"]})"));
    ASSERT_TRUE(l2.ok());
    std::set<std::string> keys2;
    for (const auto& c : planSweep(*l2.value)) keys2.insert(c.key);
    EXPECT_EQ(keys, keys2);
}

TEST(SweepCell, RunsOnceWritesItsFolderAndMerges) {
    TempDir d;
    const auto l = loadSweepFile(
        write(d, kScenario + ", \"training_seeds\": [1, 2], " + kTiny + R"(, "evaluation": {"episodes": 3, "planners": ["dijkstra"]})"));
    ASSERT_TRUE(l.ok()) << problems(l);
    const SweepSpec& spec = *l.value;
    const auto cells = planSweep(spec);
    Status err = runSweepCell(spec, cells[0]);
    ASSERT_TRUE(err) << err;
    EXPECT_TRUE(cellFinished(spec, cells[0]));
    EXPECT_FALSE(cellFinished(spec, cells[1]));
    ASSERT_TRUE(runSweepCell(spec, cells[0]));  // finished: not run again
    std::ifstream attempts(cellAttemptsFile(spec, cells[0]));
    int n = 0;
    for (std::string line; std::getline(attempts, line);) ++n;
    EXPECT_EQ(n, 1);
    CellResult r;
    ASSERT_TRUE((err = readCellResult(spec, cells[0], r))) << err;
    EXPECT_EQ(readCellResult(spec, cells[1], r).kind, ErrorKind::NotFound);
    ASSERT_EQ(r.planners.size(), 2u);
    EXPECT_EQ(r.planners[1].planner, "dijkstra");
    EXPECT_DOUBLE_EQ(r.planners[1].foundAll, 100.0);
    // Nothing half-made is left in the results folder.
    for (const auto& e : fs::directory_iterator(spec.resultsDir + "/cells"))
        EXPECT_EQ(e.path().filename().string().rfind(".tmp-", 0), std::string::npos);
    // Merged once into a main database; the second time it is recognised.
    Status opened;
    auto store = Store::open((d.path / "main.db").string(), Store::Mode::ReadWrite, opened);
    ASSERT_TRUE(store) << opened;
    int runs = 0;
    bool already = false;
    ASSERT_TRUE(store->mergeRunsFrom(cellDatabase(spec, cells[0]), "cell " + cells[0].key, runs, already));
    EXPECT_EQ(runs, 2);  // the training and the comparison
    EXPECT_FALSE(already);
    ASSERT_TRUE(store->mergeRunsFrom(cellDatabase(spec, cells[0]), "cell " + cells[0].key, runs, already));
    EXPECT_TRUE(already);
    const auto all = store->runs();
    ASSERT_EQ(all.size(), 2u);
    EXPECT_FALSE(store->metricKeys(all[0].id).empty());
    EXPECT_EQ(store->episodes(all[1].id).size(), 6u);  // 3 episodes x (policy, dijkstra)
    EXPECT_EQ(store->params(all[0].id).at("checkpoint"), cellDirectory(spec, cells[0]) + "/policy.ckpt");
    EXPECT_FALSE(seedTableForRun(*store, all[1].id));  // tagged "cell KEY": from no sweep
    // A second seed merged: the report's table across seeds holds both.
    ASSERT_TRUE((err = runSweepCell(spec, cells[1]))) << err;
    ASSERT_TRUE(store->mergeRunsFrom(cellDatabase(spec, cells[1]), "sweep " + spec.name + " cell " + cells[1].key, runs, already));
    ASSERT_TRUE(store->mergeRunsFrom(cellDatabase(spec, cells[0]), "sweep " + spec.name + " cell " + cells[0].key, runs, already));
    int64_t compareRun = 0;
    for (const auto& r : store->runs())
        if (r.kind == "compare" && store->params(r.id).at("origin").rfind("sweep ", 0) == 0) compareRun = r.id;
    const auto table = seedTableForRun(*store, compareRun);
    ASSERT_TRUE(table);
    EXPECT_EQ(table->sweep, spec.name);
    EXPECT_EQ(table->seeds, 2);  // the two seeds' merges tagged "sweep NAME cell KEY" (the first "cell KEY" one is no sweep's)
    ASSERT_EQ(table->rows.size(), 2u);
    EXPECT_EQ(table->rows[1].planner, "dijkstra");
    EXPECT_DOUBLE_EQ(table->rows[1].foundAll.mean, 100.0);
    EXPECT_FALSE(seedTableForRun(*store, all[1].id));  // merged without a sweep's tag
    const SweepReport rep = sweepReport(spec, cells);
    EXPECT_EQ(rep.cellsDone, 2);
    ASSERT_EQ(rep.rows.size(), 2u);
    EXPECT_EQ(rep.rows[1].planner, "dijkstra");
    EXPECT_EQ(rep.rows[1].foundAll.n, 2);
    // The same report as JSON (sweep stats --json printed the Markdown).
    const nlohmann::ordered_json j = sweepReportJson(rep);
    EXPECT_EQ(j["cells_done"], 2);
    ASSERT_EQ(j["rows"].size(), 2u);
    EXPECT_EQ(j["rows"][1]["planner"], "dijkstra");
    EXPECT_EQ(j["rows"][1]["found_all_percent"]["seeds"], 2);
    EXPECT_DOUBLE_EQ(j["rows"][1]["found_all_percent"]["mean"].get<double>(), 100.0);
    EXPECT_EQ(j["rows"][1]["found_all_percent"]["mean_ci95"].size(), 2u);
    EXPECT_EQ(nlohmann::json::parse(j.dump())["sweep"], spec.name);
}

namespace {
// A one-cell sweep (env1, seed 1, the tiny training) in d.
SweepSpec oneCellSweep(const TempDir& d) {
    const auto l =
        loadSweepFile(write(d, kScenario + ", \"training_seeds\": [1], " + kTiny + R"(, "evaluation": {"episodes": 2, "planners": ["dijkstra"]})"));
    EXPECT_TRUE(l.ok()) << problems(l);
    return *l.value;
}
}  // namespace

// A done.json that is cut, empty or holds a metric that is not a number is named, skipped by
// the statistics (not an internal error), and the next run moves the folder aside and runs again.
TEST(SweepCell, ADamagedResultIsNamedSkippedAndRunAgain) {
    TempDir d;
    const SweepSpec spec = oneCellSweep(d);
    const auto cells = planSweep(spec);
    ASSERT_TRUE(runSweepCell(spec, cells[0]));
    const std::string done = cellDoneFile(spec, cells[0]);
    std::ifstream in(done);
    const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    nlohmann::json nanSteps = nlohmann::json::parse(good);
    nanSteps["planners"][1]["steps"] = "nan";  // as a hand edit or another program writes it
    for (const auto& [text, why] :
         std::vector<std::pair<std::string, std::string>>{{"", "not JSON"},
                                                          {good.substr(0, good.size() / 2), "not JSON"},
                                                          {nanSteps.dump(), "planners[1].steps must be a finite number"},
                                                          {R"({"key": "another", "planners": []})", "not this cell's result"}}) {
        std::ofstream(done, std::ios::trunc) << text;
        CellResult r;
        const Status st = readCellResult(spec, cells[0], r);
        EXPECT_EQ(st.kind, ErrorKind::Damaged) << st;
        EXPECT_NE(st.error.find(done), std::string::npos) << st;
        EXPECT_NE(st.error.find(why), std::string::npos) << st;
        EXPECT_FALSE(cellFinished(spec, cells[0]));
        const SweepReport rep = sweepReport(spec, cells);
        EXPECT_EQ(rep.cellsDone, 0);
        ASSERT_EQ(rep.damaged.size(), 1u);
        EXPECT_NE(sweepReportMarkdown(rep).find(done), std::string::npos);
    }
    // Run again: the damaged folder is kept aside, the cell is finished anew.
    const Status st = runSweepCell(spec, cells[0]);
    ASSERT_TRUE(st) << st;
    EXPECT_TRUE(cellFinished(spec, cells[0]));
    EXPECT_TRUE(fs::exists(cellDirectory(spec, cells[0]) + ".damaged-1/done.json"));
}

// One process runs a cell at a time: a second one is refused (busy) instead of deleting the
// first's temporary folder; one `sweep run` per results folder.
TEST(SweepCell, ACellBeingRunIsNotTouchedByAnotherProcess) {
    TempDir d;
    const SweepSpec spec = oneCellSweep(d);
    const auto cells = planSweep(spec);
    fs::create_directories(spec.resultsDir + "/cells");
    const std::string live = spec.resultsDir + "/cells/.tmp-" + cells[0].key + "-999999";
    fs::create_directories(live);
    {
        FileLock other;  // what the process running the cell holds
        ASSERT_TRUE(other.acquire(cellLockFile(spec, cells[0]), "cell " + cells[0].key));
        const Status st = runSweepCell(spec, cells[0]);
        EXPECT_EQ(st.kind, ErrorKind::Busy) << st;
        EXPECT_NE(st.error.find("cell " + cells[0].key), std::string::npos) << st;
        EXPECT_TRUE(fs::exists(live)) << "a running attempt's folder was removed";
        EXPECT_FALSE(cellFinished(spec, cells[0]));
    }
    // Its owner gone (the lock free), the folder is a dead attempt's: removed, the cell runs.
    ASSERT_TRUE(runSweepCell(spec, cells[0]));
    EXPECT_FALSE(fs::exists(live));
    EXPECT_TRUE(cellFinished(spec, cells[0]));
    FileLock first, second;
    ASSERT_TRUE(lockSweepResults(spec, first));
    const Status st = lockSweepResults(spec, second);
    EXPECT_EQ(st.kind, ErrorKind::Busy) << st;
    EXPECT_NE(st.error.find(spec.resultsDir), std::string::npos) << st;
    first.release();
    EXPECT_TRUE(lockSweepResults(spec, second));
}
