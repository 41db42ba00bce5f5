#pragma once
// A background image under the map: a GeoTIFF, or a PNG/JPEG with its world file, read through
// GDAL and placed on the map by three of its corners (an affine fit, exact for images in the
// map's own projection, within a pixel for any image a map of this size can hold).
#include <cstdint>
#include <string>
#include <vector>

#include "core/vec.h"
#include "geo/geo_transform.h"

namespace seeker {

struct GeoImage {
    int width = 0, height = 0;           // pixels of rgba (possibly reduced from the file's)
    std::vector<uint8_t> rgba;           // row by row, 4 bytes a pixel
    Vec2 topLeft, topRight, bottomLeft;  // the corners of the image on the map (map units)
    std::string crs;                     // the image's coordinate reference system, or "map units"
};

// The most pixels read along each side; larger images are read reduced.
constexpr int kMaxGeoImageSide = 4096;

// Reads path. With a CRS the image is placed through WGS 84 and t (required then: a map without a
// geo-reference cannot place it); without one, its world-file coordinates are taken as map units.
// False with a sentence when the file cannot be read or placed.
Status readGeoImage(const std::string& path, const GeoTransform* t, GeoImage& out);

}  // namespace seeker
