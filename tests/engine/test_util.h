#pragma once
#include <string>

#include "scenario/scenario.h"
#include "scenario_io/scenario_io.h"

namespace seeker::test {

inline std::string scenarioPath(const std::string& name) { return std::string(SEEKER_SCENARIO_DIR) + "/" + name; }
inline std::string dataPath(const std::string& name) { return std::string(SEEKER_TEST_DATA_DIR) + "/" + name; }

inline Scenario loadShipped(const std::string& name) {
    auto r = loadScenarioFile(scenarioPath(name));
    if (!r.ok()) throw std::runtime_error("cannot load " + name + ": " + r.errors.front().str());
    return *r.value;
}

inline const char* kShipped[] = {"env1.json",
                                 "env2.json",
                                 "env3.json",
                                 "env4.json",
                                 "env3-targets-3.json",
                                 "env3-targets-5.json",
                                 "env3-targets-8.json",
                                 "env3-targets-12.json",
                                 "search1.json",
                                 "search2.json",
                                 "search3.json",
                                 "search4.json",
                                 "search3-targets-5.json",
                                 "search3-targets-8.json",
                                 "search3-targets-12.json",
                                 "search3-noisy.json"};
inline const char* kShippedSearch[] = {"search1.json",
                                       "search2.json",
                                       "search3.json",
                                       "search4.json",
                                       "search3-targets-5.json",
                                       "search3-targets-8.json",
                                       "search3-targets-12.json",
                                       "search3-noisy.json"};
// The real-scale missions (SCALE.md, tools/make-field-scenarios.sh).
inline const char* kShippedField[] = {
    "field1.json",          "field2.json", "field3.json", "field4.json", "field-large.json", "field3-noisy.json", "field3-targets-12.json",
    "field2-endurance.json"};

// A temporary directory removed at the end of the test.
struct TempDir {
    std::string path;
    TempDir();
    ~TempDir();
};

}  // namespace seeker::test
