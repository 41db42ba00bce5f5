#include "geo/geo_transform.h"

#include <proj.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace seeker {

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
}

Vec2 projectedFromMap(const GeoReference& g, const Vec2& xy) {
    const double b = g.xAxisBearing * kDeg, m = g.metresPerUnit;
    return {m * (xy.x() * std::sin(b) - xy.y() * std::cos(b)), m * (xy.x() * std::cos(b) + xy.y() * std::sin(b))};
}

Vec2 mapFromProjected(const GeoReference& g, const Vec2& en) {
    const double b = g.xAxisBearing * kDeg, m = g.metresPerUnit;
    return {(en.x() * std::sin(b) + en.y() * std::cos(b)) / m, (-en.x() * std::cos(b) + en.y() * std::sin(b)) / m};
}

double bearingOf(const GeoReference& g, const Vec2& d) {
    const double b = g.xAxisBearing * kDeg;
    const double e = d.x() * std::sin(b) - d.y() * std::cos(b), n = d.x() * std::cos(b) + d.y() * std::sin(b);
    const double deg = std::atan2(e, n) / kDeg;
    const double r = std::fmod(deg + 360.0, 360.0);  // -1e-15 reads 0, not 360
    return r >= 360.0 ? 0.0 : r;
}

std::string localProjString(const GeoReference& g) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "+proj=tmerc +lat_0=%.12g +lon_0=%.12g +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +no_defs +type=crs", g.latitude,
                  g.longitude);
    return buf;
}

struct GeoTransform::Proj {
    PJ_CONTEXT* ctx = nullptr;
    PJ* pj = nullptr;
    ~Proj() {
        if (pj) proj_destroy(pj);
        if (ctx) proj_context_destroy(ctx);
    }
};

std::unique_ptr<GeoTransform> GeoTransform::make(const GeoReference& g, Status& error) {
    if (!(std::isfinite(g.latitude) && std::fabs(g.latitude) <= 85.0 && std::isfinite(g.longitude) && std::fabs(g.longitude) <= 180.0 &&
          std::isfinite(g.metresPerUnit) && g.metresPerUnit > 0 && std::isfinite(g.xAxisBearing))) {
        error = Status::failure("the geo-reference is out of range (latitude within +-85, longitude within +-180, metres per unit > 0)",
                                ErrorKind::BadInput);
        return nullptr;
    }
    std::unique_ptr<GeoTransform> t(new GeoTransform);
    t->ref_ = g;
    t->proj_ = std::make_unique<Proj>();
    t->proj_->ctx = proj_context_create();
    if (!t->proj_->ctx) {
        error = Status::failure("PROJ could not start", ErrorKind::Internal);
        return nullptr;
    }
    proj_log_level(t->proj_->ctx, PJ_LOG_NONE);
    const std::string local = localProjString(g);
    PJ* raw = proj_create_crs_to_crs(t->proj_->ctx, "EPSG:4326", local.c_str(), nullptr);
    if (!raw) {
        error = Status::failure(std::string("PROJ cannot transform WGS 84 to ") + local + ": " +
                                    proj_context_errno_string(t->proj_->ctx, proj_context_errno(t->proj_->ctx)),
                                ErrorKind::Unsupported);
        return nullptr;
    }
    // Longitude first, latitude second, whatever EPSG:4326's axis order.
    t->proj_->pj = proj_normalize_for_visualization(t->proj_->ctx, raw);
    proj_destroy(raw);
    if (!t->proj_->pj) {
        error = Status::failure("PROJ cannot normalise the axis order of WGS 84", ErrorKind::Internal);
        return nullptr;
    }
    return t;
}

GeoTransform::~GeoTransform() = default;

LatLon GeoTransform::toWgs84(const Vec2& map) const {
    const Vec2 en = projectedFromMap(ref_, map);
    PJ_COORD c = proj_coord(en.x(), en.y(), 0, 0);
    c = proj_trans(proj_->pj, PJ_INV, c);
    return {c.lpzt.phi, c.lpzt.lam};
}

Vec2 GeoTransform::toMap(const LatLon& ll) const {
    PJ_COORD c = proj_coord(ll.lon, ll.lat, 0, 0);
    c = proj_trans(proj_->pj, PJ_FWD, c);
    return mapFromProjected(ref_, Vec2(c.xy.x, c.xy.y));
}

namespace {
// One coordinate: a decimal number, then an optional hemisphere letter; advances i.
std::optional<double> coordinate(const std::string& t, size_t& i, char plus, char minus) {
    while (i < t.size() && std::isspace(static_cast<unsigned char>(t[i]))) ++i;
    double v = 0;  // from_chars: the same in every locale (a desktop's may write 52,47)
    const auto [end, ec] = std::from_chars(t.data() + i, t.data() + t.size(), v);
    if (ec != std::errc() || !std::isfinite(v)) return std::nullopt;
    i = size_t(end - t.data());
    while (i < t.size() && std::isspace(static_cast<unsigned char>(t[i]))) ++i;
    if (i < t.size()) {
        const char h = char(std::toupper(static_cast<unsigned char>(t[i])));
        if (h == plus || h == minus) {
            if (v < 0) return std::nullopt;  // "-52 S" says it twice
            ++i;
            return h == minus ? -v : v;
        }
    }
    return v;
}
}  // namespace

std::optional<LatLon> parseLatLon(const std::string& t) {
    size_t i = 0;
    const auto lat = coordinate(t, i, 'N', 'S');
    if (!lat) return std::nullopt;
    while (i < t.size() && (std::isspace(static_cast<unsigned char>(t[i])) || t[i] == ',' || t[i] == ';')) ++i;
    const auto lon = coordinate(t, i, 'E', 'W');
    while (i < t.size() && std::isspace(static_cast<unsigned char>(t[i]))) ++i;
    if (!lon || i != t.size() || std::fabs(*lat) > 90 || std::fabs(*lon) > 180) return std::nullopt;
    return LatLon{*lat, *lon};
}

std::string formatLatLon(const LatLon& ll, int decimals) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%.*f %c, %.*f %c", decimals, std::fabs(ll.lat), ll.lat >= 0 ? 'N' : 'S', decimals, std::fabs(ll.lon),
                  ll.lon >= 0 ? 'E' : 'W');
    return buf;
}

}  // namespace seeker
