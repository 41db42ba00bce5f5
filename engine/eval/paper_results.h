#pragma once
// The paper's published numbers (MODEL.md, Tables II and III), to print beside ours.
#include <optional>
#include <string>

namespace seeker {

struct PaperRow {
    const char* table;     // "II" or "III"
    const char* scenario;  // Seeker's scenario name
    const char* label;     // as the paper names the row
    const char* hash;      // the shipped scenario's content hash (scenarioHash): the row is the paper's only for that map
    double successDdpg, successBench;
    double pathDdpg, pathBench;
    double stepsDdpg, stepsBench;
    double hitsDdpg, hitsBench;
};

inline const PaperRow kPaperRows[] = {
    {"II", "env1", "env1", "f73e92923c03ce07977f8316778f8448365966bde779a406d0aa2884265ba53c", 100, 100, 26.01, 24.56, 6, 17, 0, 0},
    {"II", "env2", "env2", "4d9e7b71863014eb8bf982c31203a0b21c8d674dd97f200c5488a657ced5b55b", 95, 100, 32.41, 26.97, 7, 18, 0, 0},
    {"II", "env3", "env3", "98c9da0fb6c18e35a9aaed2c38df05f3556b394f314322f49ef66744dc1ebbdd", 95, 100, 31.63, 26.56, 9, 15, 0, 0},
    {"II", "env4", "env4", "e2bc0b32ffab9301a8e170ff0f9a96f057dff0cfec796ea4a10394de6e437b04", 95, 100, 43.62, 25.14, 14, 19, 0, 0},
    {"III", "env3-targets-3", "3 targets", "a4439276f3fb36e5aee8885a4aa08f1cd99f288e31468aee6913593ee007d010", 95, 100, 30.6, 23.56, 19, 19, 0.1, 0},
    {"III", "env3-targets-5", "5 targets", "fdee7f1881dae19621aa13cbb9618a26001527d62b9a90d7fa5d3d0d6faf76aa", 90, 100, 42.2, 24.6, 20, 20, 0.2, 0},
    {"III", "env3-targets-8", "8 targets", "84c52882a95cd5cdcc862589dcc2234b2aa7f7310e056a9e11c58ae787be1f8a", 90, 100, 44.72, 27.38, 24, 25, 0.3, 0},
    {"III", "env3-targets-12", "12 targets", "328a8679abab331a3c9abeb0e87e8195c3389a70bef1c11bf1d56825d1b3fb21", 86.7, 100, 45.89, 29.38, 29, 27,
     0.37, 0},
};

// The row named for a scenario, whatever its content (compare.h's paperRowFor checks the content).
inline std::optional<PaperRow> paperRowNamed(const std::string& scenarioName) {
    for (const auto& r : kPaperRows)
        if (scenarioName == r.scenario) return r;
    return std::nullopt;
}

}  // namespace seeker
