#include <iostream>

#include "cli/args.h"
#include "cli/commands.h"
#include "core/file_io.h"
#include "render/svg.h"
#include "scenario/scenario_io.h"

namespace seeker::cli {

namespace {
const char* kRenderHelp = R"(Usage: seeker-cli render FILE -o OUT.svg [--seed S] [--no-routes]

Draws the scenario FILE as SVG: obstacles, start zone S0, goal area, UAV start with its
field of observation, and the targets' routes for episode seed S (default 0).
)";
}

int cmdRender(const Argv& a) {
    if (wantsHelp(a)) {
        std::cout << kRenderHelp;
        return kExitOk;
    }
    Args args;
    std::string err;
    if (!args.parse(a, {{"--output", "-o", true}, {"--seed", "", true}, {"--no-routes", "", false}}, err))
        return usageError("render", err);
    if (args.positional().size() != 1) return usageError("render", "give exactly one scenario FILE");
    if (!args.has("--output")) return usageError("render", "-o OUT.svg is required");
    unsigned long long seed = 0;
    if (!args.unsignedInt("--seed", seed, err)) return usageError("render", err);
    auto r = loadScenarioFile(args.positional()[0]);
    if (!r.ok()) {
        for (const auto& d : r.errors) std::cerr << d.str() << "\n";
        return kExitFailure;
    }
    SvgOptions opt;
    opt.routeSeed = seed;
    opt.showRoutes = !args.has("--no-routes");
    const std::string out = *args.value("--output");
    if (!writeFileAtomic(out, renderScenarioSvg(*r.value, opt), err)) {
        std::cerr << "seeker-cli render: error: " << out << ": " << err << "\n";
        return kExitFailure;
    }
    std::cout << "wrote " << out << "\n";
    return kExitOk;
}

}  // namespace seeker::cli
