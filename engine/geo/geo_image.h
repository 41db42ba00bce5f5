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

// The part of the map an image is wanted for (map units): only the pixels over it are read, so
// that a base map of a city or a country shows the map at its own resolution.
struct MapWindow {
    Vec2 lo, hi;
};

// Reads path: a GeoTIFF or another raster GDAL reads (a PNG/JPEG with its world file), an MBTiles
// file, or a folder of XYZ tiles (z/x/y.png, .jpg or .webp, numbered as web maps are, y from
// the top; a folder written by gdal2tiles with its tilemapresource.xml, y from the bottom),
// read at its deepest zoom level, missing tiles transparent. With a CRS the image is placed
// through WGS 84 and t (required then: a map without a geo-reference cannot place it); without
// one, its world-file coordinates are taken as map units. With a window only the pixels over it
// are read (a tile folder needs one: it covers the Earth). False with a sentence when the source
// cannot be read or placed, or does not reach the window.
Status readGeoImage(const std::string& path, const GeoTransform* t, GeoImage& out, const MapWindow* window = nullptr);

// The GDAL description of a folder of XYZ tiles (its WMS driver's XML, file:// URLs, no
// overviews), or a sentence saying why the folder is not one. With the map's transform and a
// window: the deepest level at which the window fits kMaxGeoImageSide pixels (else the
// shallowest), and refused when a tile it needs is not a regular file (a FIFO would block).
Status tileFolderSource(const std::string& folder, std::string& xml, const GeoTransform* t = nullptr, const MapWindow* window = nullptr);

}  // namespace seeker
