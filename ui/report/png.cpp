#include "report/png.h"

#include <QBuffer>
#include <QImage>
#include <QPainter>
#include <QSvgRenderer>

namespace seeker::ui {

bool svgToPng(const std::string& svg, int widthPx, std::string& png, std::string& error) {
    QSvgRenderer renderer(QByteArray::fromStdString(svg));
    if (!renderer.isValid()) {
        error = "the drawing is not valid SVG";
        return false;
    }
    const QSizeF size = renderer.defaultSize();
    if (size.width() <= 0 || size.height() <= 0) {
        error = "the drawing has no size";
        return false;
    }
    const int h = std::max(1, int(widthPx * size.height() / size.width() + 0.5));
    QImage image(widthPx, h, QImage::Format_ARGB32);
    image.fill(Qt::white);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    renderer.render(&painter);
    painter.end();
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    if (!image.save(&buffer, "PNG")) {
        error = "the PNG encoder failed";
        return false;
    }
    png.assign(bytes.constData(), size_t(bytes.size()));
    return true;
}

}  // namespace seeker::ui
