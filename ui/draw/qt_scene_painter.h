#pragma once
// The Qt back-end of the scene's painter interface (render/scene_draw.h): draws through a
// QPainter in world units (the caller sets the transform, y up). Qt Gui only, so the headless
// CLI's report draws with it; the desktop's graphics items are in draw/scene_items.h.
#include <QColor>
#include <QPainter>

#include <cmath>

#include "render/scene_draw.h"

namespace seeker::ui {

inline QColor qcolor(const Rgba& c) { return QColor(c.r, c.g, c.b, int(std::lround(c.a * 255))); }

class QtScenePainter : public ScenePainter {
public:
    explicit QtScenePainter(QPainter& p) : p_(p) {}
    void polygon(const std::vector<Vec2>& points, const Pen& pen, const Brush& brush, const std::string& title) override;
    void circle(const Vec2& center, double radius, const Pen& pen, const Brush& brush) override;
    void polyline(const std::vector<Vec2>& points, const Pen& pen) override;
    void cell(const Vec2& lowerLeft, double side, const Rgba& color) override;

private:
    void use(const Pen& pen, const Brush& brush);
    QPainter& p_;
};

}  // namespace seeker::ui
