#pragma once
// SVG drawings (engine/render) as PNG images, through Qt Svg. Needs a QGuiApplication.
#include <string>

namespace seeker::ui {

// Renders the SVG at widthPx pixels wide (height from its aspect ratio) on white; PNG bytes.
bool svgToPng(const std::string& svg, int widthPx, std::string& png, std::string& error);

}  // namespace seeker::ui
