#include "geo/geo_image.h"
#include "geo/gdal_session.h"

#include <cpl_error.h>
#include <gdal.h>
#include <ogr_srs_api.h>

#include <algorithm>
#include <cmath>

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

// The corners on the map: through WGS 84 and t when the image has a CRS, else as map units.
bool placeCorners(GDALDatasetH ds, const double* gt, const GeoTransform* t, GeoImage& out, std::string& error) {
    const double W = GDALGetRasterXSize(ds), H = GDALGetRasterYSize(ds);
    Vec2 c[3] = {georef(gt, 0, 0), georef(gt, W, 0), georef(gt, 0, H)};
    OGRSpatialReferenceH srs = GDALGetSpatialRef(ds);
    if (!srs) {
        out.crs = "map units";
    } else {
        if (!t) {
            error =
                "the image is geo-referenced, but the map is not: give the scenario a geo-reference first (File > Import GIS, or \"geo\" in the "
                "file)";
            return false;
        }
        const char* name = OSRGetName(srs);
        out.crs = name ? name : "unnamed CRS";
        OGRSpatialReferenceH src = OSRClone(srs), wgs = OSRNewSpatialReference(nullptr);
        OSRImportFromEPSG(wgs, 4326);
        OSRSetAxisMappingStrategy(src, OAMS_TRADITIONAL_GIS_ORDER);
        OSRSetAxisMappingStrategy(wgs, OAMS_TRADITIONAL_GIS_ORDER);
        OGRCoordinateTransformationH ct = OCTNewCoordinateTransformation(src, wgs);
        bool ok = ct != nullptr;
        for (int k = 0; ok && k < 3; ++k) {
            double x = c[k].x(), y = c[k].y();
            ok = OCTTransform(ct, 1, &x, &y, nullptr) != 0;
            if (ok) c[k] = t->toMap({y, x});
        }
        if (ct) OCTDestroyCoordinateTransformation(ct);
        OSRDestroySpatialReference(src);
        OSRDestroySpatialReference(wgs);
        if (!ok) {
            error = "the image's coordinate reference system (" + out.crs + ") cannot be transformed to WGS 84";
            return false;
        }
    }
    out.topLeft = c[0];
    out.topRight = c[1];
    out.bottomLeft = c[2];
    return true;
}

// The pixels as RGBA at most kMaxGeoImageSide a side: grey, grey + alpha, RGB or RGBA bands.
bool readPixels(GDALDatasetH ds, GeoImage& out, std::string& error) {
    const int W = GDALGetRasterXSize(ds), H = GDALGetRasterYSize(ds), bands = GDALGetRasterCount(ds);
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
        if (GDALRasterIO(GDALGetRasterBand(ds, src), GF_Read, 0, 0, W, H, out.rgba.data() + b, out.width, out.height, GDT_Byte, 4, out.width * 4) !=
            CE_None) {
            error = "cannot read the image's pixels: " + lastError();
            return false;
        }
    }
    return true;
}

}  // namespace

Status readGeoImage(const std::string& path, const GeoTransform* t, GeoImage& out) {
    if (Status st = checkRegularFile(path, kMaxImageFileBytes); !st) return st;
    gdal::registerDrivers();
    gdal::QuietErrors quiet;
    Raster ds{GDALOpenEx(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr, nullptr, nullptr)};
    if (!ds.h) return Status::failure("GDAL cannot read it as an image: " + lastError(), ErrorKind::BadInput);
    double gt[6];
    if (GDALGetGeoTransform(ds.h, gt) != CE_None)
        return Status::failure("the image has no georeferencing: give a GeoTIFF, or a PNG/JPEG with its world file (.pgw, .jgw or .wld) beside it",
                               ErrorKind::BadInput);
    std::string error;
    if (!placeCorners(ds.h, gt, t, out, error) || !readPixels(ds.h, out, error)) return Status::failure(error, ErrorKind::BadInput);
    return {};
}

}  // namespace seeker
