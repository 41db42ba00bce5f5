#include "fuzz_targets.h"

#include <sstream>

#include "agent/train_config.h"
#include "oracle/time_optimal.h"
#include "env/environment.h"
#include "eval/trajectories.h"
#include "scenario_io/scenario_io.h"
#include "scenario_io/validate.h"

namespace seeker::fuzz {

void scenario(std::string_view bytes) {
    auto r = parseScenario(bytes, "fuzz.json");
    if (!r.ok()) return;
    // A scenario the loader accepts must be usable: saved, reloaded equal, simulated.
    auto back = parseScenario(scenarioToText(*r.value), "again.json");
    if (!back.ok() || !(*back.value == *r.value)) __builtin_trap();
    if (r.value->world.width * r.value->world.height > 1e6) return;  // keep runs short
    Environment env(*r.value);
    env.reset(1);
    for (int k = 0; k < 5 && !env.done(); ++k) env.step(Action{1.0, 0.5 * k});
    // The belief stays a distribution over free cells (or is off).
    if (const Belief* b = env.belief())
        for (size_t i = 0; i < b->targets(); ++i) {
            if (!b->active(i)) continue;
            double sum = 0;
            for (float v : b->grid(i)) sum += v;
            if (!(sum > 0.999 && sum < 1.001)) __builtin_trap();
        }
    // The oracle plans on whatever the loader accepts: a plan is as long as its steps say.
    if (r.value->episode.maxSteps > 200) return;
    TimeOptimalPlanner oracle(env);
    env.reset(2);
    oracle.beginEpisode(2);
    const OraclePlan& p = oracle.firstPlan();
    if (p.steps >= 0 && p.waypoints.size() != size_t(p.steps - p.startStep)) __builtin_trap();
    for (int k = 0; k < 5 && !env.done(); ++k) env.step(oracle.act(env.observation()));
}

void trajectories(std::string_view bytes) {
    auto whole = parseTrajectories(bytes, "fuzz.json");
    // Read as a stream too: what it accepts, a whole read accepts with the same episodes.
    std::istringstream in{std::string(bytes)};
    size_t streamed = 0;
    auto st = streamTrajectories(
        in, "fuzz.json", [](const Scenario&) {}, [&](size_t, TrajectoryEpisode&&) { return ++streamed > 0; });
    if (st.ok() && (!whole.ok() || whole.value->episodes.size() != streamed)) __builtin_trap();
}

void trainConfig(std::string_view bytes) {
    auto r = parseTrainConfig(bytes, "fuzz.json");
    if (r.ok() && !parseTrainConfig(trainConfigToText(*r.value), "again.json").ok()) __builtin_trap();
}

}  // namespace seeker::fuzz
