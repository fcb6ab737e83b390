// arbib-workbench [--network FILE] [--world NAME|FILE] [--paused]
// Opens the workbench on the default world with the example network of Figure 2 (built in as a
// resource) and runs it; the options replace either and may keep it paused.
#include <QApplication>
#include <QCommandLineParser>
#include <QFile>
#include <QIcon>
#include <QMessageBox>

#include "mainwindow/MainWindow.h"
#include "network/NetworkJson.h"
#include "util/InputError.h"
#include "world/BuiltinWorlds.h"

namespace {

const QString kDefaultNetwork = QStringLiteral(":/examples/networks/figure2.json");

/// The built-in example network; an empty network (the robot stands still) if it cannot be
/// read, which only a broken build can cause.
arbib::Network defaultNetwork(QString& problem) {
    QFile file(kDefaultNetwork);
    if (!file.open(QIODevice::ReadOnly)) {
        problem =
            QApplication::translate("main", "The example network %1 is missing from this build.")
                .arg(kDefaultNetwork);
        return {};
    }
    try {
        return arbib::parseNetwork(file.readAll(), kDefaultNetwork);
    } catch (const arbib::InputError& e) {
        problem = e.message();
        return {};
    }
}

}  // namespace

int main(int argc, char* argv[]) {
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("arbib-workbench"));
    QApplication::setApplicationVersion(QStringLiteral(ARBIB_VERSION));
    QApplication::setOrganizationName(QStringLiteral("ARBIB"));
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/resources/arbib-workbench.svg")));

    QCommandLineParser parser;
    parser.setApplicationDescription(QApplication::translate(
        "main", "Watch a spiking nervous system drive a simulated Khepera robot."));
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption networkOption(
        QStringLiteral("network"),
        QApplication::translate("main", "Network file to run instead of the Figure 2 example."),
        QApplication::translate("main", "FILE"));
    const QCommandLineOption worldOption(
        QStringLiteral("world"),
        QApplication::translate("main", "Built-in world name or world file (.json or .world)."),
        QApplication::translate("main", "NAME|FILE"));
    const QCommandLineOption pausedOption(
        QStringLiteral("paused"),
        QApplication::translate("main", "Open paused instead of running."));
    parser.addOption(networkOption);
    parser.addOption(worldOption);
    parser.addOption(pausedOption);
    parser.process(app);

    arbib::World world;
    try {
        world = arbib::builtinWorld(arbib::defaultWorldName());
    } catch (const arbib::InputError&) {
        world.name = arbib::defaultWorldName();  // an empty walled arena rather than no window
    }
    // The example network, unless the command line names another (errors are shown once the
    // window is up, so the run is never held up by a dialog).
    QString problem;
    const bool ownNetwork = parser.isSet(networkOption);
    const arbib::Network network = ownNetwork ? arbib::Network{} : defaultNetwork(problem);

    arbib::MainWindow window(world, network);
    if (!ownNetwork && problem.isEmpty())
        window.setNetworkSourceName(QStringLiteral("figure2.json"));
    window.show();
    window.setRunning(!parser.isSet(pausedOption));
    if (parser.isSet(worldOption))
        window.openWorld(parser.value(worldOption));
    if (ownNetwork)
        window.openNetwork(parser.value(networkOption));
    if (!problem.isEmpty())
        QMessageBox::warning(&window, QApplication::translate("main", "No example network"),
                             problem);
    return app.exec();
}
