#include "fuzz_targets.h"

#include "agent/train_config.h"
#include "env/environment.h"
#include "eval/trajectories.h"
#include "scenario/scenario_io.h"
#include "scenario/validate.h"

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
}

void trajectories(std::string_view bytes) { (void)parseTrajectories(bytes, "fuzz.json"); }

void trainConfig(std::string_view bytes) {
    auto r = parseTrainConfig(bytes, "fuzz.json");
    if (r.ok() && !parseTrainConfig(trainConfigToText(*r.value), "again.json").ok()) __builtin_trap();
}

}  // namespace seeker::fuzz
