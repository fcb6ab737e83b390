// arbib-workbench [--network FILE] [--world NAME|FILE] [--paused] [--language CODE]
//                 [--robot serial:DEVICE|epuck-serial:DEVICE [--baud B]]
//                 [--evolve CONFIG --out DIR [--threads N] [--measure]]
// Opens the workbench on the default world with the example network of Figure 2 (built in as a
// resource) and runs it; the options replace either and may keep it paused. --evolve starts an
// evolution job at once (as `arbib evolve --config CONFIG --out DIR`); with --measure the
// workbench prints the job's throughput and the event loop's worst delay and quits at the end.
// --robot serial:DEVICE drives a real Khepera on DEVICE (a port or a pty such as the one
// `arbib emulate --link /tmp/khepera` makes) instead of the simulated one.
#include <sys/resource.h>
#include <QApplication>
#include <QCommandLineParser>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QIcon>
#include <QLibraryInfo>
#include <QLocale>
#include <QMessageBox>
#include <QSettings>
#include <QTextStream>
#include <QTranslator>
#include <cstdio>

#include "cli/SignalWatcher.h"
#include "khepera/RobotLinkSpec.h"
#include "khepera/RobotMapping.h"
#include "khepera/SerialDialect.h"
#include "common/LatencyProbe.h"
#include "evolution/EvolutionPanel.h"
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

/// Installs the translations for `code` ("fr", "de"; empty = the system locale): ours from
/// the resources (:/i18n) and Qt's own for the standard dialogs.
void installTranslations(QCoreApplication& app, const QString& code) {
    const QLocale locale = code.isEmpty() ? QLocale::system() : QLocale(code);
    auto* ours = new QTranslator(&app);
    if (ours->load(locale, QStringLiteral("arbib"), QStringLiteral("_"), QStringLiteral(":/i18n")))
        QCoreApplication::installTranslator(ours);
    auto* qt = new QTranslator(&app);
    if (qt->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
                 QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        QCoreApplication::installTranslator(qt);
}

/// The workbench's command-line options, in the order --help lists them.
struct WorkbenchOptions {
    const QCommandLineOption network{
        QStringLiteral("network"),
        QApplication::translate("main", "Network file to run instead of the Figure 2 example."),
        QApplication::translate("main", "FILE")};
    const QCommandLineOption world{
        QStringLiteral("world"),
        QApplication::translate("main", "Built-in world name or world file (.json or .world)."),
        QApplication::translate("main", "NAME|FILE")};
    const QCommandLineOption paused{
        QStringLiteral("paused"),
        QApplication::translate("main", "Open paused instead of running.")};
    const QCommandLineOption language{
        QStringLiteral("language"),
        QApplication::translate("main", "User interface language (en, fr, de)."),
        QApplication::translate("main", "CODE")};
    const QCommandLineOption evolve{
        QStringLiteral("evolve"),
        QApplication::translate("main", "Start an evolution job with this configuration file."),
        QApplication::translate("main", "CONFIG")};
    const QCommandLineOption out{
        QStringLiteral("out"),
        QApplication::translate("main", "Output directory of the --evolve job (replaced)."),
        QApplication::translate("main", "DIR")};
    const QCommandLineOption threads{
        QStringLiteral("threads"),
        QApplication::translate("main", "Evaluation threads of the --evolve job (0 = all)."),
        QApplication::translate("main", "N"), QStringLiteral("0")};
    const QCommandLineOption measure{
        QStringLiteral("measure"),
        QApplication::translate("main",
                                "With --evolve: print generations per second and the "
                                "event loop's worst delay, then quit.")};
    const QCommandLineOption robot{
        QStringLiteral("robot"),
        QApplication::translate("main",
                                "Drive a real robot on this serial device: a Khepera "
                                "(serial:/dev/ttyUSB0, serial:/tmp/khepera) or an e-puck "
                                "(epuck-serial:/dev/rfcomm0)."),
        QApplication::translate("main", "serial:DEVICE")};
    const QCommandLineOption baud{
        QStringLiteral("baud"),
        QApplication::translate("main",
                                "Baud rate of --robot (Khepera: 9600, 19200, 38400, 57600, "
                                "115200, default 38400; e-puck: default 115200)."),
        QApplication::translate("main", "B")};
    const QCommandLineOption watchJob{
        QStringLiteral("watch-job"),
        QApplication::translate("main",
                                "Follow the evolution job in this directory read-only (a cluster "
                                "job's shared directory): its charts grow as its files do."),
        QApplication::translate("main", "DIR")};

    void addTo(QCommandLineParser& parser) const {
        parser.setApplicationDescription(QCoreApplication::translate(
            "main", "Watch a spiking nervous system drive a simulated Khepera robot."));
        parser.addHelpOption();
        parser.addVersionOption();
        for (const QCommandLineOption* o : {&robot, &baud, &network, &world, &paused, &language,
                                            &evolve, &out, &threads, &measure, &watchJob})
            parser.addOption(*o);
    }
};

/// Name, version and organisation (QSettings), and the language: --language, else the
/// View > Language choice, else the system locale.
void setUp(QCoreApplication& app, int argc, char* argv[]) {
    QCoreApplication::setApplicationName(QStringLiteral("arbib-workbench"));
    QCoreApplication::setApplicationVersion(QStringLiteral(ARBIB_VERSION));
    QCoreApplication::setOrganizationName(QStringLiteral("ARBIB"));
    QString language = QSettings().value(QStringLiteral("language")).toString();
    for (int i = 1; i + 1 < argc; ++i)
        if (QString::fromLocal8Bit(argv[i]) == QStringLiteral("--language"))
            language = QString::fromLocal8Bit(argv[i + 1]);
    installTranslations(app, language);
}

/// --help, --help-all, -h, -?, --version or -v: answered without a display (QApplication needs
/// one; a terminal on a server or in a package build has none).
bool asksForHelpOrVersion(int argc, char* argv[]) {
    for (int i = 1; i < argc; ++i) {
        const QByteArray a(argv[i]);
        if (a == "--help" || a == "--help-all" || a == "-h" || a == "-?" || a == "--version" ||
            a == "-v")
            return true;
    }
    return false;
}

}  // namespace

int main(int argc, char* argv[]) {
    if (asksForHelpOrVersion(argc, argv)) {
        QCoreApplication core(argc, argv);
        setUp(core, argc, argv);
        QCommandLineParser parser;
        WorkbenchOptions().addTo(parser);
        parser.process(core);  // prints the help or the version and exits
        return 0;
    }
    QApplication app(argc, argv);
    setUp(app, argc, argv);
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/resources/arbib-workbench.svg")));
    // Lets a Wayland compositor match the window to the installed menu entry and its icon.
    QGuiApplication::setDesktopFileName(QStringLiteral("arbib-workbench"));

    QCommandLineParser parser;
    const WorkbenchOptions options;
    options.addTo(parser);
    parser.process(app);
    arbib::RobotConnectionSettings robot;
    if (parser.isSet(options.robot)) {
        // The same parser as `arbib run --robot`; a bare device is a Khepera, `sim` the
        // simulated robot the window starts with anyway.
        try {
            const arbib::RobotLinkSpec spec =
                arbib::parseRobotLinkSpec(parser.value(options.robot), true);
            robot.robot = spec.robot;
            robot.device = spec.device;
            robot.baudRate = arbib::SerialDialect(robot.robot).defaultBaud();
            if (parser.isSet(options.baud)) {
                bool number = false;
                robot.baudRate = parser.value(options.baud).toInt(&number);
                if (!number) {
                    throw arbib::InputError(
                        QStringLiteral("--baud"),
                        QStringLiteral("expected a number, got '%1'").arg(parser.value(options.baud)));
                }
            }
            if (spec.serial)
                arbib::checkBaudRate(robot.baudRate, robot.robot);
            robot.maxSpeedUnits = arbib::MotorMapping::forRobot(robot.robot).maxUnits;
        } catch (const arbib::InputError& e) {
            std::fprintf(stderr, "arbib-workbench: %s\n", qPrintable(e.message()));
            return 2;
        }
    }

    arbib::World world;
    try {
        world = arbib::builtinWorld(arbib::defaultWorldName());
    } catch (const arbib::InputError&) {
        world.name = arbib::defaultWorldName();  // an empty walled arena rather than no window
    }
    // The example network, unless the command line names another (errors are shown once the
    // window is up, so the run is never held up by a dialog).
    QString problem;
    const bool ownNetwork = parser.isSet(options.network);
    const arbib::Network network = ownNetwork ? arbib::Network{} : defaultNetwork(problem);

    arbib::MainWindow window(world, network);
    // SIGINT / SIGTERM (Ctrl-C in the terminal, a logout, kill): stop a real robot (D,0,0 while
    // the line still works) and quit without the unsaved-work questions nobody is there to
    // answer; a running evolution is cancelled and keeps its checkpoints.
    arbib::cli::SignalWatcher stopSignals;
    QObject::connect(&stopSignals, &arbib::cli::SignalWatcher::signalled, &app, [&](int) {
        window.realRobot().disconnectRobot();
        std::fprintf(stderr, "arbib-workbench: stopped by signal %d%s\n", stopSignals.lastSignal(),
                     window.isRealMode() ? "; the real robot was sent D,0,0" : "");
        QApplication::exit(stopSignals.exitStatus());
    });
    if (!ownNetwork && problem.isEmpty())
        window.setNetworkSourceName(QStringLiteral("figure2.json"));
    window.restoreSettings();
    window.show();
    window.setRunning(!parser.isSet(options.paused));
    if (parser.isSet(options.world))
        window.openWorld(parser.value(options.world));
    if (ownNetwork)
        window.openNetwork(parser.value(options.network));
    // A real robot waits for the chosen world and network (its odometry starts at the world's
    // start pose), then starts unless --paused, like the simulation.
    if (!robot.device.isEmpty()) {
        window.useRealRobot(robot);
        window.setRunning(!parser.isSet(options.paused));
    }
    if (!problem.isEmpty())
        QMessageBox::warning(&window, QApplication::translate("main", "No example network"),
                             problem);

    arbib::LatencyProbe probe;
    QElapsedTimer jobClock;
    if (parser.isSet(options.watchJob) && parser.isSet(options.evolve)) {
        std::fprintf(stderr, "%s\n",
                     qPrintable(QCoreApplication::translate(
                         "main", "arbib-workbench: --watch-job and --evolve exclude each other")));
        return 2;
    }
    if (parser.isSet(options.watchJob)) {
        const QString dir = parser.value(options.watchJob);
        if (!QFileInfo(dir).isDir()) {
            std::fprintf(stderr, "%s\n",
                         qPrintable(QCoreApplication::translate(
                                        "main", "%1: --watch-job: not an existing directory")
                                        .arg(dir)));
            return 2;
        }
        if (auto* dock = window.findChild<QDockWidget*>(QStringLiteral("evolutionDock"))) {
            dock->show();
            dock->raise();
        }
        if (!window.evolutionPanel().followJob(dir))
            return 2;
    }
    if (parser.isSet(options.evolve)) {
        arbib::EvolutionConfig config;
        arbib::World evolutionWorld;
        try {
            config = arbib::readEvolutionConfigFile(parser.value(options.evolve));
            evolutionWorld = arbib::loadWorld(config.world);
        } catch (const arbib::InputError& e) {
            std::fprintf(stderr, "%s\n", qPrintable(e.message()));
            return 2;
        }
        arbib::EvolutionPanel& panel = window.evolutionPanel();
        const QString out = parser.isSet(options.out)
                                ? parser.value(options.out)
                                : arbib::EvolutionPanel::defaultOutputDirectory();
        panel.setFormConfig(config);
        panel.setOutputDirectory(out);
        // The job's charts in front (they share the right-hand dock area with the plots).
        if (auto* dock = window.findChild<QDockWidget*>(QStringLiteral("evolutionDock"))) {
            dock->show();
            dock->raise();
        }
        const int threads = parser.value(options.threads).toInt();
        if (parser.isSet(options.measure)) {
            QObject::connect(
                &panel.controller(), &arbib::EvolutionController::jobEnded, &app,
                [&](bool, const QString& error) {
                    probe.stop();
                    const double s = static_cast<double>(jobClock.elapsed()) / 1000.0;
                    const double gens = static_cast<double>(config.generations) * config.runs;
                    // CPU seconds of this (the GUI) thread and of the process.
                    auto cpuS = [](int who) {
                        rusage u{};
                        getrusage(who, &u);
                        return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
                               1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
                    };
                    std::printf(
                        "generations %g in %.3f s: %.4f generations/s; event "
                        "loop delay max %lld ms, p99 %.0f ms over %zu ticks; "
                        "CPU: GUI thread %.2f s, process %.2f s%s%s\n",
                        gens, s, gens / s, probe.maxLatenessMs(), probe.percentileMs(0.99),
                        probe.ticks(), cpuS(RUSAGE_THREAD), cpuS(RUSAGE_SELF),
                        error.isEmpty() ? "" : "; error: ", qPrintable(error));
                    std::fflush(stdout);
                    QApplication::quit();
                });
            // The probe starts with the first generation, once the window is up and painted,
            // so it measures the event loop during evolution rather than the start-up.
            QObject::connect(&panel.controller(), &arbib::EvolutionController::generationDone,
                             &probe, [&probe] {
                                 if (!probe.isRunning())
                                     probe.start();
                             });
        }
        jobClock.start();
        panel.controller().start(config, evolutionWorld, out, threads, true);
    }
    return app.exec();
}
