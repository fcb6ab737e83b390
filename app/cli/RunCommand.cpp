// arbib run: one network on the simulated Khepera in one world, or on a real (or emulated)
// Khepera over a serial link, with optional trace and spike logs.
#include <QCommandLineParser>
#include <QEventLoop>
#include <QTimer>
#include <cmath>

#include "cli/CliSupport.h"
#include "cli/Commands.h"
#include "cli/RobotLinkOption.h"
#include "cli/SignalWatcher.h"
#include "khepera/ControlLoop.h"
#include "khepera/RobotLinkSpec.h"
#include "khepera/SerialLink.h"
#include "network/NetworkJson.h"
#include "sim/Behaviour.h"
#include "sim/Simulation.h"
#include "sim/TraceIO.h"
#include "util/InputError.h"
#include "world/BuiltinWorlds.h"

namespace arbib::cli {

namespace {
/// The paper logged 10019 samples for its displayed run; that is the default run length.
constexpr long long kDefaultSteps = 10019;

Pose parseStart(const QString& text) {
    const QStringList parts = text.split(QLatin1Char(','));
    bool ok[3] = {false, false, false};
    if (parts.size() == 3) {
        const Pose p{parts[0].toDouble(&ok[0]), parts[1].toDouble(&ok[1]),
                     parts[2].toDouble(&ok[2]) * M_PI / 180.0};
        if (ok[0] && ok[1] && ok[2] && std::isfinite(p.x) && std::isfinite(p.y) &&
            std::isfinite(p.theta)) {
            return p;
        }
    }
    throw InputError(
        QStringLiteral("--start"),
        QStringLiteral("expected X_M,Y_M,THETA_DEG (e.g. 0.8,0.2,90), got '%1'").arg(text));
}

/// How a serial run is set up (the options that matter for a real robot).
struct SerialRun {
    SerialLinkParams link;
    ControlLoopParams loop;
    QString calibrationName;
    long long steps = 0;   ///< stop after this many control steps (0 = no limit)
    double seconds = 0.0;  ///< stop after this many wall-clock seconds (0 = no limit)
    bool quiet = false;
};

/// Drives the robot on `run.link` with `network` until the step or time limit, SIGINT/SIGTERM or
/// a link failure; every exit path leaves the robot with D,0,0 when the link still works.
int runOnSerial(const SerialRun& run, const Network& network, TraceWriter* trace,
                SpikeWriter* spikes, std::unique_ptr<WeightWriter>* weights,
                const QString& weightsPath, const QStringList& weightComments) {
    SerialLink link(run.link);
    ControlLoop control(&link, network, run.loop);
    if (weights && !weightsPath.isEmpty())
        *weights = std::make_unique<WeightWriter>(weightsPath, weightComments,
                                                  control.controller().compiled());
    SignalWatcher signalWatcher;
    QEventLoop events;
    QTimer limit;
    limit.setSingleShot(true);
    limit.setTimerType(Qt::PreciseTimer);
    QTimer guard;  // if stopping ever stalls, leave anyway
    guard.setSingleShot(true);
    int status = kExitOk;
    QString failure;
    bool started = false;
    long long spikeCount = 0;

    QObject::connect(&link, &RobotLink::opened, &events, [&](const QString& version) {
        if (!run.quiet)
            out(QStringLiteral("connected to %1 (%2)").arg(link.description(), version));
        started = true;
        control.start();
        if (run.seconds > 0.0)
            limit.start(static_cast<int>(std::lround(run.seconds * 1000.0)));
    });
    QObject::connect(&link, &RobotLink::failed, &events, [&](LinkError, const QString& message) {
        if (started)
            return;  // the control loop reports failures once it runs
        failure = message;
        status = kExitFailure;
        events.quit();
    });
    QObject::connect(&control, &ControlLoop::stepped, &events, [&](const RobotStep& s) {
        if (trace)
            trace->append(s.toStepRecord());
        if (spikes)
            spikes->append(control.controller().lastSpikes());
        if (weights && *weights)
            (*weights)->append(s.step, s.timeS, control.controller().compiled());
        spikeCount += static_cast<long long>(control.controller().lastSpikes().size());
        if (run.steps > 0 && s.step + 1 >= run.steps)
            control.stop();
    });
    QObject::connect(&control, &ControlLoop::failed, &events,
                     [&](LinkError, const QString& message) {
                         failure = message;
                         status = kExitFailure;
                     });
    QObject::connect(&control, &ControlLoop::finished, &events, [&] { events.quit(); });
    QObject::connect(&limit, &QTimer::timeout, &events, [&] { control.stop(); });
    QObject::connect(&guard, &QTimer::timeout, &events, [&] { events.quit(); });
    QObject::connect(&signalWatcher, &SignalWatcher::signalled, &events, [&](int) {
        guard.start(3000);
        if (control.isRunning()) {
            control.stop();
        } else if (control.state() != ControlLoop::State::Stopping) {
            events.quit();
        }
    });

    link.open();
    events.exec();
    link.close();  // D,0,0 once more, then close
    if (trace)
        trace->finish();
    if (spikes)
        spikes->finish();
    if (weights && *weights)
        (*weights)->finish();

    if (signalWatcher.lastSignal() != 0) {
        err(QStringLiteral("arbib run: stopped by signal %1; sent D,0,0")
                .arg(signalWatcher.lastSignal()));
        if (status == kExitOk)
            status = signalWatcher.exitStatus();
    }
    if (!failure.isEmpty())
        err(QStringLiteral("arbib: ") + failure);
    if (!run.quiet && started) {
        const Pose& end = control.odometry().pose();
        out(QStringLiteral("steps %1  wall %2 s  loop rate %3 Hz (control period %4 ms)  spikes %5")
                .arg(control.stepCount())
                .arg(control.meanRateHz() > 0
                         ? static_cast<double>(control.stepCount()) / control.meanRateHz()
                         : 0.0,
                     0, 'f', 2)
                .arg(control.meanRateHz(), 0, 'f', 1)
                .arg(run.loop.controlPeriodS * 1000.0, 0, 'f', 0)
                .arg(spikeCount));
        const LinkStats stats = link.stats();
        out(QStringLiteral("link: lost replies %1 of %2 commands (%3 resent, %4 late replies "
                           "discarded)")
                .arg(stats.lost)
                .arg(stats.commands)
                .arg(stats.resent)
                .arg(stats.staleReplies));
        out(QStringLiteral("odometry: travelled %1 m  final pose x=%2 m y=%3 m theta=%4 deg")
                .arg(control.odometry().pathLengthM(), 0, 'f', 3)
                .arg(end.x, 0, 'f', 3)
                .arg(end.y, 0, 'f', 3)
                .arg(end.theta * 180.0 / M_PI, 0, 'f', 1));
    }
    return status;
}
}  // namespace

int runCommand(const QStringList& args) {
    return guarded([&] {
        QCommandLineParser p;
        p.setApplicationDescription(QStringLiteral(
            "Run a spiking network on the simulated Khepera, or on a real one over a serial link "
            "(--robot serial:DEVICE)."));
        p.addHelpOption();
        p.addOptions({
            {QStringLiteral("network"), QStringLiteral("Network file (JSON)."),
             QStringLiteral("FILE")},
            {QStringLiteral("world"),
             QStringLiteral(
                 "Built-in world (arena, lamps) or a .json/.world file. Default: arena."),
             QStringLiteral("NAME|FILE")},
            {QStringLiteral("steps"), QStringLiteral("Control steps to run (default 10019)."),
             QStringLiteral("N")},
            {QStringLiteral("seconds"),
             QStringLiteral("Simulated seconds to run, instead of --steps."), QStringLiteral("S")},
            {QStringLiteral("seed"),
             QStringLiteral("Seed of the sensor and motor noise (default 1)."),
             QStringLiteral("N")},
            {QStringLiteral("trace"), QStringLiteral("Write the per-step trace CSV here."),
             QStringLiteral("FILE")},
            {QStringLiteral("spikes"),
             QStringLiteral("Write the spike log CSV (time_ms,neuron_id) here."),
             QStringLiteral("FILE")},
            {QStringLiteral("weights"),
             QStringLiteral("Write the efficacy of every plastic synapse per control step "
                            "(CSV step,time_s,syn_<id>...) here."),
             QStringLiteral("FILE")},
            {QStringLiteral("learning"),
             QStringLiteral("on (default) or off: off freezes plastic synapses at their "
                            "baselines (the control condition)."),
             QStringLiteral("on|off")},
            {QStringLiteral("start"),
             QStringLiteral("Start pose instead of the world's: x_m,y_m,theta_deg."),
             QStringLiteral("POSE")},
            {QStringLiteral("ir-model"), QStringLiteral("IR model: michel (default) or khepera2."),
             QStringLiteral("michel|khepera2")},
            {QStringLiteral("no-noise"), QStringLiteral("Switch off sensor and motor noise.")},
            {QStringLiteral("contact"),
             QStringLiteral("Contact model: ksim (default), friction or slide."),
             QStringLiteral("ksim|friction|slide")},
            {QStringLiteral("body"),
             QStringLiteral("Simulated body: khepera (default) or epuck (docs/robot-model.md)."),
             QStringLiteral("khepera|epuck")},
            {QStringLiteral("quiet"), QStringLiteral("Print nothing on success.")},
            {QStringLiteral("robot"),
             QStringLiteral("sim (default), serial:DEVICE (a real or emulated Khepera on a serial "
                            "port) or epuck-serial:DEVICE (an e-puck, e.g. /dev/rfcomm0)."),
             QStringLiteral("ROBOT")},
            {QStringLiteral("baud"),
             QStringLiteral("Serial: 9600, 19200, 38400 (default), 57600 or 115200; e-puck: "
                            "115200 (default), 230400, 460800 or 921600."),
             QStringLiteral("B")},
            {QStringLiteral("calibration"),
             QStringLiteral("Serial: sensor calibration khepera2 (default), none, or an "
                            "arbib-calibration JSON file."),
             QStringLiteral("NAME|FILE")},
            {QStringLiteral("max-speed"),
             QStringLiteral(
                 "Serial: D speed units at full motor command, 1..127 (default 10 = 0.08 m/s); "
                 "e-puck: steps/s, 1..1000 (default 621 = 0.08 m/s)."),
             QStringLiteral("UNITS")},
            {QStringLiteral("odometry-every"),
             QStringLiteral(
                 "Serial: read the position counters every K steps, 0 = never (default 1)."),
             QStringLiteral("K")},
            {QStringLiteral("timeout"),
             QStringLiteral("Serial: fixed reply timeout per attempt in ms (default: derived from "
                            "the baud rate, 50 ms at 38400; a command is sent twice at most)."),
             QStringLiteral("MS")},
        });
        parseOrThrow(p, QStringLiteral("run"), args);
        if (p.isSet(QStringLiteral("help"))) {
            out(commandHelp(p));
            return kExitOk;
        }
        if (p.isSet(QStringLiteral("steps")) && p.isSet(QStringLiteral("seconds"))) {
            throw InputError(QStringLiteral("arbib run"),
                             QStringLiteral("give --steps or --seconds, not both"));
        }
        const QString robot = p.isSet(QStringLiteral("robot")) ? p.value(QStringLiteral("robot"))
                                                               : QStringLiteral("sim");
        const RobotLinkSpec spec = parseRobotLinkSpec(robot);
        const bool serial = spec.serial;
        for (const char* opt : {"baud", "calibration", "max-speed", "odometry-every", "timeout"}) {
            if (!serial && p.isSet(QLatin1String(opt))) {
                throw InputError(QStringLiteral("--%1").arg(QLatin1String(opt)),
                                 QStringLiteral("only with --robot serial:DEVICE"));
            }
        }
        if (serial && p.isSet(QStringLiteral("body"))) {
            throw InputError(
                QStringLiteral("--body"),
                QStringLiteral("selects the simulated body; not with --robot serial:"));
        }
        const RobotKind body = robotKindOption(p, QStringLiteral("body"));
        const QString networkPath = requiredOption(p, QStringLiteral("network"));
        const QString worldArg = p.isSet(QStringLiteral("world")) ? p.value(QStringLiteral("world"))
                                                                  : QStringLiteral("arena");

        SimulationParams params;
        params.seed =
            static_cast<std::uint64_t>(intOption(p, QStringLiteral("seed"), 0, (1ll << 62), 1));
        const QString irModel = p.isSet(QStringLiteral("ir-model"))
                                    ? p.value(QStringLiteral("ir-model"))
                                    : QStringLiteral("michel");
        if (irModel == QLatin1String("michel")) {
            params.robot.irModel = IrModel::Michel1996;
        } else if (irModel == QLatin1String("khepera2")) {
            params.robot.irModel = IrModel::KheperaII;
        } else {
            throw InputError(QStringLiteral("--ir-model"),
                             QStringLiteral("expected michel or khepera2, got '%1'").arg(irModel));
        }
        if (p.isSet(QStringLiteral("no-noise"))) {
            params.robot.sensorNoise = false;
            params.robot.motorNoise = false;
        }
        params.robot.contact = contactOption(p);
        if (body != RobotKind::Khepera)
            setBody(params.robot, body);
        if (p.isSet(QStringLiteral("learning"))) {
            const QString learning = p.value(QStringLiteral("learning"));
            if (learning == QLatin1String("off")) {
                params.learning = Learning::Frozen;
            } else if (learning != QLatin1String("on")) {
                throw InputError(QStringLiteral("--learning"),
                                 QStringLiteral("expected on or off, got '%1'").arg(learning));
            }
        }
        long long steps = intOption(p, QStringLiteral("steps"), 1, 100000000, kDefaultSteps);
        if (p.isSet(QStringLiteral("seconds"))) {
            const double s =
                doubleOption(p, QStringLiteral("seconds"), params.controlPeriodS, 3.0e6, 0);
            steps = std::llround(s / params.controlPeriodS);
        }

        const Network network = readNetworkFile(networkPath);
        World world = loadWorld(worldArg);
        if (p.isSet(QStringLiteral("start")))
            world.robotStart = parseStart(p.value(QStringLiteral("start")));

        if (serial) {
            SerialRun run;
            run.loop = ControlLoopParams::forRobot(spec.robot);
            run.link.robot = spec.robot;
            run.link.device = spec.device;
            run.link.baudRate = baudOption(p, spec.robot);
            run.link.timeoutMs =
                static_cast<int>(intOption(p, QStringLiteral("timeout"), 10, 60000, 0));
            if (spec.robot == RobotKind::EPuck && p.isSet(QStringLiteral("calibration"))) {
                throw InputError(QStringLiteral("--calibration"),
                                 QStringLiteral("only for a Khepera: an e-puck's readings are "
                                                "mapped by the e-puck model (docs/serial.md)"));
            }
            run.calibrationName = p.isSet(QStringLiteral("calibration"))
                                      ? p.value(QStringLiteral("calibration"))
                                  : spec.robot == RobotKind::EPuck ? QStringLiteral("epuck-model")
                                                                   : QStringLiteral("khepera2");
            if (spec.robot == RobotKind::Khepera)
                run.loop.calibration = RobotCalibration::load(run.calibrationName);
            run.loop.controlPeriodS = params.controlPeriodS;
            run.loop.neuronSubsteps = params.neuronSubsteps;
            run.loop.motors.maxUnits = static_cast<int>(
                intOption(p, QStringLiteral("max-speed"), 1, run.loop.motors.limitUnits(),
                          run.loop.motors.maxUnits));
            run.loop.odometryEvery =
                static_cast<int>(intOption(p, QStringLiteral("odometry-every"), 0, 1000000, 1));
            if (spec.robot == RobotKind::Khepera)
                run.loop.wheelBaseM = params.robot.wheelBase;
            run.loop.start = world.robotStart;
            run.loop.learning = params.learning;
            run.quiet = p.isSet(QStringLiteral("quiet"));
            if (p.isSet(QStringLiteral("seconds"))) {
                run.seconds = doubleOption(p, QStringLiteral("seconds"), 0.001, 3.0e6, 0);
            } else {
                run.steps = steps;
            }
            const QStringList serialComments{
                QStringLiteral("arbib %1 run").arg(QStringLiteral(ARBIB_VERSION)),
                QStringLiteral("network=%1 robot=%2 baud=%3 calibration=%4 max_speed_units=%5 "
                               "odometry_every=%6")
                    .arg(networkPath, robot)
                    .arg(run.link.baudRate)
                    .arg(run.calibrationName)
                    .arg(run.loop.motors.maxUnits)
                    .arg(run.loop.odometryEvery),
                QStringLiteral("control_period_s=%1 neuron_substeps=%2 %3")
                    .arg(params.controlPeriodS)
                    .arg(params.neuronSubsteps)
                    .arg(run.seconds > 0 ? QStringLiteral("seconds=%1").arg(run.seconds)
                                         : QStringLiteral("steps=%1").arg(run.steps)),
                QStringLiteral("real robot: t_s wall clock; x_m,y_m,theta_rad odometry from the "
                               "world's start pose; ir/light raw robot values%1; speeds = D "
                               "units x %2 m/s; collision not measured (0)")
                    .arg(spec.robot == RobotKind::EPuck
                             ? QStringLiteral(" (e-puck: proximity and ambient, e-puck order)")
                             : QString())
                    .arg(run.loop.motors.unitMps()),
            };
            std::unique_ptr<TraceWriter> serialTrace;
            std::unique_ptr<SpikeWriter> serialSpikes;
            if (p.isSet(QStringLiteral("trace")))
                serialTrace =
                    std::make_unique<TraceWriter>(p.value(QStringLiteral("trace")), serialComments);
            if (p.isSet(QStringLiteral("spikes")))
                serialSpikes = std::make_unique<SpikeWriter>(p.value(QStringLiteral("spikes")),
                                                             serialComments);
            std::unique_ptr<WeightWriter> serialWeights;
            return runOnSerial(run, network, serialTrace.get(), serialSpikes.get(), &serialWeights,
                               p.value(QStringLiteral("weights")), serialComments);
        }

        QStringList comments{
            QStringLiteral("arbib %1 run").arg(QStringLiteral(ARBIB_VERSION)),
            QStringLiteral("network=%1 world=%2 seed=%3 steps=%4")
                .arg(networkPath, worldArg)
                .arg(params.seed)
                .arg(steps),
            QStringLiteral("control_period_s=%1 neuron_substeps=%2 ir_model=%3 noise=%4 "
                           "contact=%5 learning=%6")
                .arg(params.controlPeriodS)
                .arg(params.neuronSubsteps)
                .arg(irModel)
                .arg(p.isSet(QStringLiteral("no-noise")) ? QStringLiteral("off")
                                                         : QStringLiteral("on"))
                .arg(QLatin1String(toString(params.robot.contact)))
                .arg(params.learning == Learning::Frozen ? QStringLiteral("off")
                                                         : QStringLiteral("on")),
        };
        if (body != RobotKind::Khepera)
            comments.append(QStringLiteral("body=%1").arg(QLatin1String(toString(body))));
        std::unique_ptr<TraceWriter> trace;
        std::unique_ptr<SpikeWriter> spikes;
        if (p.isSet(QStringLiteral("trace")))
            trace = std::make_unique<TraceWriter>(p.value(QStringLiteral("trace")), comments);
        if (p.isSet(QStringLiteral("spikes")))
            spikes = std::make_unique<SpikeWriter>(p.value(QStringLiteral("spikes")), comments);

        Simulation sim(world, network, params);
        std::unique_ptr<WeightWriter> weights;
        if (p.isSet(QStringLiteral("weights")))
            weights = std::make_unique<WeightWriter>(p.value(QStringLiteral("weights")), comments,
                                                     sim.compiled());
        std::vector<StepRecord> records;
        records.reserve(static_cast<std::size_t>(std::min<long long>(steps, 2000000)));
        long long spikeCount = 0;
        for (long long i = 0; i < steps; ++i) {
            sim.step();
            if (trace)
                trace->append(sim.lastRecord());
            if (spikes)
                spikes->append(sim.lastSpikes());
            if (weights)
                weights->append(sim.lastRecord().step, sim.timeS(), sim.compiled());
            spikeCount += static_cast<long long>(sim.lastSpikes().size());
            if (records.size() < 2000000)
                records.push_back(sim.lastRecord());
        }
        if (trace)
            trace->finish();
        if (spikes)
            spikes->finish();
        if (weights)
            weights->finish();

        if (!p.isSet(QStringLiteral("quiet"))) {
            BehaviourRules rules;
            rules.robotRadiusM = params.robot.radius;  // the gap to a wall is the body's
            const BehaviourReport rep = classifyBehaviour(records, sim.world(), rules);
            const Pose& end = sim.robot().pose();
            out(QStringLiteral("steps %1  simulated %2 s  spikes %3  collision steps %4")
                    .arg(steps)
                    .arg(sim.timeS(), 0, 'f', 2)
                    .arg(spikeCount)
                    .arg(sim.totalCollisionSteps()));
            out(QStringLiteral("travelled %1 m  final pose x=%2 m y=%3 m theta=%4 deg")
                    .arg(rep.measures.pathLengthM, 0, 'f', 3)
                    .arg(end.x, 0, 'f', 3)
                    .arg(end.y, 0, 'f', 3)
                    .arg(end.theta * 180.0 / M_PI, 0, 'f', 1));
            out(QStringLiteral("behaviour %1 (%2)").arg(toString(rep.behaviour), rep.reason));
        }
        return kExitOk;
    });
}

}  // namespace arbib::cli
