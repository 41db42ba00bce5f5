#pragma once
// Map units <-> WGS 84 through PROJ. The map's plane is a transverse Mercator projection on the
// WGS 84 ellipsoid, centred on the geo-reference's origin (scale 1 there, so ground metres and
// projected metres agree within 1e-4 over 10 km), rotated so that the map's x axis lies on the
// reference's compass bearing and scaled by its metres per unit:
//   E = m (x sin b - y cos b),  N = m (x cos b + y sin b)   (E, N: projected metres)
// Grid north and true north coincide at the origin; the projection string is projString().
#include <memory>
#include <optional>
#include <string>

#include "core/error.h"
#include "core/vec.h"
#include "scenario/scenario.h"

namespace seeker {

struct LatLon {
    double lat = 0.0, lon = 0.0;  // degrees, WGS 84
};

// Projected metres (E, N) of the local transverse Mercator <-> map units: the plane rotation
// and scale of the geo-reference, nothing spherical.
Vec2 mapFromProjected(const GeoReference& g, const Vec2& en);
Vec2 projectedFromMap(const GeoReference& g, const Vec2& xy);
// The compass bearing of a direction on the map (degrees clockwise from grid north of the local
// projection, [0, 360)): the +x axis points at g.xAxisBearing, +y 90 degrees to its left.
double bearingOf(const GeoReference& g, const Vec2& mapDirection);

// The PROJ string of the local transverse Mercator of g (a CRS, metres, WGS 84 datum).
std::string localProjString(const GeoReference& g);

class GeoTransform {
public:
    // Fails (with the reason) when PROJ cannot build the transformation.
    static std::unique_ptr<GeoTransform> make(const GeoReference& g, Status& error);
    ~GeoTransform();
    GeoTransform(const GeoTransform&) = delete;
    GeoTransform& operator=(const GeoTransform&) = delete;

    const GeoReference& reference() const { return ref_; }
    LatLon toWgs84(const Vec2& map) const;
    Vec2 toMap(const LatLon& ll) const;
    // Ground metres per map unit (the reference's, exact at the origin).
    double metresPerUnit() const { return ref_.metresPerUnit; }

private:
    GeoTransform() = default;
    struct Proj;
    std::unique_ptr<Proj> proj_;
    GeoReference ref_;
};

// "52.473012 N, 13.401023 E"
std::string formatLatLon(const LatLon& ll, int decimals = 6);
// What an operator types for a place, latitude first: "52.473012 N, 13.401023 E" (formatLatLon's
// text), "52.473012, 13.401023" (south and west negative), "52.473012N 13.401023W"; decimal
// degrees, latitude within +-90 and longitude within +-180. Nothing for anything else.
std::optional<LatLon> parseLatLon(const std::string& text);

}  // namespace seeker
