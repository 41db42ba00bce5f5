// seeker: the desktop application.
#include <QApplication>
#include <QCommandLineParser>

#include <iostream>

#include "editor/geo_actions.h"
#include "main_window.h"
#include "seeker_version.h"

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QApplication::setOrganizationName("Seeker");
    QApplication::setApplicationName("seeker");
    QApplication::setApplicationVersion(SEEKER_VERSION);
    QCommandLineParser p;
    p.setApplicationDescription("Seeker: UAV multi-target search planner");
    p.addHelpOption();
    p.addVersionOption();
    p.addPositionalArgument("scenario", "a scenario file to open");
    QCommandLineOption db("db", "the results database", "path");
    QCommandLineOption noRecovery("no-recovery", "do not offer to recover autosaved work");
    QCommandLineOption background("background", "a geo-referenced image under the map (GeoTIFF, or PNG/JPEG with a world file)", "image");
    p.addOption(db);
    p.addOption(background);
    p.addOption(noRecovery);
    p.process(app);
    seeker::ui::MainWindowOptions opt;
    opt.databasePath = p.value(db);
    opt.offerRecovery = !p.isSet(noRecovery);
    seeker::ui::MainWindow w(opt);
    w.show();
    if (!p.positionalArguments().isEmpty())
        w.openFile(p.positionalArguments().front());
    else
        w.openStartingMission();
    if (p.isSet(background)) {
        QString err;
        if (!w.geo()->loadBackground(p.value(background), err))
            std::cerr << "seeker: " << p.value(background).toStdString() << ": " << err.toStdString() << "\n";
    }
    return app.exec();
}
