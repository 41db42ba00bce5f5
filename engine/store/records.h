#pragma once
// The names the store keeps as text, as enum tables (MuJoCo's mjtTimer with mjTIMERSTRING): the
// kinds of run, their statuses and the series a training records. The database holds the names
// (docs/store.md); code passes the enums, so a misspelt name cannot be written or looked for.
#include <string>

namespace seeker {

enum class RunKind : int { Train, TrainGeneralist, Evaluate, Compare, Benchmark, Count };
extern const char* const kRunKindNames[int(RunKind::Count)];  // "train", "train-generalist", ...
inline const char* runKindName(RunKind k) { return kRunKindNames[int(k)]; }
// False when the name is not one of kRunKindNames (another program's, or a later Seeker's).
bool runKindFromName(const std::string& name, RunKind& out);
// In an operator's words ("training", "evaluation", "generalist training", ...); a stored name
// this Seeker does not know is returned as it is.
std::string runKindInWords(const std::string& storedName);

enum class RunStatus : int { Running, Completed, Failed, Cancelled, Interrupted, Count };
extern const char* const kRunStatusNames[int(RunStatus::Count)];
inline const char* runStatusName(RunStatus s) { return kRunStatusNames[int(s)]; }

// A training's series, by episode (per-map training) or by episode of the stream (the generalist).
enum class Series : int {
    EpisodeReward,
    EpisodeSteps,
    EpisodeVisited,
    CriticLoss,
    ActorLoss,
    Epsilon,
    StepsPerSecond,
    EvalSuccess,         // % of targets visited in an evaluation
    EvalEpisodeSuccess,  // % of evaluation episodes with every target visited
    EvalSteps,
    EvalHits,
    TrainingFoundShare,  // the generalist's collector: moving average of targets found (%)
    DemoShare,           // the share of episodes its teacher flies (%)
    ImitationLoss,
    EvalFoundAll,  // the generalist's validation: found-all %
    EvalMedianSteps,
    EvalFoundAllClassic,  // the same over its 55 x 55 missions only (a mixed family's validation)
    EvalFoundAllField,    // and over its real-scale ones
    Count
};
extern const char* const kSeriesNames[int(Series::Count)];
inline const char* seriesName(Series s) { return kSeriesNames[int(s)]; }

}  // namespace seeker
