#include <QGuiApplication>

#include <iostream>

#include "cli/args.h"
#include "cli/commands.h"
#include "report/report.h"
#include "store/store.h"

namespace seeker::cli {

namespace {
const char* kReportHelp = R"(Usage: seeker-cli report RUN -o REPORT.pdf|REPORT.html|REPORT.csv [--db PATH]

Writes a report of a stored run (see seeker-cli runs list): the scenario's picture, the
configuration, the results in Table II's layout with the paper's numbers where they apply,
the first episode's trajectories, the training curves, versions, seeds and date. The format
follows the file's extension; .csv writes the results table only. Needs no display.
A generalist's training run (kind train-generalist) has no mission and is refused: report a
comparison that flies its policy instead.
)";
}

int cmdReport(const Argv& a) {
    Args args;
    std::string err;
    if (auto done = openCommand(a, "report", kReportHelp, {{"--output", "-o", true}, {"--db", "", true}}, args)) return *done;
    if (args.positional().size() != 1) return usageError("report", "give one RUN id");
    int64_t id = 0;
    if (!parseRunId(args.positional()[0], id))
        return usageError("report", "RUN must be a run id (1 to 9223372036854775807), got '" + args.positional()[0] + "'");
    if (!args.has("--output")) return usageError("report", "-o REPORT is required");
    qputenv("QT_QPA_PLATFORM", "offscreen");
    int argc = 1;
    char name[] = "seeker-cli";
    char* argv[] = {name, nullptr};
    QGuiApplication app(argc, argv);
    QString error;
    const QString out = QString::fromStdString(*args.value("--output"));
    if (!seeker::ui::writeReport(QString::fromStdString(args.value("--db").value_or(Store::defaultPath())), id, out, error)) {
        return fail("report", error.toStdString());
    }
    std::cout << "wrote " << out.toStdString() << "\n";
    return kExitOk;
}

}  // namespace seeker::cli
