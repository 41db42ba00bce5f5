#pragma once
// How well the belief tracks the truth (SEARCH.md's proof of a correct filter): over episodes,
// the share of (step, unvisited target) pairs whose true position lies in, or within one cell
// of, a cell with non-zero belief, and the mean log-likelihood of the truth under the belief
// beside the same figure for a uniform map over the free cells. Both smooth over the 3 x 3
// cells around the truth, so a target on a cell's edge counts fairly.
#include <cstdint>

#include "env/rollout.h"

namespace seeker {

struct BeliefConsistency {
    long long samples = 0;     // (step, unvisited target) pairs
    long long inSupport = 0;   // truth's cell or a neighbour has mass
    long long inCell = 0;      // truth's own cell has mass
    double logLikelihood = 0;  // sum over samples of log(mean mass of the 3 x 3 cells around the truth)
    double logUniform = 0;     // the same for a uniform map over the free cells
    long long resets = 0;      // grids that lost all mass and were re-spread
    double supportShare() const { return samples ? double(inSupport) / double(samples) : 1.0; }
    double cellShare() const { return samples ? double(inCell) / double(samples) : 1.0; }
    double meanLogLikelihood() const { return samples ? logLikelihood / double(samples) : 0.0; }
    double meanLogUniform() const { return samples ? logUniform / double(samples) : 0.0; }
    BeliefConsistency& operator+=(const BeliefConsistency& o);
};

// Flies `episodes` episodes from seed (seed + k) with the policy and scores the belief at every
// step (the environment must have been built with the belief).
BeliefConsistency measureBeliefConsistency(Environment& env, Policy& policy, uint64_t seed, int episodes);

// Flies toward the cell of highest combined belief at full speed: a simple searcher that reads
// only the belief (what the UAV may know), used to exercise the filter's negative information.
class BeliefPeakPolicy : public Policy {
public:
    explicit BeliefPeakPolicy(const Environment& env) : env_(env) {}
    std::string name() const override { return "belief-peak"; }
    Action act(const std::vector<float>& observation) override;

private:
    const Environment& env_;
};

}  // namespace seeker
