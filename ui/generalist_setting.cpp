#include "generalist_setting.h"

#include <QFileInfo>
#include <QSettings>

#include "agent/session.h"

namespace seeker::ui {

namespace {
const char* kKey = "planners/generalist";
}

QString generalistFileSetting() { return QSettings().value(kKey).toString(); }

std::string generalistFileFor(const std::vector<std::string>& planners) {
    return fliesGeneralistFile(planners) ? generalistFileSetting().toStdString() : std::string();
}

bool chooseGeneralistFile(const QString& path, QString& why) {
    if (path.isEmpty()) return why = "no file chosen", false;
    GeneralistFileHeader info;
    if (Status st = readGeneralistInfo(path.toStdString(), info); !st) return why = QString::fromStdString(st.error), false;
    QSettings().setValue(kKey, QFileInfo(path).absoluteFilePath());
    return true;
}

void useShippedGeneralist() { QSettings().remove(kKey); }

QString generalistLabel() {
    const QString f = generalistFileSetting();
    return f.isEmpty() ? QString("the shipped generalist") : QFileInfo(f).fileName();
}

}  // namespace seeker::ui
