#pragma once
// When a stored run started, for people: the database keeps UTC in ISO 8601
// ("2026-12-22T06:05:01.508Z"); lists, titles and reports show it in the user's time zone and
// locale ("22/12/2026 07:05"), the raw text only when it does not parse.
#include <QDateTime>
#include <QLocale>
#include <QString>
#include <string>

namespace seeker::ui {

inline QString runTimeText(const std::string& isoUtc) {
    const QString raw = QString::fromStdString(isoUtc);
    QDateTime t = QDateTime::fromString(raw, Qt::ISODateWithMs);
    if (!t.isValid()) t = QDateTime::fromString(raw, Qt::ISODate);
    if (!t.isValid()) return raw;
    return QLocale().toString(t.toLocalTime(), QLocale::ShortFormat);
}

}  // namespace seeker::ui
