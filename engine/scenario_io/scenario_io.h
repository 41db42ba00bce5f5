#pragma once
// Scenario files: versioned JSON ("format": "seeker-scenario", "version": 1 or 2), one loader
// per version, each producing the one in-memory model; files are written as version 2.
// Loading never throws and never half-loads: it yields a complete, valid Scenario or
// diagnostics that name the file, the line and column, the field and the problem.
#include <nlohmann/json.hpp>

#include <string>
#include <string_view>

#include "core/diagnostic.h"
#include "scenario/scenario.h"

namespace seeker {

constexpr const char* kScenarioFormat = "seeker-scenario";
constexpr int kScenarioVersion = 2;
constexpr size_t kMaxScenarioFileBytes = 8u << 20;

// Full: a scenario ready to fly. Draft: what the editor may hold and must reopen (a save in
// progress, an autosave): well-formed, every field in range, but the scene may be unfinished
// (an obstacle over the UAV's start, no route to the goal yet); the editor shows those itself.
enum class ScenarioChecks { Full, Draft };

// label names the input in diagnostics (usually the path as the user gave it).
Loaded<Scenario> parseScenario(std::string_view text, const std::string& label, ScenarioChecks checks = ScenarioChecks::Full);
Loaded<Scenario> loadScenarioFile(const std::string& path, ScenarioChecks checks = ScenarioChecks::Full);

// The current version's representation, every field written.
nlohmann::ordered_json scenarioToJson(const Scenario& s);
// Pretty text: objects indented, arrays without objects on one line.
std::string scenarioToText(const Scenario& s);
std::string prettyJson(const nlohmann::ordered_json& j);
// Writes s to path (core/file_io.h's writer); the failure's sentence names path.
Status saveScenarioFile(const std::string& path, const Scenario& s);

// A list of obstacles on its own ("format": "seeker-obstacles"), for the clipboard and for
// import: each obstacle read and checked as in a scenario file.
std::string obstaclesToText(const std::vector<Obstacle>& obstacles);
Loaded<std::vector<Obstacle>> parseObstacles(std::string_view text, const std::string& label);

// Content address of a scenario: SHA-256 of its canonical compact JSON.
std::string scenarioHash(const Scenario& s);

}  // namespace seeker
