#pragma once
// Reports of a stored run, as PDF, HTML or CSV (by the output's extension): the scenario's
// picture, the configuration, training curves, the comparison table in Table II's layout (with
// the paper's numbers where they apply), trajectory pictures, versions, seeds and date.
// Needs a QApplication (the offscreen platform is enough).
#include <QString>

namespace seeker::ui {

bool writeReport(const QString& databasePath, qint64 runId, const QString& outPath, QString& error);

}  // namespace seeker::ui
