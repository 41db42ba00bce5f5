#include "store/records.h"

namespace seeker {

const char* const kRunKindNames[int(RunKind::Count)] = {"train", "train-generalist", "eval", "compare", "benchmark"};
const char* const kRunStatusNames[int(RunStatus::Count)] = {"running", "completed", "failed", "cancelled", "interrupted"};
const char* const kSeriesNames[int(Series::Count)] = {
    "episode_reward",    "episode_steps",          "episode_visited",     "critic_loss",          "actor_loss",
    "epsilon",           "steps_per_second",       "eval_success",        "eval_episode_success", "eval_steps",
    "eval_hits",         "training_found_share",   "demo_share",          "imitation_loss",       "eval_found_all",
    "eval_median_steps", "eval_found_all_classic", "eval_found_all_field"};

namespace {
template <class E, int N> bool fromName(const char* const (&names)[N], const std::string& name, E& out) {
    for (int k = 0; k < N; ++k)
        if (name == names[k]) return out = E(k), true;
    return false;
}
}  // namespace

bool runKindFromName(const std::string& name, RunKind& out) { return fromName(kRunKindNames, name, out); }

std::string runKindInWords(const std::string& storedName) {
    static const char* const words[int(RunKind::Count)] = {"training", "generalist training", "evaluation", "comparison", "benchmark"};
    RunKind k;
    return runKindFromName(storedName, k) ? words[int(k)] : storedName;
}

}  // namespace seeker
