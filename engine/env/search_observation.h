#pragma once
// The observations for unknown maps and unknown targets (docs/agent.md), of fixed size whatever
// the map, its size or the number of targets, built only from what the UAV may know
// (UavKnowledge: the map, its own state, the belief, what it has sensed). Version 1
// (Environment::observation) stays for the paper's tables.
//
// "seeker-obs/2" (the generalist of rounds 1-2, tied to a 55 x 55 world by its reach):
//  - an egocentric crop, 15 x 15 cells of a third of the field-of-observation radius around the
//    UAV, two channels: the belief's mass in each cell (a share of the whole mass, x 30, capped
//    at 1) and occupancy (an obstacle or outside the world);
//  - the whole map's belief coarsened to 8 x 8 (shares of the mass, x 8, capped at 1);
//  - a vector: the UAV's position in the world (x / W, y / H), t / T, the step length over the
//    sensing radius, 16 obstacle rays (walls included, over 2 L, as fractions), the direction and
//    distance to the belief's distance-discounted peak, the share of targets visited, and 8 target
//    slots (present and unvisited, in sight now, offset of the last sighting over the sensing
//    radius (capped at 4), steps since over T); targets beyond 8 are left out of the slots, and
//    a mission with more is still flown (their belief is in the maps).
//
// "seeker-obs/3" (scale-free: every length in units of the sensing radius r or the step L):
//  - three egocentric maps of 11 x 11 cells around the UAV, of r/2, 2 r and 8 r a side (so they
//    reach 2.75 r, 11 r and 44 r each way), two channels each: the belief's share of the whole
//    mass in the cell on a log scale (log(1 + 1000 s) / log 1001) and the share of the cell
//    blocked (an obstacle or outside the world);
//  - the whole map's belief coarsened to 8 x 8, on the same log scale;
//  - a vector: x / W, y / H, t / T, L / r (capped at 4), the world's side over r (log), 16 rays,
//    the direction to the belief's discounted peak and its distance over r (log), the share of
//    the mass inside each egocentric map, the share of targets visited, the endurance (limited,
//    the share left, the unit direction home and the straight way home over the range left), and
//    the same 8 target slots as version 2.
//
// "seeker-obs/4" (version 3 and where the targets are heading): each egocentric map has a third
// channel, the motion law's particles (env/target_particles.h, the cloud belief-lookahead plans
// on) predicted to the steps the UAV needs to fly half that map's reach (at most 60), their
// weight's share in the cell on the same log scale. The rest is version 3's.
//
// "seeker-obs/5" (version 4 and the UAV's own last move): version 4 with two values more at the
// end, the UAV's displacement over its last step over L (x, y; zero at the start). The teacher
// keeps flying to the viewpoint it chose unless another is clearly better; a student that sees
// only the present cannot tell which of two near-equal choices it was flying to.
#include <memory>
#include <string>
#include <vector>

#include "env/environment.h"
#include "env/knowledge.h"
#include "env/target_particles.h"

namespace seeker {

struct SearchObservationLayout {       // seeker-obs/2
    static constexpr int kCrop = 15;   // egocentric cells per side
    static constexpr int kCoarse = 8;  // whole-map belief cells per side
    static constexpr int kRays = 16;
    static constexpr int kTargetSlots = 8;
    static constexpr int kPerTarget = 5;
    static constexpr int kCropChannels = 2;
    static constexpr int kImageSize = kCropChannels * kCrop * kCrop;  // first in the vector, channel-major
    static constexpr int kCoarseSize = kCoarse * kCoarse;
    static constexpr int kVectorSize = 2 + 1 + 1 + kRays + 3 + 1 + kTargetSlots * kPerTarget;
    static constexpr int kSize = kImageSize + kCoarseSize + kVectorSize;
    static ObservationLayout layout();  // its blocks and signature ("seeker-obs/2 ...")
};

struct ScaleFreeObservationLayout {  // seeker-obs/3
    static constexpr int kScales = 3;
    static constexpr int kCells = 11;          // per side of each egocentric map
    static constexpr double kFirstCell = 0.5;  // the first map's cell over r; each next one 4 x larger
    static constexpr int kScaleStep = 4;
    static constexpr int kChannels = 2 * kScales;  // belief and blocked per scale
    static constexpr int kImageSize = kChannels * kCells * kCells;
    static constexpr int kCoarse = 8;
    static constexpr int kCoarseSize = kCoarse * kCoarse;
    static constexpr int kRays = 16;
    static constexpr int kEndurance = 5;
    static constexpr int kTargetSlots = 8;
    static constexpr int kPerTarget = 5;
    static constexpr int kVectorSize = 2 + 1 + 1 + 1 + kRays + 3 + kScales + 1 + kEndurance + kTargetSlots * kPerTarget;
    static constexpr int kSize = kImageSize + kCoarseSize + kVectorSize;
    static ObservationLayout layout();  // "seeker-obs/3 ..."
};

struct ForecastObservationLayout : ScaleFreeObservationLayout {  // seeker-obs/4
    static constexpr int kPerScale = 3;                          // belief, blocked, forecast
    static constexpr int kChannels = kPerScale * kScales;
    static constexpr int kImageSize = kChannels * kCells * kCells;
    static constexpr int kSize = kImageSize + kCoarseSize + kVectorSize;
    static constexpr int kMaxForecast = 60;  // steps
    static constexpr int kParticles = 600;   // on a prior of 3 600 unit^2 (TargetParticles::countFor)
    static ObservationLayout layout();       // "seeker-obs/4 ..."
};

struct LastMoveObservationLayout : ForecastObservationLayout {  // seeker-obs/5
    static constexpr int kLastMove = 2;
    static constexpr int kVectorSize = ScaleFreeObservationLayout::kVectorSize + kLastMove;
    static constexpr int kSize = kImageSize + kCoarseSize + kVectorSize;
    static ObservationLayout layout();  // "seeker-obs/5 ..."
};

// The versions this build knows: every one from the oldest to the newest.
constexpr int kOldestSearchObservation = 2;
constexpr int kNewestSearchObservation = 5;
constexpr int kLatestSearchObservation = 4;  // the default: the shipped generalist's (since 2026-12-24)
constexpr bool knownSearchObservation(int version) { return version >= kOldestSearchObservation && version <= kNewestSearchObservation; }
// Them in words for messages: "2, 3, 4 or 5".
std::string searchObservationVersions();

// What a network needs to know of a search observation's version: its image (channels x cells x
// cells, channel-major, first), then the flat rest; and each value's bounds.
struct SearchObservationShape {
    int version = kLatestSearchObservation;
    int channels = 0, cells = 0;
    int imageSize = 0, restSize = 0, size = 0;
    ObservationLayout layout;
    std::vector<float> low, high;
};
// The shape of a known version (another version: version 3's).
const SearchObservationShape& searchObservationShape(int version);
// The version whose signature that is; 0 for none this build knows.
int searchObservationVersionOf(const std::string& signature);

// Builds the observation for the UAV's current state. Reuses its buffers between calls.
class SearchObservation {
public:
    explicit SearchObservation(UavKnowledge k, int version = kLatestSearchObservation);
    ~SearchObservation();
    SearchObservation(SearchObservation&&) noexcept;
    const std::vector<float>& build();
    int version() const { return version_; }
    // The combined belief and its mass as the last build() read them (the episode's current
    // belief until the next step): for callers that need it too, without combining it again.
    const std::vector<float>& belief() const { return belief_; }
    double beliefMass() const { return mass_; }

private:
    void crop(float* out);
    void coarse(float* out);
    void vector(float* out);
    // Version 3.
    void scaleMaps(float* out);
    // Version 4: the particles brought to this step (reset at an episode's start), predicted.
    void forecastChannels(float* out, const double* cells);
    void blockedChannel(float* out, double cell, int scale);
    void scaleFreeVector(float* out);
    float* rays(float* o);
    float* peak(float* o, bool scaleFree);
    float* targetSlots(float* o);
    float* endurance(float* o);
    // Version 3 on: the belief's mass in each cell of the egocentric maps and the whole-map
    // summary, its whole mass and each row's heaviest cell, in one pass over the support.
    void binBelief();
    void mapIndices(const BeliefModel& m);
    void coarseSummary(float* out) const;
    double scaleCell(int scale) const;
    double supportMass() const;
    void buildBlockedRaster();
    double blockedShare(double x0, double y0, double x1, double y1) const;
    // f(idx, column, row) for every belief cell with mass (all inside the support), in the
    // belief's order.
    template <class Fn> void forEachBeliefCell(int nx, Fn&& f) const {
        for (int row = support_.j0; row <= support_.j1; ++row)
            for (int col = support_.i0; col <= support_.i1; ++col) {
                const size_t idx = size_t(row) * size_t(nx) + size_t(col);
                if (belief_[idx] > 0) f(idx, col, row);
            }
    }

    UavKnowledge k_;
    int version_;
    std::vector<float> obs_, belief_;
    Belief::Box support_;  // belief_ holds no mass outside it
    double mass_ = 0;
    // Version 3: the world's blocked cells (raster_ of rasterCell_ a side, nx_ x ny_) as a
    // summed-area table, built at the first build.
    std::vector<int> sat_;
    double rasterCell_ = 0;
    int nx_ = 0, ny_ = 0;
    double inMap_[ScaleFreeObservationLayout::kScales] = {};
    // The map cell of each belief column and row (version 2: the coarse map's; version 3 on: each
    // scale's, then the summary's), rebuilt every build.
    std::vector<int> colOf_, rowOf_;
    // Version 3 on, binBelief's: the shares summed per map cell (the scales' maps, then the
    // summary), the support's columns cut where a map's cell changes, each row's heaviest cell.
    static constexpr int kBinnedMaps = ScaleFreeObservationLayout::kScales + 1;
    std::vector<float> binned_;
    struct Segment {
        int first, last;
    };
    std::vector<Segment> segments_;
    std::vector<float> rowMax_;
    // Version 4: the cloud, the episode and step it was last brought to, its forecast.
    std::unique_ptr<TargetParticles> particles_;
    uint64_t particlesSeed_ = 0;
    int particlesT_ = -1;
    std::vector<Vec2> forecast_;
};

}  // namespace seeker
