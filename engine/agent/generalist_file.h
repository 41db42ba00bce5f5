#pragma once
// The generalist's files (docs/agent.md, "The generalist"), in Seeker's checksummed container
// (core/blob_file.h) with magic "SEEKGENL": a JSON header (format, kind "policy" or
// "checkpoint", observation signature, settings, progress, the command) and the networks'
// parameters (for a checkpoint also the critics, targets, Adam's moments, temperature) as named
// float arrays. No LibTorch archive is read, so a hostile file meets only fuzzed code.
// GeneralistPolicy flies a file's actor.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "agent/generalist_config.h"
#include "agent/sac.h"
#include "core/blob_file.h"
#include "core/error.h"
#include "env/rollout.h"
#include "env/search_observation.h"

namespace seeker {

constexpr const char* kGeneralistMagic = "SEEKGENL";  // 8 bytes
constexpr size_t kMaxGeneralistFileBytes = size_t(256) << 20;

// The header as written (format "seeker-generalist" version 1, the settings' observation layout).
nlohmann::json generalistHeaderJson(const GeneralistFileHeader& h);

// A file read and checked once: its bytes, the container over them, the header.
class GeneralistFile {
public:
    GeneralistFile(const GeneralistFile&) = delete;
    GeneralistFile& operator=(const GeneralistFile&) = delete;
    // Null with a sentence when the bytes are not a sound generalist file of an observation layout
    // this build knows (2 or 3) with settings in range; path only names them.
    static std::unique_ptr<GeneralistFile> parse(std::string bytes, Status& error);
    static std::unique_ptr<GeneralistFile> read(const std::string& path, Status& error);
    const GeneralistFileHeader& header() const { return header_; }
    const BlobFile& blobs() const { return blobs_; }

private:
    GeneralistFile() = default;
    std::string bytes_;  // blobs_ views into these
    BlobFile blobs_;
    GeneralistFileHeader header_;
};

// True when the bytes begin with the generalist's magic.
bool hasGeneralistMagic(std::string_view bytes);

// How the actor's output becomes a move when the generalist flies alone (docs/agent.md, "How the
// generalist flies"). A student of a teacher whose choice jumps (belief-lookahead's best tour)
// outputs about the mean of two choices that score alike: a short vector whose direction swings
// from step to step, and the UAV dithers at part speed in the middle of the prior. Flown with
// momentum, the last move (in units of the step L) is added, times `momentum`, to the output
// before it is read as a heading; with fullStep the move is the whole step L, as most of the
// teacher's are. raw() is the actor's output as it is (what the guided search reads, and what
// the trainer's collector flies unless told otherwise: CollectorFlight).
struct ActorFlight {
    double momentum = 0.5;
    bool fullStep = true;
    static constexpr ActorFlight raw() { return {0.0, false}; }
};
// One step of it: the move for the actor's output (ux, uy), given the last move in units of L
// (none at an episode's start), which becomes this one's (raw neither reads nor keeps it).
Action flyActorOutput(double ux, double uy, double maxStep, const ActorFlight& flight, std::optional<Vec2>& lastMove);

class GeneralistPolicy : public Policy {
public:
    // shield: the actor's moves pass through shieldAction (planners/flight.h), as flown in the
    // product; false flies the bare actor (its figures are reported beside).
    // uav: which UAV of a team it flies, on that UAV's own observation (decentralised execution).
    // flight: how its output is flown (ActorFlight; raw() for a prior that only lends its heading).
    GeneralistPolicy(SacActor actor, const Environment& env, bool shield = true, int uav = 0, ActorFlight flight = {});
    std::string name() const override { return "generalist"; }
    void beginEpisode(uint64_t) override { lastMove_.reset(); }
    Action act(const std::vector<float>& observation) override;

private:
    static int observationOf(const SacActor& a);
    ActorFlight flight_;
    std::optional<Vec2> lastMove_;
    SacActor actor_;
    SearchObservation obs_;
    const Environment& env_;
    bool shield_;
    int uav_;
    double maxStep_;
    torch::Tensor in_;
};
std::unique_ptr<Policy> makeGeneralistPolicy(const GeneralistFile& f, const Environment& env, Status& error, int uav = 0, ActorFlight flight = {});

}  // namespace seeker
