#include "agent/generalist_file.h"

#include <cmath>
#include <cstring>

#include "agent/torch_setup.h"
#include "core/file_io.h"
#include "core/format.h"
#include "json/json_reader.h"
#include "planners/flight.h"
#include "scenario_io/field_io.h"

namespace seeker {

namespace {

constexpr const char* kFormat = "seeker-generalist";
constexpr int kVersion = 1;

const char* kindName(GeneralistFileKind k) { return k == GeneralistFileKind::Checkpoint ? "checkpoint" : "policy"; }

// The header's fields by type; false with the reason on the first wrong one.
bool readHeader(const nlohmann::json& h, GeneralistFileHeader& out, std::string& error) {
    try {
        const std::string kind = h.value("kind", std::string());
        if (kind != "policy" && kind != "checkpoint") return error = "the generalist file's kind is neither policy nor checkpoint", false;
        out.kind = kind == "checkpoint" ? GeneralistFileKind::Checkpoint : GeneralistFileKind::Policy;
        out.observation = h.value("observation", std::string());
        out.programVersion = h.value("program_version", std::string());
        out.command = h.value("command", std::string());
        out.steps = h.value("steps", int64_t(0));
        out.updates = h.value("updates", int64_t(0));
        out.episodes = h.value("episodes", int64_t(0));
        out.validationFoundAll = h.value("validation_found_all", -1.0);
        out.validationMedianSteps = h.value("validation_median_steps", 0.0);
        if (h.contains("adam_steps")) out.adamSteps = h["adam_steps"];
    } catch (const nlohmann::json::exception&) {
        return error = "the generalist file's header is damaged", false;
    }
    if (!h.contains("config") || !h["config"].is_object()) return error = "the generalist file's settings are missing", false;
    std::vector<Diagnostic> errs;
    out.config = legacyGeneralistConfig();  // a field a file does not have was not a choice then
    FieldReader r(h["config"], "config", errs);
    out.config.fields(r);
    r.finish();
    for (auto& d : validateGeneralistConfig(out.config)) errs.push_back(std::move(d));
    if (!errs.empty()) return error = "the generalist file's settings are damaged: " + errs.front().path + " " + errs.front().message, false;
    if (searchObservationVersionOf(out.observation) != out.config.observation)
        return error = "the generalist file's settings name observation " + std::to_string(out.config.observation) + " but its layout is " +
                       out.observation,
               false;
    return true;
}

// Every layout this build knows, for a message: "seeker-obs/2 ..., ... and seeker-obs/5 ...".
std::string knownLayouts() {
    std::vector<std::string> layouts;
    for (int v = kOldestSearchObservation; v <= kNewestSearchObservation; ++v) layouts.push_back(searchObservationShape(v).layout.signature());
    return wordList(layouts, "and");
}

}  // namespace

nlohmann::json generalistHeaderJson(const GeneralistFileHeader& h) {
    const nlohmann::ordered_json config = generalistConfigJson(h.config);
    return {{"format", kFormat},
            {"version", kVersion},
            {"kind", kindName(h.kind)},
            {"observation", searchObservationShape(h.config.observation).layout.signature()},
            {"program_version", h.programVersion},
            {"command", h.command},
            {"steps", h.steps},
            {"updates", h.updates},
            {"episodes", h.episodes},
            {"validation_found_all", h.validationFoundAll},
            {"validation_median_steps", h.validationMedianSteps},
            {"adam_steps", h.adamSteps},
            {"config", nlohmann::json::parse(config.dump())}};
}

bool hasGeneralistMagic(std::string_view bytes) { return bytes.size() >= 8 && std::memcmp(bytes.data(), kGeneralistMagic, 8) == 0; }

std::unique_ptr<GeneralistFile> GeneralistFile::parse(std::string bytes, Status& error) {
    std::unique_ptr<GeneralistFile> f(new GeneralistFile);
    f->bytes_ = std::move(bytes);
    std::string why;
    if (!f->blobs_.parse(f->bytes_, kGeneralistMagic, why))
        return error = Status::failure("not a sound Seeker generalist file: " + why, ErrorKind::Damaged), nullptr;
    const nlohmann::json& h = f->blobs_.header();
    const auto version = h.is_object() ? h.find("version") : h.end();
    if (jsonStringField(h, "format") != kFormat || version == h.end() || !version->is_number_integer() || *version != kVersion)
        return error = Status::failure("not a Seeker generalist file of version 1", ErrorKind::Unsupported), nullptr;
    if (searchObservationVersionOf(jsonStringField(h, "observation")) == 0)
        return error = Status::failure("the generalist was trained on observation layout " + jsonStringField(h, "observation", "?") +
                                           ", which this Seeker does not build (it builds " + knownLayouts() + ")",
                                       ErrorKind::Unsupported),
               nullptr;
    if (!readHeader(h, f->header_, why)) return error = Status::failure(why, ErrorKind::Damaged), nullptr;
    return f;
}

std::unique_ptr<GeneralistFile> GeneralistFile::read(const std::string& path, Status& error) {
    std::string bytes;
    if (error = readFileLimited(path, kMaxGeneralistFileBytes, bytes); !error) return nullptr;
    return parse(std::move(bytes), error);
}

Action flyActorOutput(double ux, double uy, double maxStep, const ActorFlight& flight, std::optional<Vec2>& lastMove) {
    if (!(flight.momentum > 0) && !flight.fullStep) return actionFromUnit(ux, uy, maxStep);  // raw: the output as it is
    Vec2 u(ux, uy);
    if (lastMove) u += flight.momentum * *lastMove;
    const double n = u.norm();
    if (!(n > 1e-9) || !std::isfinite(n)) {
        lastMove = Vec2(0, 0);
        return actionFromUnit(0.0, 0.0, maxStep);
    }
    if (flight.fullStep || n > 1.0) u /= n;
    lastMove = u;
    return actionFromUnit(u.x(), u.y(), maxStep);
}

GeneralistPolicy::GeneralistPolicy(SacActor actor, const Environment& env, bool shield, int uav, ActorFlight flight)
    : flight_(flight),
      actor_(std::move(actor)),
      obs_(UavKnowledge(env, uav), observationOf(actor_)),
      env_(env),
      shield_(shield),
      uav_(uav),
      maxStep_(env.memberScenario(uav).uav.maxStep) {
    in_ = torch::empty({1, actor_->enc->inputs()});
}

int GeneralistPolicy::observationOf(const SacActor& a) { return a->enc->observation; }

Action GeneralistPolicy::act(const std::vector<float>&) {
    torch::NoGradGuard ng;
    const auto& o = obs_.build();
    std::memcpy(in_.data_ptr<float>(), o.data(), sizeof(float) * o.size());
    const torch::Tensor u = torch::tanh(actor_->forward(in_).first);
    const float* p = u.data_ptr<float>();
    const Action a = flyActorOutput(p[0], p[1], maxStep_, flight_, lastMove_);
    return shield_ ? shieldAction(env_.world(), env_.uav(uav_), a, env_.memberScenario(uav_).uav.bodyRadius) : a;
}

std::unique_ptr<Policy> makeGeneralistPolicy(const GeneralistFile& f, const Environment& env, Status& error, int uav, ActorFlight flight) {
    if (!env.mission()->belief())
        return error = Status::failure("the generalist needs the belief, and this mission was built without it", ErrorKind::BadInput), nullptr;
    SacActor actor(f.header().config.sac.hidden, f.header().config.observation);  // in range: the file was checked
    std::string why;
    if (!SacAgent::readModule(f.blobs(), "actor", *actor, why))
        return error = Status::failure("the generalist's actor cannot be read: " + why, ErrorKind::Damaged), nullptr;
    actor->eval();
    useSingleThreadedMath();
    return std::make_unique<GeneralistPolicy>(actor, env, true, uav, flight);
}

}  // namespace seeker
