#pragma once
// The user guide's viewer (Help > User guide): Markdown with its screenshots scaled down to the
// width of the window (never up), so a 1920-pixel screenshot is seen whole in a 900-pixel dialog.
#include <QImage>
#include <QResizeEvent>
#include <QTextBlock>
#include <QTextBrowser>
#include <QTextCursor>
#include <QTextDocument>
#include <QTextFragment>
#include <QTextImageFormat>
#include <QUrl>

#include <algorithm>

namespace seeker::ui {

class GuideBrowser : public QTextBrowser {
public:
    using QTextBrowser::QTextBrowser;
    // Every image at most as wide as the text (its aspect kept); the widest shown, for tests.
    double fitImages() {
        const double room = std::max(100, viewport()->width() - 2 * int(document()->documentMargin()) - 8);
        double widest = 0;
        for (QTextBlock b = document()->begin(); b.isValid(); b = b.next())
            for (auto it = b.begin(); !it.atEnd(); ++it) {
                const QTextFragment f = it.fragment();
                if (!f.charFormat().isImageFormat()) continue;
                QTextImageFormat img = f.charFormat().toImageFormat();
                const QImage natural = document()->resource(QTextDocument::ImageResource, QUrl(img.name())).value<QImage>();
                if (natural.isNull()) continue;
                const double w = std::min(room, double(natural.width()));
                img.setWidth(w);
                img.setHeight(w * natural.height() / natural.width());
                QTextCursor c(document());
                c.setPosition(f.position());
                c.setPosition(f.position() + f.length(), QTextCursor::KeepAnchor);
                c.setCharFormat(img);
                widest = std::max(widest, w);
            }
        return widest;
    }

protected:
    void resizeEvent(QResizeEvent* e) override {
        QTextBrowser::resizeEvent(e);
        fitImages();
    }
};

}  // namespace seeker::ui
