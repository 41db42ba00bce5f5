#include "agent/generalist_config.h"

#include "scenario_io/field_io.h"

namespace seeker {

std::vector<Diagnostic> validateGeneralistConfig(const GeneralistConfig& c) {
    std::vector<Diagnostic> errs;
    GeneralistConfig copy = c;  // fields() visits mutable references
    RangeChecker rc("", errs);
    copy.fields(rc);
    if (c.rlWeight == 0 && (c.demoShare == 0 || c.bcWeight == 0)) {
        Diagnostic d;
        d.path = c.demoShare == 0 ? "demonstrations.share" : "demonstrations.bc_weight";
        d.message = "must be above 0 when demonstrations.rl_weight is 0 (the actor learns by imitation only)";
        errs.push_back(std::move(d));
    }
    if (c.rlWeight == 0 && c.criticWarmup > 0) {
        Diagnostic d;
        d.path = "demonstrations.critic_warmup";
        d.message = "must be 0 when demonstrations.rl_weight is 0 (no critic learns)";
        errs.push_back(std::move(d));
    }
    return errs;
}

GeneralistConfig legacyGeneralistConfig() {
    GeneralistConfig c;
    c.observation = 2;
    c.teacher = GeneralistTeacher::BeliefGreedy;
    c.family = GeneralistFamily::Classic;
    return c;
}

nlohmann::ordered_json generalistConfigJson(const GeneralistConfig& c) {
    nlohmann::ordered_json j = nlohmann::ordered_json::object();
    GeneralistConfig copy = c;
    FieldWriter w(j);
    copy.fields(w);
    return j;
}

}  // namespace seeker
