#include "geo/geo_image.h"
#include "geo/gdal_session.h"

#include <cpl_error.h>
#include <gdal.h>
#include <ogr_srs_api.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/file_io.h"

namespace seeker {

namespace {

constexpr size_t kMaxImageFileBytes = size_t(4) << 30;

struct Raster {
    GDALDatasetH h = nullptr;
    ~Raster() {
        if (h) GDALClose(h);
    }
};

std::string lastError() { return gdal::lastError("not a raster format GDAL reads"); }

// Georeferenced coordinates of pixel (px, py) by the affine geotransform gt.
Vec2 georef(const double* gt, double px, double py) { return {gt[0] + px * gt[1] + py * gt[2], gt[3] + px * gt[4] + py * gt[5]}; }

// Between the image's CRS and the map: through WGS 84 and t when the image has one, else the
// image's coordinates are map units.
class ImageToMap {
public:
    ImageToMap(GDALDatasetH ds, const GeoTransform* t) : t_(t) {
        OGRSpatialReferenceH srs = GDALGetSpatialRef(ds);
        if (!srs) return;
        const char* name = OSRGetName(srs);
        crs_ = name ? name : "unnamed CRS";
        src_ = OSRClone(srs);
        wgs_ = OSRNewSpatialReference(nullptr);
        OSRImportFromEPSG(wgs_, 4326);
        OSRSetAxisMappingStrategy(src_, OAMS_TRADITIONAL_GIS_ORDER);
        OSRSetAxisMappingStrategy(wgs_, OAMS_TRADITIONAL_GIS_ORDER);
        toWgs_ = OCTNewCoordinateTransformation(src_, wgs_);
        fromWgs_ = OCTNewCoordinateTransformation(wgs_, src_);
    }
    ~ImageToMap() {
        if (toWgs_) OCTDestroyCoordinateTransformation(toWgs_);
        if (fromWgs_) OCTDestroyCoordinateTransformation(fromWgs_);
        if (src_) OSRDestroySpatialReference(src_);
        if (wgs_) OSRDestroySpatialReference(wgs_);
    }
    ImageToMap(const ImageToMap&) = delete;
    ImageToMap& operator=(const ImageToMap&) = delete;

    const std::string& crs() const { return crs_; }
    // Why the image cannot be placed on this map; empty when it can.
    std::string refusal() const {
        if (!src_) return {};
        if (!t_)
            return "the image is geo-referenced, but the map is not: give the scenario a geo-reference first (File > Import GIS, or \"geo\" in the "
                   "file)";
        if (!toWgs_ || !fromWgs_) return "the image's coordinate reference system (" + crs_ + ") cannot be transformed to WGS 84";
        return {};
    }
    bool toMap(Vec2& p) const {
        if (!src_) return true;
        double x = p.x(), y = p.y();
        if (!OCTTransform(toWgs_, 1, &x, &y, nullptr)) return false;
        p = t_->toMap({y, x});
        return std::isfinite(p.x()) && std::isfinite(p.y());
    }
    bool fromMap(Vec2& p) const {
        if (!src_) return true;
        const LatLon ll = t_->toWgs84(p);
        double x = ll.lon, y = ll.lat;
        if (!OCTTransform(fromWgs_, 1, &x, &y, nullptr)) return false;
        p = {x, y};
        return std::isfinite(x) && std::isfinite(y);
    }

private:
    const GeoTransform* t_;
    std::string crs_ = "map units";
    OGRSpatialReferenceH src_ = nullptr, wgs_ = nullptr;
    OGRCoordinateTransformationH toWgs_ = nullptr, fromWgs_ = nullptr;
};

// The pixels read: a window of the raster (all of it by default).
struct PixelWindow {
    int x = 0, y = 0, w = 0, h = 0;
};

// The raster's pixels over the map window (its outline sampled, so a rotated or curved fit is
// covered), widened by a pixel and clamped to the raster; empty when they do not meet.
bool windowOver(GDALDatasetH ds, const double* gt, const ImageToMap& link, const MapWindow& m, PixelWindow& out, std::string& error) {
    double inv[6];
    if (!GDALInvGeoTransform(const_cast<double*>(gt), inv)) return error = "the image's georeferencing cannot be inverted", false;
    const int W = GDALGetRasterXSize(ds), H = GDALGetRasterYSize(ds);
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    constexpr int kSamples = 16;
    for (int i = 0; i <= kSamples; ++i)
        for (int j = 0; j <= kSamples; ++j) {
            if (i != 0 && i != kSamples && j != 0 && j != kSamples) continue;  // the outline
            Vec2 p(m.lo.x() + (m.hi.x() - m.lo.x()) * i / kSamples, m.lo.y() + (m.hi.y() - m.lo.y()) * j / kSamples);
            if (!link.fromMap(p)) continue;
            const double px = inv[0] + p.x() * inv[1] + p.y() * inv[2], py = inv[3] + p.x() * inv[4] + p.y() * inv[5];
            x0 = std::min(x0, px), x1 = std::max(x1, px), y0 = std::min(y0, py), y1 = std::max(y1, py);
        }
    const double cx0 = std::max(0.0, std::floor(x0) - 1), cy0 = std::max(0.0, std::floor(y0) - 1);
    const double cx1 = std::min(double(W), std::ceil(x1) + 1), cy1 = std::min(double(H), std::ceil(y1) + 1);
    if (!(cx1 > cx0 && cy1 > cy0)) return error = "the image does not cover any of the map", false;
    out = {int(cx0), int(cy0), int(cx1 - cx0), int(cy1 - cy0)};
    return true;
}

// The window's corners on the map.
bool placeCorners(const double* gt, const ImageToMap& link, const PixelWindow& w, GeoImage& out, std::string& error) {
    Vec2 c[3] = {georef(gt, w.x, w.y), georef(gt, w.x + w.w, w.y), georef(gt, w.x, w.y + w.h)};
    for (auto& p : c)
        if (!link.toMap(p)) return error = "the image's coordinate reference system (" + link.crs() + ") cannot be transformed to WGS 84", false;
    out.crs = link.crs();
    out.topLeft = c[0];
    out.topRight = c[1];
    out.bottomLeft = c[2];
    return true;
}

// The pixels as RGBA at most kMaxGeoImageSide a side: grey, grey + alpha, RGB or RGBA bands.
bool readPixels(GDALDatasetH ds, const PixelWindow& win, GeoImage& out, std::string& error) {
    const int W = win.w, H = win.h, bands = GDALGetRasterCount(ds);
    if (bands < 1 || bands > 4) {
        error = "the image has " + std::to_string(bands) + " bands; Seeker shows grey, RGB and RGBA images";
        return false;
    }
    const double scale = std::min(1.0, double(kMaxGeoImageSide) / std::max(W, H));
    out.width = std::max(1, int(W * scale));
    out.height = std::max(1, int(H * scale));
    out.rgba.assign(size_t(out.width) * size_t(out.height) * 4, 255);
    const bool palette = bands == 1 && GDALGetRasterColorTable(GDALGetRasterBand(ds, 1)) != nullptr;
    if (palette) {
        error = "the image uses a colour palette; expand it first (gdal_translate -expand rgb)";
        return false;
    }
    for (int b = 0; b < 4; ++b) {
        // Band for each of R, G, B, A: grey images repeat band 1; alpha from the last band of 2 or 4.
        int src = bands >= 3 ? b + 1 : 1;
        if (b == 3) src = bands == 4 ? 4 : bands == 2 ? 2 : 0;
        if (src == 0) continue;
        if (GDALRasterIO(GDALGetRasterBand(ds, src), GF_Read, win.x, win.y, W, H, out.rgba.data() + b, out.width, out.height, GDT_Byte, 4,
                         out.width * 4) != CE_None) {
            error = "cannot read the image's pixels: " + lastError();
            return false;
        }
    }
    return true;
}

namespace fs = std::filesystem;

// A name of digits only, as a tile folder's levels and columns are; -1 otherwise.
int numberNamed(const std::string& s) {
    if (s.empty() || s.size() > 9 || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; })) return -1;
    return std::stoi(s);
}

// A path as a file:// URL: everything but unreserved characters and '/' percent-encoded.
std::string fileUrl(const std::string& path) {
    std::string out = "file://";
    for (unsigned char c : path) {
        if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') {
            out += char(c);
        } else {
            char buf[4];
            std::snprintf(buf, sizeof buf, "%%%02X", c);
            out += buf;
        }
    }
    return out;
}

}  // namespace

namespace {

// The numbered level folders (0 to 24) of a tile folder, shallowest first.
std::vector<int> tileLevels(const fs::path& root) {
    std::vector<int> out;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(root, ec))
        if (const int z = numberNamed(e.path().filename().string()); z >= 0 && z <= 24 && e.is_directory(ec)) out.push_back(z);
    std::sort(out.begin(), out.end());
    return out;
}

// The tiles' file type, from the first tile of level z; empty when it holds none.
std::string tileExtension(const fs::path& level) {
    std::error_code ec;
    for (const auto& x : fs::directory_iterator(level, ec)) {
        if (numberNamed(x.path().filename().string()) < 0 || !x.is_directory(ec)) continue;
        for (const auto& y : fs::directory_iterator(x.path(), ec)) {
            const std::string e = y.path().extension().string();
            if (numberNamed(y.path().stem().string()) >= 0 && (e == ".png" || e == ".jpg" || e == ".jpeg" || e == ".webp")) return e;
        }
    }
    return {};
}

// The window's extent in web map pixels at zoom z (256 a tile, y from the top).
struct TileSpan {
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
};
TileSpan spanAt(const GeoTransform& t, const MapWindow& w, int z) {
    TileSpan s;
    const double n = 256.0 * std::ldexp(1.0, z);
    for (int i = 0; i <= 8; ++i)
        for (int j = 0; j <= 8; ++j) {
            const LatLon ll = t.toWgs84({w.lo.x() + (w.hi.x() - w.lo.x()) * i / 8, w.lo.y() + (w.hi.y() - w.lo.y()) * j / 8});
            const double lat = std::clamp(ll.lat, -85.05, 85.05) * kPi / 180;
            const double x = (ll.lon + 180) / 360 * n, y = (1 - std::log(std::tan(lat) + 1 / std::cos(lat)) / kPi) / 2 * n;
            s.x0 = std::min(s.x0, x), s.x1 = std::max(s.x1, x), s.y0 = std::min(s.y0, y), s.y1 = std::max(s.y1, y);
        }
    return s;
}

// A tile the window needs that is there but is no regular file (a FIFO would block the reader).
std::string oddTile(const fs::path& root, int z, const TileSpan& s, bool tms, const std::string& ext) {
    const long long count = 1LL << z;
    const long long tx0 = std::max(0LL, (long long)(s.x0 / 256)), tx1 = std::min(count - 1, (long long)(s.x1 / 256));
    const long long ty0 = std::max(0LL, (long long)(s.y0 / 256)), ty1 = std::min(count - 1, (long long)(s.y1 / 256));
    if ((tx1 - tx0 + 1) * (ty1 - ty0 + 1) > 65536) return {};  // beyond any window read at 4 096 px (never chosen)
    std::error_code ec;
    for (long long x = tx0; x <= tx1; ++x)
        for (long long y = ty0; y <= ty1; ++y) {
            const fs::path tile = root / std::to_string(z) / std::to_string(x) / (std::to_string(tms ? count - 1 - y : y) + ext);
            const auto st = fs::symlink_status(tile, ec);
            if (ec || st.type() == fs::file_type::not_found) continue;
            const auto target = fs::status(tile, ec);
            if (ec || target.type() != fs::file_type::regular) return std::to_string(z) + "/" + std::to_string(x) + "/" + tile.filename().string();
        }
    return {};
}

}  // namespace

Status tileFolderSource(const std::string& folder, std::string& xml, const GeoTransform* t, const MapWindow* window) {
    std::error_code ec;
    const fs::path root = fs::absolute(fs::path(folder), ec);
    if (ec || !fs::is_directory(root, ec)) return Status::failure("not a folder of tiles", ErrorKind::BadInput);
    const std::vector<int> levels = tileLevels(root);
    if (levels.empty())
        return Status::failure("no zoom level folder (0 to 24) in it: a tile folder holds z/x/y.png (or .jpg, .webp), as web maps number them",
                               ErrorKind::BadInput);
    // The deepest level at which the window is at most kMaxGeoImageSide pixels a side (read at full
    // resolution: the levels above it need not be there), else the shallowest, read reduced.
    int zoom = levels.back();
    if (t && window) {
        zoom = levels.front();
        for (auto it = levels.rbegin(); it != levels.rend(); ++it) {
            const TileSpan s = spanAt(*t, *window, *it);
            if (s.x1 - s.x0 <= kMaxGeoImageSide && s.y1 - s.y0 <= kMaxGeoImageSide) {
                zoom = *it;
                break;
            }
        }
    }
    const std::string ext = tileExtension(root / std::to_string(zoom));
    if (ext.empty()) return Status::failure("level " + std::to_string(zoom) + " holds no tile (x/y.png, .jpg or .webp)", ErrorKind::BadInput);
    // gdal2tiles writes TMS (y from the bottom) with a tilemapresource.xml; web maps count from the top.
    const bool tms = fs::exists(root / "tilemapresource.xml", ec);
    if (t && window)
        if (const std::string odd = oddTile(root, zoom, spanAt(*t, *window, zoom), tms, ext); !odd.empty())
            return Status::failure("tile " + odd + " is not a regular file (a FIFO, a device or a folder): the tile folder was not read",
                                   ErrorKind::BadInput);
    constexpr double kHalf = 20037508.342789244;  // EPSG:3857's half width, metres
    char dataWindow[512];
    std::snprintf(dataWindow, sizeof dataWindow,
                  "<DataWindow><UpperLeftX>%.9f</UpperLeftX><UpperLeftY>%.9f</UpperLeftY><LowerRightX>%.9f</LowerRightX>"
                  "<LowerRightY>%.9f</LowerRightY><TileLevel>%d</TileLevel><TileCountX>1</TileCountX><TileCountY>1</TileCountY>"
                  "<YOrigin>%s</YOrigin></DataWindow>",
                  -kHalf, kHalf, kHalf, -kHalf, zoom, tms ? "bottom" : "top");
    std::string url = fileUrl(root.string()) + "/${z}/${x}/${y}" + ext;
    for (std::string::size_type k = 0; (k = url.find('&', k)) != std::string::npos; k += 5) url.replace(k, 1, "&amp;");
    // No overviews: the levels above the one read need not be in the folder.
    xml = "<GDAL_WMS><Service name=\"TMS\"><ServerUrl>" + url + "</ServerUrl></Service>" + dataWindow +
          "<Projection>EPSG:3857</Projection><BlockSizeX>256</BlockSizeX><BlockSizeY>256</BlockSizeY><BandsCount>4</BandsCount>"
          "<OverviewCount>0</OverviewCount><ZeroBlockHttpCodes>204,404</ZeroBlockHttpCodes>"
          "<ZeroBlockOnServerException>true</ZeroBlockOnServerException></GDAL_WMS>";
    return {};
}

Status readGeoImage(const std::string& path, const GeoTransform* t, GeoImage& out, const MapWindow* window) {
    std::error_code ec;
    const bool folder = fs::is_directory(path, ec);
    std::string source = path;
    if (folder) {
        if (!window) return Status::failure("a tile folder covers the Earth: it is read for a map's window only", ErrorKind::BadInput);
        if (!t)
            return Status::failure(
                "a tile folder is geo-referenced, but the map is not: give the scenario a geo-reference first (File > Import GIS, or \"geo\" in the "
                "file)",
                ErrorKind::BadInput);
        if (Status st = tileFolderSource(path, source, t, window); !st) return st;
    } else if (Status st = checkRegularFile(path, kMaxImageFileBytes); !st) {
        return st;
    }
    gdal::registerDrivers();
    gdal::QuietErrors quiet;
    Raster ds{GDALOpenEx(source.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr, nullptr, nullptr)};
    if (!ds.h) return Status::failure("GDAL cannot read it as an image: " + lastError(), ErrorKind::BadInput);
    double gt[6];
    if (GDALGetGeoTransform(ds.h, gt) != CE_None)
        return Status::failure("the image has no georeferencing: give a GeoTIFF, or a PNG/JPEG with its world file (.pgw, .jgw or .wld) beside it",
                               ErrorKind::BadInput);
    const ImageToMap link(ds.h, t);
    if (const std::string why = link.refusal(); !why.empty()) return Status::failure(why, ErrorKind::BadInput);
    PixelWindow win{0, 0, GDALGetRasterXSize(ds.h), GDALGetRasterYSize(ds.h)};
    std::string error;
    if (window && !windowOver(ds.h, gt, link, *window, win, error)) return Status::failure(error, ErrorKind::BadInput);
    if (!placeCorners(gt, link, win, out, error) || !readPixels(ds.h, win, out, error)) return Status::failure(error, ErrorKind::BadInput);
    return {};
}

}  // namespace seeker
