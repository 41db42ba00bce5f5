#include "eval/record.h"

#include "eval/trajectories.h"
#include "scenario_io/scenario_io.h"
#include "store/store.h"

namespace seeker {

Status recordEvaluation(Store& store, const Scenario& s, RunKind kind, uint64_t seed, const std::string& configJson,
                        const std::vector<EvalResult>& results, int64_t& runId, const std::string& failure) {
    int64_t scenarioId = 0;
    Status st = store.upsertScenario(s.name, scenarioHash(s), scenarioToText(s), scenarioId);
    if (st) st = store.beginRun(kind, scenarioId, int64_t(seed), configJson, runId);
    if (!st) return st;
    for (const auto& r : results) {
        for (size_t k = 0; k < r.episodes.size() && st; ++k) {
            int64_t eid = 0;
            const EpisodeTrace& tr = r.episodes[k].trace;
            const bool keep = !tr.uav.empty() && tr.uav.size() <= kMaxStoredTrajectorySteps + 1;
            const std::string traj = keep ? trajectoryEpisodeJson(trajectoryFromEpisode(r.planner, r.episodes[k])).dump() : std::string();
            st = store.addEpisode(runId, r.planner, int(k), int64_t(r.episodes[k].outcome.seed), r.episodes[k].metrics.json().dump(), traj, eid);
        }
    }
    if (!st) {
        store.finishRun(runId, RunStatus::Failed, st.error);
        return st;
    }
    bool cancelled = false;
    for (const auto& r : results) cancelled = cancelled || r.cancelled;
    return !failure.empty() ? store.finishRun(runId, RunStatus::Failed, failure)
                            : store.finishRun(runId, cancelled ? RunStatus::Cancelled : RunStatus::Completed);
}

}  // namespace seeker
