#include <gtest/gtest.h>

#include <limits>

#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/file_io.h"
#include "scenario_io/scenario_io.h"
#include "scenario_io/validate.h"
#include "fs_faults.h"
#include "test_util.h"

using namespace seeker;
using namespace seeker::test;

namespace {
std::string readText(const std::string& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}
}  // namespace

TEST(ScenarioDefaults, MatchTheModel) {
    Scenario s;
    EXPECT_EQ(s.world.width, 55);
    EXPECT_EQ(s.world.height, 55);
    EXPECT_EQ(s.targets.prior.min, Vec2(0, 0));
    EXPECT_EQ(s.targets.prior.max, Vec2(6, 6));
    EXPECT_EQ(s.goal.mean, Vec2(55, 55));
    EXPECT_EQ(s.goal.sigma, 0.8);
    EXPECT_EQ(s.uav.start, Vec2(27, 10));
    EXPECT_EQ(s.uav.bodyRadius, 0.3);
    EXPECT_EQ(s.uav.maxStep, 5);
    EXPECT_EQ(s.uav.boundaryMargin, 1.0);
    EXPECT_EQ(s.targets.count, 3);
    EXPECT_EQ(s.targets.formation.radius, 1.5);
    EXPECT_EQ(s.targets.motion.alpha, 0.2);
    EXPECT_EQ(s.targets.motion.beta, 0.2);
    EXPECT_EQ(s.targets.motion.maxSpeed, 1.0);
    EXPECT_EQ(s.targets.route.clearance, 0.5);
    EXPECT_EQ(s.sensing.k, 512);
    EXPECT_EQ(s.sensing.d0, 1.5);
    EXPECT_EQ(s.sensing.foRadius, 10);
    EXPECT_EQ(s.sensing.dMin, 2);
    EXPECT_EQ(s.sensing.occlusion, Occlusion::None);
    EXPECT_EQ(s.sensing.rays, 16);
    EXPECT_EQ(s.reward.chi, 400);
    EXPECT_EQ(s.reward.boundaryFactor, 2);
    EXPECT_EQ(s.reward.variant, RewardVariant::Paper);
    EXPECT_EQ(s.episode.maxSteps, 200);
    EXPECT_TRUE(validateScenario(s).empty());
}

TEST(ScenarioIo, OmittedFieldsTakeDefaults) {
    auto r = parseScenario(R"({"format": "seeker-scenario", "version": 1, "targets": {"count": 5}})", "mini.json");
    ASSERT_TRUE(r.ok()) << r.errors.front().str();
    Scenario expected;
    expected.targets.count = 5;
    // Version 1 draws every target on its own in the start zone.
    expected.targets.formation.startRadius = std::numeric_limits<double>::infinity();
    EXPECT_EQ(*r.value, expected);
    auto v2 = parseScenario(R"({"format": "seeker-scenario", "version": 2, "targets": {"count": 5}})", "mini2.json");
    ASSERT_TRUE(v2.ok()) << v2.errors.front().str();
    expected.targets.formation.startRadius = 1.5;
    EXPECT_EQ(*v2.value, expected);
}

TEST(ScenarioIo, NullSpeedCapMeansNoCap) {
    auto r = parseScenario(R"({"format": "seeker-scenario", "version": 1, "targets": {"motion": {"max_speed": null}}})", "p.json");
    ASSERT_TRUE(r.ok());
    EXPECT_TRUE(std::isinf(r.value->targets.motion.maxSpeed));
    auto back = parseScenario(scenarioToText(*r.value), "again.json");
    ASSERT_TRUE(back.ok());
    EXPECT_TRUE(std::isinf(back.value->targets.motion.maxSpeed));
}

TEST(ScenarioIo, EveryShippedScenarioRoundTrips) {
    TempDir dir;
    for (const char* name : kShipped) {
        Scenario s = loadShipped(name);
        const std::string out = dir.path + "/" + name;
        Status err;
        ASSERT_TRUE((err = saveScenarioFile(out, s))) << err;
        auto back = loadScenarioFile(out);
        ASSERT_TRUE(back.ok()) << name;
        EXPECT_EQ(*back.value, s) << name;
        EXPECT_EQ(scenarioHash(*back.value), scenarioHash(s));
        // The shipped files are written in canonical form (version 1 files stay version 1 files:
        // they load unchanged and are written back as version 2).
        const std::string original = readText(scenarioPath(name));
        if (original.find("\"version\": 2") != std::string::npos) EXPECT_EQ(readText(out), original) << name;
    }
}

TEST(ScenarioIo, AllObstacleKindsRoundTrip) {
    Scenario s;
    s.obstacles.push_back(CircleObstacle{Vec2(20, 30), 2.25});
    RectObstacle r;
    r.center = Vec2(30, 30);
    r.halfSize = Vec2(2, 1);
    r.angle = 0.123456789;
    s.obstacles.push_back(r);
    s.obstacles.push_back(PolygonObstacle{{Vec2(40, 20), Vec2(44, 20), Vec2(42, 24.5)}});
    s.sensing.occlusion = Occlusion::Attenuate;
    s.reward.variant = RewardVariant::Shaped;
    auto back = parseScenario(scenarioToText(s), "kinds.json");
    ASSERT_TRUE(back.ok()) << back.errors.front().str();
    EXPECT_EQ(*back.value, s);
}

// Each file of tests/data/bad must fail with exactly the message listed in EXPECTED.tsv.
TEST(ScenarioIo, BadCorpusFailsWithTheExpectedMessages) {
    std::ifstream list(dataPath("bad/EXPECTED.tsv"));
    ASSERT_TRUE(list.good());
    std::string line;
    int checked = 0;
    std::set<std::string> listed;
    while (std::getline(list, line)) {
        if (line.empty() || line[0] == '#') continue;
        const auto tab = line.find('\t');
        ASSERT_NE(tab, std::string::npos) << line;
        const std::string file = line.substr(0, tab), expected = line.substr(tab + 1);
        listed.insert(file);
        const std::string text = readText(dataPath("bad/" + file));
        auto r = parseScenario(text, file);
        EXPECT_FALSE(r.ok()) << file;
        ASSERT_FALSE(r.errors.empty()) << file;
        EXPECT_EQ(r.errors.front().str(), expected) << file;
        ++checked;
    }
    EXPECT_GE(checked, 20);
    // Every file in the folder is listed: a new bad file cannot go unchecked.
    for (const auto& e : std::filesystem::directory_iterator(dataPath("bad")))
        if (e.path().extension() == ".json") EXPECT_TRUE(listed.count(e.path().filename().string())) << e.path();
}

TEST(ScenarioIo, ReportsEveryProblemNotJustTheFirst) {
    auto r = parseScenario(R"({"format": "seeker-scenario", "version": 1,
      "world": {"width": -1, "height": "x"},
      "targets": {"count": 0}})",
                           "many.json");
    ASSERT_FALSE(r.ok());
    ASSERT_GE(r.errors.size(), 2u);  // the type error first; ranges wait for types to be right
    auto r2 = parseScenario(R"({"format": "seeker-scenario", "version": 1,
      "world": {"width": -1, "height": 0},
      "targets": {"count": 0}})",
                            "many.json");
    ASSERT_EQ(r2.errors.size(), 3u);
    EXPECT_EQ(r2.errors[0].str(), "many.json:2:26: error: world.width: must be > 0 and <= 10000, found -1");
}

TEST(ScenarioIo, JunkOfTenMegabytesFailsFast) {
    TempDir dir;
    const std::string p = dir.path + "/junk.json";
    {
        std::ofstream f(p, std::ios::binary);
        std::string block(1 << 20, '\0');
        for (size_t i = 0; i < block.size(); ++i) block[i] = char((i * 2654435761u) >> 13);
        for (int k = 0; k < 10; ++k) f << block;
    }
    const auto t0 = std::chrono::steady_clock::now();
    auto r = loadScenarioFile(p);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.errors.front().str().find("10.0 MiB, over the 8.0 MiB limit"), std::string::npos) << r.errors.front().str();
    EXPECT_NE(r.errors.front().str().find("junk.json"), std::string::npos);
    (void)ms;  // no timing assertion: the point is that nothing is read
    // Junk below the limit fails at its first byte.
    std::string small(1 << 20, '\x89');
    auto r2 = parseScenario(small, "small.bin");
    ASSERT_FALSE(r2.ok());
    EXPECT_EQ(r2.errors.front().str(), "small.bin:1:1: error: not a Seeker scenario: the file is not JSON (unexpected byte 0x89, expected a value)");
}

TEST(ScenarioIo, MissingFileAndDirectoryNameTheFile) {
    auto r = loadScenarioFile("/nonexistent/seeker.json");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.errors.front().str(), "/nonexistent/seeker.json: error: cannot open: No such file or directory");
    auto d = loadScenarioFile("/tmp");
    ASSERT_FALSE(d.ok());
    EXPECT_NE(d.errors.front().message.find("directory"), std::string::npos);
}

TEST(ScenarioIo, EveryTruncationOfAValidFileFailsCleanly) {
    const std::string text = readText(scenarioPath("env2.json"));
    for (size_t n = 0; n + 1 < text.size(); n += 7) {
        auto r = parseScenario(text.substr(0, n), "cut.json");
        EXPECT_FALSE(r.ok()) << "prefix of " << n << " bytes loaded";
        EXPECT_FALSE(r.value.has_value());
        ASSERT_FALSE(r.errors.empty());
        EXPECT_EQ(r.errors.front().file, "cut.json");
        EXPECT_GT(r.errors.front().line, 0);
    }
}

TEST(ScenarioIo, AtomicSaveLeavesTheOldFileWhenItCannotWrite) {
    TempDir dir;
    const std::string p = dir.path + "/keep.json";
    Status err;
    Scenario a;
    a.name = "first";
    ASSERT_TRUE((err = saveScenarioFile(p, a)));
    Scenario b;
    b.name = "second";
    {
        ReadOnlyDir ro(dir.path);
        EXPECT_FALSE((err = saveScenarioFile(p, b)));
    }
    EXPECT_NE(err.error.find(p), std::string::npos) << err;
    EXPECT_NE(err.error.find("Permission denied"), std::string::npos) << err;
    EXPECT_EQ(err.kind, ErrorKind::Denied) << err;
    auto back = loadScenarioFile(p);
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(back.value->name, "first");
    Status err2;
    EXPECT_FALSE((err2 = saveScenarioFile("/nonexistent-dir/x.json", Scenario{})));
    EXPECT_NE(err2.error.find("/nonexistent-dir/x.json"), std::string::npos);
}

TEST(ScenarioIo, DiskFullDuringSaveKeepsTheOldFileAndSaysWhy) {
    TempDir dir;
    const std::string p = dir.path + "/full.json";
    Status err;
    Scenario a = loadShipped("env4.json");
    a.name = "before";
    ASSERT_TRUE((err = saveScenarioFile(p, a))) << err;
    Scenario b = a;
    b.name = "after";
    {
        FileSizeCap disk(512);  // env4's text is several KiB
        EXPECT_FALSE((err = saveScenarioFile(p, b)));
    }
    EXPECT_NE(err.error.find(p), std::string::npos) << err;
    EXPECT_NE(err.error.find("write failed"), std::string::npos) << err;
    EXPECT_EQ(err.kind, ErrorKind::NoSpace) << err;
    auto back = loadScenarioFile(p);
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(back.value->name, "before");
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path), std::filesystem::directory_iterator()), 1)
        << "the temporary file was left behind";
}

TEST(ScenarioIo, SaveReplacesAtomicallyAndLeavesNoTemporaryFiles) {
    TempDir dir;
    const std::string p = dir.path + "/s.json";
    Status err;
    for (int k = 0; k < 5; ++k) {
        Scenario s;
        s.name = "v" + std::to_string(k);
        ASSERT_TRUE((err = saveScenarioFile(p, s))) << err;
    }
    int files = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir.path)) {
        (void)e;
        ++files;
    }
    EXPECT_EQ(files, 1);
    EXPECT_EQ(loadScenarioFile(p).value->name, "v4");
}

TEST(Validate, PolygonEdgeCasesAndObstacleOutsideTheWorld) {
    Scenario s;
    s.obstacles.push_back(PolygonObstacle{{Vec2(20, 20), Vec2(20.001, 20), Vec2(20, 25)}});
    auto e = validateScenario(s);
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e[0].path, "obstacles[0].points[0]");
    s.obstacles = {RectObstacle{Vec2(54, 20), Vec2(2, 2), 0.0}};
    e = validateScenario(s);
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e[0].path, "obstacles[0]");
    EXPECT_NE(e[0].message.find("outside the world"), std::string::npos);
    s.obstacles = {CircleObstacle{Vec2(20, 20), std::nan("")}};
    e = validateScenario(s);
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e[0].path, "obstacles[0].radius");
    Scenario inf;
    inf.uav.maxStep = std::numeric_limits<double>::infinity();
    e = validateScenario(inf);
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e[0].path, "uav.max_step");
}

// Names and descriptions reach terminals, SVG, reports and flight plans: control characters are
// refused where they stand (a NUL passed and made invalid SVG; an escape sequence reached the
// terminal raw), while a description keeps its line breaks.
TEST(ScenarioIo, ControlCharactersInTextsAreRefused) {
    auto nul = parseScenario(R"({"format": "seeker-scenario", "version": 2, "name": "bad\u0000name"})", "nul.json");
    ASSERT_FALSE(nul.ok());
    EXPECT_EQ(nul.errors[0].path, "name");
    EXPECT_NE(nul.errors[0].message.find("U+0000 at byte 3"), std::string::npos) << nul.errors[0].message;
    EXPECT_GT(nul.errors[0].line, 0);
    auto esc = parseScenario(R"({"format": "seeker-scenario", "version": 1, "name": "\u001b[31mred"})", "esc.json");
    ASSERT_FALSE(esc.ok());
    EXPECT_NE(esc.errors[0].str().find("name: holds the control character U+001B"), std::string::npos) << esc.errors[0].str();
    auto desc = parseScenario(R"({"format": "seeker-scenario", "version": 2, "description": "two\nlines\tand a tab"})", "d.json");
    EXPECT_TRUE(desc.ok()) << (desc.errors.empty() ? "" : desc.errors[0].str());
    auto bell = parseScenario(R"({"format": "seeker-scenario", "version": 2, "description": "ring\u0007"})", "b.json");
    ASSERT_FALSE(bell.ok());
    EXPECT_EQ(bell.errors[0].path, "description");
}

TEST(ScenarioIo, MessagesSayWhatWasFoundExactly) {
    // An array with a non-number says which item and what it is.
    auto nan = parseScenario(R"({"format": "seeker-scenario", "version": 1, "uav": {"start": ["NaN", 0]}})", "nan.json");
    ASSERT_FALSE(nan.ok());
    EXPECT_EQ(nan.errors[0].path, "uav.start");
    EXPECT_NE(nan.errors[0].message.find("found an array of 2 items, item 0 the string \"NaN\" (JSON numbers are finite)"), std::string::npos)
        << nan.errors[0].message;
    auto three = parseScenario(R"({"format": "seeker-scenario", "version": 1, "uav": {"start": [1, 2, 3]}})", "three.json");
    ASSERT_FALSE(three.ok());
    EXPECT_NE(three.errors[0].message.find("found an array of 3 items"), std::string::npos) << three.errors[0].message;
    // A value just outside its range is printed as written, not rounded into the range.
    std::string text = readText(scenarioPath("geo-tempelhof.json"));
    const size_t at = text.find("\"longitude\"");
    ASSERT_NE(at, std::string::npos);
    const size_t colon = text.find(':', at), end = text.find_first_of(",\n}", colon);
    text.replace(colon + 1, end - colon - 1, " 180.0001");
    auto lon = parseScenario(text, "lon.json");
    ASSERT_FALSE(lon.ok());
    EXPECT_EQ(lon.errors[0].path, "geo.longitude");
    EXPECT_NE(lon.errors[0].message.find("found 180.0001"), std::string::npos) << lon.errors[0].message;
    // A byte order mark before the document is no error.
    auto bom = parseScenario("\xEF\xBB\xBF" + readText(scenarioPath("env1.json")), "bom.json");
    EXPECT_TRUE(bom.ok()) << (bom.errors.empty() ? "" : bom.errors[0].str());
}
