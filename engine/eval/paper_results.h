#pragma once
// The paper's published numbers (MODEL.md, Tables II and III), to print beside ours.
#include <optional>
#include <string>

namespace seeker {

struct PaperRow {
    const char* table;     // "II" or "III"
    const char* scenario;  // Seeker's scenario name
    const char* label;     // as the paper names the row
    double successDdpg, successBench;
    double pathDdpg, pathBench;
    double stepsDdpg, stepsBench;
    double hitsDdpg, hitsBench;
};

inline const PaperRow kPaperRows[] = {
    {"II", "env1", "env1", 100, 100, 26.01, 24.56, 6, 17, 0, 0},
    {"II", "env2", "env2", 95, 100, 32.41, 26.97, 7, 18, 0, 0},
    {"II", "env3", "env3", 95, 100, 31.63, 26.56, 9, 15, 0, 0},
    {"II", "env4", "env4", 95, 100, 43.62, 25.14, 14, 19, 0, 0},
    {"III", "env3-targets-3", "3 targets", 95, 100, 30.6, 23.56, 19, 19, 0.1, 0},
    {"III", "env3-targets-5", "5 targets", 90, 100, 42.2, 24.6, 20, 20, 0.2, 0},
    {"III", "env3-targets-8", "8 targets", 90, 100, 44.72, 27.38, 24, 25, 0.3, 0},
    {"III", "env3-targets-12", "12 targets", 86.7, 100, 45.89, 29.38, 29, 27, 0.37, 0},
};

inline std::optional<PaperRow> paperRowFor(const std::string& scenarioName) {
    for (const auto& r : kPaperRows)
        if (scenarioName == r.scenario) return r;
    return std::nullopt;
}

}  // namespace seeker
