// arbib run: one network on the simulated Khepera in one world, with optional trace and spike logs.
#include <QCommandLineParser>
#include <cmath>

#include "cli/CliSupport.h"
#include "cli/Commands.h"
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
        if (ok[0] && ok[1] && ok[2] && std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta)) {
            return p;
        }
    }
    throw InputError(QStringLiteral("--start"),
                     QStringLiteral("expected X_M,Y_M,THETA_DEG (e.g. 0.8,0.2,90), got '%1'").arg(text));
}
}  // namespace

int runCommand(const QStringList& args) {
    return guarded([&] {
        QCommandLineParser p;
        p.setApplicationDescription(QStringLiteral("Run a spiking network on the simulated Khepera."));
        p.addHelpOption();
        p.addOptions({
            {QStringLiteral("network"), QStringLiteral("Network file (JSON)."), QStringLiteral("FILE")},
            {QStringLiteral("world"), QStringLiteral("Built-in world (arena, lamps) or a .json/.world file. Default: arena."), QStringLiteral("NAME|FILE")},
            {QStringLiteral("steps"), QStringLiteral("Control steps to run (default 10019)."), QStringLiteral("N")},
            {QStringLiteral("seconds"), QStringLiteral("Simulated seconds to run, instead of --steps."), QStringLiteral("S")},
            {QStringLiteral("seed"), QStringLiteral("Seed of the sensor and motor noise (default 1)."), QStringLiteral("N")},
            {QStringLiteral("trace"), QStringLiteral("Write the per-step trace CSV here."), QStringLiteral("FILE")},
            {QStringLiteral("spikes"), QStringLiteral("Write the spike log CSV (time_ms,neuron_id) here."), QStringLiteral("FILE")},
            {QStringLiteral("start"), QStringLiteral("Start pose instead of the world's: x_m,y_m,theta_deg."), QStringLiteral("POSE")},
            {QStringLiteral("ir-model"), QStringLiteral("IR model: michel (default) or khepera2."), QStringLiteral("MODEL")},
            {QStringLiteral("no-noise"), QStringLiteral("Switch off sensor and motor noise.")},
            {QStringLiteral("quiet"), QStringLiteral("Print nothing on success.")},
        });
        parseOrThrow(p, QStringLiteral("run"), args);
        if (p.isSet(QStringLiteral("help"))) {
            out(p.helpText());
            return kExitOk;
        }
        if (p.isSet(QStringLiteral("steps")) && p.isSet(QStringLiteral("seconds"))) {
            throw InputError(QStringLiteral("arbib run"), QStringLiteral("give --steps or --seconds, not both"));
        }
        const QString networkPath = requiredOption(p, QStringLiteral("network"));
        const QString worldArg = p.isSet(QStringLiteral("world")) ? p.value(QStringLiteral("world")) : QStringLiteral("arena");

        SimulationParams params;
        params.seed = static_cast<std::uint64_t>(intOption(p, QStringLiteral("seed"), 0, (1ll << 62), 1));
        const QString irModel = p.isSet(QStringLiteral("ir-model")) ? p.value(QStringLiteral("ir-model")) : QStringLiteral("michel");
        if (irModel == QLatin1String("michel")) {
            params.robot.irModel = IrModel::Michel1996;
        } else if (irModel == QLatin1String("khepera2")) {
            params.robot.irModel = IrModel::KheperaII;
        } else {
            throw InputError(QStringLiteral("--ir-model"), QStringLiteral("expected michel or khepera2, got '%1'").arg(irModel));
        }
        if (p.isSet(QStringLiteral("no-noise"))) {
            params.robot.sensorNoise = false;
            params.robot.motorNoise = false;
        }
        long long steps = intOption(p, QStringLiteral("steps"), 1, 100000000, kDefaultSteps);
        if (p.isSet(QStringLiteral("seconds"))) {
            const double s = doubleOption(p, QStringLiteral("seconds"), params.controlPeriodS, 3.0e6, 0);
            steps = std::llround(s / params.controlPeriodS);
        }

        const Network network = readNetworkFile(networkPath);
        World world = loadWorld(worldArg);
        if (p.isSet(QStringLiteral("start"))) world.robotStart = parseStart(p.value(QStringLiteral("start")));

        const QStringList comments{
            QStringLiteral("arbib %1 run").arg(QStringLiteral(ARBIB_VERSION)),
            QStringLiteral("network=%1 world=%2 seed=%3 steps=%4").arg(networkPath, worldArg).arg(params.seed).arg(steps),
            QStringLiteral("control_period_s=%1 neuron_substeps=%2 ir_model=%3 noise=%4")
                .arg(params.controlPeriodS).arg(params.neuronSubsteps).arg(irModel)
                .arg(p.isSet(QStringLiteral("no-noise")) ? QStringLiteral("off") : QStringLiteral("on")),
        };
        std::unique_ptr<TraceWriter> trace;
        std::unique_ptr<SpikeWriter> spikes;
        if (p.isSet(QStringLiteral("trace"))) trace = std::make_unique<TraceWriter>(p.value(QStringLiteral("trace")), comments);
        if (p.isSet(QStringLiteral("spikes"))) spikes = std::make_unique<SpikeWriter>(p.value(QStringLiteral("spikes")), comments);

        Simulation sim(world, network, params);
        std::vector<StepRecord> records;
        records.reserve(static_cast<std::size_t>(std::min<long long>(steps, 2000000)));
        long long spikeCount = 0;
        for (long long i = 0; i < steps; ++i) {
            sim.step();
            if (trace) trace->append(sim.lastRecord());
            if (spikes) spikes->append(sim.lastSpikes());
            spikeCount += static_cast<long long>(sim.lastSpikes().size());
            if (records.size() < 2000000) records.push_back(sim.lastRecord());
        }
        if (trace) trace->finish();
        if (spikes) spikes->finish();

        if (!p.isSet(QStringLiteral("quiet"))) {
            const BehaviourReport rep = classifyBehaviour(records, sim.world());
            const Pose& end = sim.robot().pose();
            out(QStringLiteral("steps %1  simulated %2 s  spikes %3  collision steps %4")
                    .arg(steps).arg(sim.timeS(), 0, 'f', 2).arg(spikeCount).arg(sim.totalCollisionSteps()));
            out(QStringLiteral("travelled %1 m  final pose x=%2 m y=%3 m theta=%4 deg")
                    .arg(rep.measures.pathLengthM, 0, 'f', 3).arg(end.x, 0, 'f', 3).arg(end.y, 0, 'f', 3)
                    .arg(end.theta * 180.0 / M_PI, 0, 'f', 1));
            out(QStringLiteral("behaviour %1 (%2)").arg(toString(rep.behaviour), rep.reason));
        }
        return kExitOk;
    });
}

}  // namespace arbib::cli
