#pragma once
// The scene as a raster image (8-bit RGB, top row first): a software front end of ScenePainter
// for callers without a GUI toolkit (the Python module's render()). Polygons are filled by
// scanline with the even-odd rule, strokes are filled quads, every primitive blended by its
// alpha; one sample per pixel (no anti-aliasing).
#include <cstdint>
#include <vector>

#include "render/scene_draw.h"

namespace seeker {

class RasterPainter : public ScenePainter {
public:
    // An image of width x height pixels showing the world rectangle [0, W] x [0, H] (y up),
    // scaled to fit with a margin of a few pixels, on a white ground.
    RasterPainter(int width, int height, double worldWidth, double worldHeight);

    int width() const { return w_; }
    int height() const { return h_; }
    const std::vector<uint8_t>& pixels() const { return px_; }  // h x w x 3

    void polygon(const std::vector<Vec2>& points, const Pen& pen, const Brush& brush, const std::string& title) override;
    void circle(const Vec2& center, double radius, const Pen& pen, const Brush& brush) override;
    void polyline(const std::vector<Vec2>& points, const Pen& pen) override;
    void cell(const Vec2& lowerLeft, double side, const Rgba& color) override;

private:
    Vec2 toPixel(const Vec2& p) const;
    double penPixels(const Pen& pen) const;
    void blend(int x, int y, const Rgba& c);
    void fillPixelPolygon(const std::vector<Vec2>& pts, const Rgba& c);
    void fillPixelDisc(const Vec2& c, double r, const Rgba& color);
    void strokeSegment(const Vec2& a, const Vec2& b, double width, const Rgba& c);
    void strokePixels(const std::vector<Vec2>& pts, bool closed, const Pen& pen);

    int w_, h_;
    double scale_, ox_, oy_;
    std::vector<uint8_t> px_;
};

// The image's size for a world at most maxSide pixels on its longer side (at least 16).
void rasterSize(const Scenario& s, int maxSide, int& width, int& height);

}  // namespace seeker
