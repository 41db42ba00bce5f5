#include "render/raster.h"

#include <algorithm>
#include <cmath>

namespace seeker {

namespace {
constexpr double kMarginPixels = 4.0;
}

RasterPainter::RasterPainter(int width, int height, double worldWidth, double worldHeight)
    : w_(std::max(1, width)), h_(std::max(1, height)), px_(size_t(w_) * size_t(h_) * 3, 255) {
    const double sx = (w_ - 2 * kMarginPixels) / std::max(worldWidth, 1e-9);
    const double sy = (h_ - 2 * kMarginPixels) / std::max(worldHeight, 1e-9);
    scale_ = std::max(1e-9, std::min(sx, sy));
    ox_ = (w_ - scale_ * worldWidth) / 2;
    oy_ = (h_ - scale_ * worldHeight) / 2;
}

Vec2 RasterPainter::toPixel(const Vec2& p) const { return {ox_ + p.x() * scale_, h_ - (oy_ + p.y() * scale_)}; }

double RasterPainter::penPixels(const Pen& pen) const { return std::max(1.0, pen.width * scale_); }

void RasterPainter::blend(int x, int y, const Rgba& c) {
    if (x < 0 || y < 0 || x >= w_ || y >= h_) return;
    uint8_t* d = &px_[(size_t(y) * size_t(w_) + size_t(x)) * 3];
    const double a = std::clamp(c.a, 0.0, 1.0);
    const uint8_t src[3] = {c.r, c.g, c.b};
    for (int k = 0; k < 3; ++k) d[k] = uint8_t(std::lround(d[k] * (1 - a) + src[k] * a));
}

// Even-odd scanline fill through pixel centres.
void RasterPainter::fillPixelPolygon(const std::vector<Vec2>& pts, const Rgba& c) {
    if (pts.size() < 3) return;
    double y0 = pts[0].y(), y1 = y0;
    for (const Vec2& p : pts) y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
    const int ya = std::max(0, int(std::floor(y0))), yb = std::min(h_ - 1, int(std::ceil(y1)));
    std::vector<double> xs;
    for (int y = ya; y <= yb; ++y) {
        const double cy = y + 0.5;
        xs.clear();
        for (size_t i = 0, j = pts.size() - 1; i < pts.size(); j = i++) {
            const Vec2 &a = pts[i], &b = pts[j];
            if ((a.y() <= cy) != (b.y() <= cy)) xs.push_back(a.x() + (cy - a.y()) / (b.y() - a.y()) * (b.x() - a.x()));
        }
        std::sort(xs.begin(), xs.end());
        for (size_t k = 0; k + 1 < xs.size(); k += 2) {
            const int xa = std::max(0, int(std::ceil(xs[k] - 0.5))), xb = std::min(w_ - 1, int(std::floor(xs[k + 1] - 0.5)));
            for (int x = xa; x <= xb; ++x) blend(x, y, c);
        }
    }
}

void RasterPainter::fillPixelDisc(const Vec2& c, double r, const Rgba& color) {
    const int xa = std::max(0, int(std::floor(c.x() - r))), xb = std::min(w_ - 1, int(std::ceil(c.x() + r)));
    const int ya = std::max(0, int(std::floor(c.y() - r))), yb = std::min(h_ - 1, int(std::ceil(c.y() + r)));
    for (int y = ya; y <= yb; ++y)
        for (int x = xa; x <= xb; ++x) {
            const double dx = x + 0.5 - c.x(), dy = y + 0.5 - c.y();
            if (dx * dx + dy * dy <= r * r) blend(x, y, color);
        }
}

void RasterPainter::strokeSegment(const Vec2& a, const Vec2& b, double width, const Rgba& c) {
    Vec2 d = b - a;
    const double n = d.norm();
    if (n < 1e-9) return;
    const Vec2 off = Vec2(-d.y(), d.x()) / n * (width / 2);
    fillPixelPolygon({a + off, b + off, b - off, a - off}, c);
}

// A stroke in pixels: the segments (dashed in pieces of 4 widths and gaps of 3), square ends.
void RasterPainter::strokePixels(const std::vector<Vec2>& pts, bool closed, const Pen& pen) {
    if (pts.size() < 2 || pen.color.a <= 0) return;
    const double width = penPixels(pen);
    const double dash = 4 * std::max(width, 1.5), gap = 3 * std::max(width, 1.5);
    double phase = 0.0;
    const size_t n = closed ? pts.size() : pts.size() - 1;
    for (size_t i = 0; i < n; ++i) {
        const Vec2 &a = pts[i], &b = pts[(i + 1) % pts.size()];
        if (!pen.dashed) {
            strokeSegment(a, b, width, pen.color);
            continue;
        }
        const double len = (b - a).norm();
        double s = 0.0;
        while (s < len) {
            const double inPeriod = std::fmod(phase + s, dash + gap);
            const double run = inPeriod < dash ? dash - inPeriod : dash + gap - inPeriod;
            const double e = std::min(len, s + run);
            if (inPeriod < dash) strokeSegment(a + (b - a) * (s / len), a + (b - a) * (e / len), width, pen.color);
            s = e;
        }
        phase += len;
    }
}

void RasterPainter::polygon(const std::vector<Vec2>& points, const Pen& pen, const Brush& brush, const std::string&) {
    std::vector<Vec2> px;
    px.reserve(points.size());
    for (const Vec2& p : points) px.push_back(toPixel(p));
    if (!brush.none) fillPixelPolygon(px, brush.color);
    strokePixels(px, true, pen);
}

void RasterPainter::circle(const Vec2& center, double radius, const Pen& pen, const Brush& brush) {
    const Vec2 c = toPixel(center);
    const double r = std::max(0.5, radius * scale_);
    if (!brush.none) fillPixelDisc(c, r, brush.color);
    if (pen.color.a <= 0) return;
    // The outline as a polygon of short chords.
    const int k = std::clamp(int(r * 2), 12, 256);
    std::vector<Vec2> ring;
    for (int i = 0; i < k; ++i) ring.push_back(c + Vec2(std::cos(2 * kPi * i / k), std::sin(2 * kPi * i / k)) * r);
    strokePixels(ring, true, pen);
}

void RasterPainter::polyline(const std::vector<Vec2>& points, const Pen& pen) {
    std::vector<Vec2> px;
    px.reserve(points.size());
    for (const Vec2& p : points) px.push_back(toPixel(p));
    strokePixels(px, false, pen);
}

void RasterPainter::cell(const Vec2& lowerLeft, double side, const Rgba& color) {
    const Vec2 a = toPixel(lowerLeft), b = toPixel(lowerLeft + Vec2(side, side));
    fillPixelPolygon({{a.x(), a.y()}, {b.x(), a.y()}, {b.x(), b.y()}, {a.x(), b.y()}}, color);
}

void rasterSize(const Scenario& s, int maxSide, int& width, int& height) {
    maxSide = std::max(16, maxSide);
    const double W = s.world.width, H = s.world.height;
    if (W >= H) {
        width = maxSide;
        height = std::max(16, int(std::lround(maxSide * H / W)));
    } else {
        height = maxSide;
        width = std::max(16, int(std::lround(maxSide * W / H)));
    }
}

}  // namespace seeker
