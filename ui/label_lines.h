#pragma once
// A word-wrapped label of a fixed number of lines. A wrapped QLabel asks for height-for-width
// layout, and a QScrollArea then sizes its whole panel to the preferred height instead of the
// visible one (the charts and buttons below slide out of sight in a short dock); this one keeps
// the wrapping and never asks.
#include <QLabel>

namespace seeker::ui {

class LinesLabel : public QLabel {
public:
    LinesLabel(const QString& text, int lines) : QLabel(text) {
        setWordWrap(true);
        QSizePolicy sp(QSizePolicy::Ignored, QSizePolicy::Fixed);
        setSizePolicy(sp);
        setFixedHeight(fontMetrics().lineSpacing() * lines + 4);
        setAlignment(Qt::AlignLeft | Qt::AlignTop);
    }
    bool hasHeightForWidth() const override { return false; }
};

}  // namespace seeker::ui
