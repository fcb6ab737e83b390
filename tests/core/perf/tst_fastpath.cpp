// Speed never changes behaviour (docs/performance.md). The evaluation path's shortcuts (clearance
// map, free-space certificate, shared world model, one-pass network update) must give exactly
// the results of the straightforward computation:
//  - golden traces: whole runs, hashed row by row, equal those recorded with the simulator as it
//    was before any optimisation (commit d32bc64), for both IR models, noise on and off, lamps,
//    50 obstacles and a 50-neuron network;
//  - the clearance map equals a brute-force chessboard distance;
//  - the Michel IR sums equal a plain evaluation of all 15 sample points at many poses;
//  - NetworkEvaluator equals a trial-by-trial Simulation in a freshly built world;
//  - the checkpoint file equals the QJsonDocument of the whole checkpoint, as first written.
#include <QCryptographicHash>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <cmath>

#include "evolution/EvolutionRun.h"
#include "evolution/Fitness.h"
#include "network/NetworkJson.h"
#include "robot/Khepera.h"
#include "robot/ObstacleRaster.h"
#include "sim/Simulation.h"
#include "sim/TraceIO.h"
#include "util/Rng.h"
#include "world/BuiltinWorlds.h"
#include "world/WorldJson.h"

using namespace arbib;

namespace {

QString dataPath(const QString& name) {
    return QStringLiteral(ARBIB_SOURCE_DIR "/tests/data/perf/") + name;
}

QString examplePath(const QString& name) {
    return QStringLiteral(ARBIB_SOURCE_DIR "/examples/networks/") + name;
}

World worldNamed(const QString& name) {
    return name.endsWith(QLatin1String(".json")) ? readWorldFile(dataPath(name))
                                                 : builtinWorld(name);
}

/// SHA-256 of a CSV file without its '#' comment lines (what `grep -v '^#' | sha256sum` gives).
QByteArray rowsHash(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    QCryptographicHash h(QCryptographicHash::Sha256);
    while (!f.atEnd()) {
        const QByteArray line = f.readLine();
        if (!line.startsWith('#'))
            h.addData(line);
    }
    return h.result().toHex();
}

/// The Michel 1996 model computed the plain way: every sample point of docs/robot-model.md,
/// rotated with the same expressions as the simulator, looked up in the raster.
double plainMichelSum(const ObstacleRaster& raster, const Pose& pose, int sensor) {
    static const int kSideForward[5] = {2, 4, 8, 13, 20};
    static const int kSideSideways[5] = {2, 4, 5, 7, 9};
    static const double kSideValue[5] = {1023, 800, 600, 400, 60};
    static const int kCentreForward[5] = {6, 10, 16, 22, 29};
    static const double kCentreValue[5] = {900, 750, 650, 160, 40};
    const SensorPose sp = sensorPose(sensor);
    const double ca = std::cos(sp.heading), sa = std::sin(sp.heading);
    const double px = ObstacleRaster::kMichelPixel;
    const double c = std::cos(pose.theta), s = std::sin(pose.theta);
    double value = 0.0;
    for (int ray = 0; ray < 3; ++ray) {
        for (int k = 0; k < 5; ++k) {
            const double f = (ray == 1 ? kCentreForward[k] : kSideForward[k]) * px;
            const double side = ray == 0   ? kSideSideways[k] * px
                                : ray == 2 ? -kSideSideways[k] * px
                                           : 0.0;
            const double qx = sp.x + ca * f - sa * side, qy = sp.y + sa * f + ca * side;
            if (raster.occupied(pose.x + c * qx - s * qy, pose.y + s * qx + c * qy)) {
                value += ray == 1 ? kCentreValue[k] : kSideValue[k];
                break;
            }
        }
    }
    return value;
}

/// The checkpoint as checkpointToJson() first wrote it: one QJsonDocument of the whole object,
/// each network parsed back from networkToJson().
QByteArray documentCheckpoint(const EvolutionCheckpoint& cp) {
    QJsonArray pop;
    for (std::size_t i = 0; i < cp.population.size(); ++i) {
        QJsonObject ind;
        ind.insert(QStringLiteral("score"), i < cp.scores.size() ? cp.scores[i] : 0.0);
        ind.insert(QStringLiteral("network"),
                   QJsonDocument::fromJson(networkToJson(cp.population[i])).object());
        pop.append(ind);
    }
    auto hex = [](std::uint64_t v) {
        return QStringLiteral("%1").arg(v, 16, 16, QLatin1Char('0'));
    };
    QJsonArray rng;
    for (std::uint64_t w : cp.rng.words) rng.append(hex(w));
    QJsonObject root;
    root.insert(QStringLiteral("format"), QStringLiteral("arbib-evolution-checkpoint"));
    root.insert(QStringLiteral("version"), 1);
    root.insert(QStringLiteral("program_version"), cp.programVersion);
    root.insert(QStringLiteral("config"), evolutionConfigToJson(cp.config));
    root.insert(QStringLiteral("config_hash"), configHashString(cp.config));
    root.insert(QStringLiteral("run"), cp.run);
    root.insert(QStringLiteral("run_seed"), hex(runSeed(cp.config, cp.run)));
    root.insert(QStringLiteral("generation"), cp.generation);
    root.insert(QStringLiteral("evaluations"), static_cast<double>(cp.evaluations));
    root.insert(QStringLiteral("best_so_far"), cp.bestSoFar);
    root.insert(QStringLiteral("rng_state"), rng);
    root.insert(QStringLiteral("population"), pop);
    return QJsonDocument(root).toJson(QJsonDocument::Compact);
}

}  // namespace

class TestFastPath : public QObject {
    Q_OBJECT
private slots:
    void goldenTraces_data() {
        QTest::addColumn<QString>("network");
        QTest::addColumn<QString>("world");
        QTest::addColumn<bool>("kheperaII");
        QTest::addColumn<bool>("noise");
        QTest::addColumn<QByteArray>("traceHash");
        QTest::addColumn<QByteArray>("spikeHash");
        QTest::addColumn<QString>("contact");
        // 10019 steps (arbib run's default), seed 1. Hashes of the rows of `arbib run --trace
        // --spikes` recorded before the optimisations, at commit d32bc64 (docs/performance.md,
        // "The golden traces", gives the commands), under the frictionless `slide` contacts of
        // that time, which must still reproduce them. figure6-v1.json is
        // examples/networks/figure6.json as it was then (the example now routes neuron 6
        // straight to the motor, as the paper's text has it), figure2-v1.json likewise
        // figure2.json (the example now has its front sensory neurons at position 4).
        QTest::newRow("figure2 arena michel")
            << dataPath(QStringLiteral("figure2-v1.json")) << QStringLiteral("arena") << false
            << true
            << QByteArray("5211c39a478071c5966a7c86fd1fd16c1050278f97f9584faa680707f3100eae")
            << QByteArray("065573c54dbe12be6aec27135e1b69e710b9158671f91ec696b9f925c275a0d8")
            << QStringLiteral("slide");
        QTest::newRow("figure6 lamps michel")
            << dataPath(QStringLiteral("figure6-v1.json")) << QStringLiteral("lamps") << false
            << true
            << QByteArray("d209b9e7ef74a7525197fb3781548e6aeac3ae53215e11db778435e110780b47")
            << QByteArray("c66378e4753c1d50c9338a34d2bb8d666aab69aafcecfaaf89fb2fe9d4bfe34e")
            << QStringLiteral("slide");
        QTest::newRow("figure6 lamps no noise")
            << dataPath(QStringLiteral("figure6-v1.json")) << QStringLiteral("lamps") << false
            << false
            << QByteArray("577d29fa0823db8e4eaba051f235bf16ddc57f497092c91c16b36d76838aa41a")
            << QByteArray() << QStringLiteral("slide");
        QTest::newRow("figure6 lamps kheperaII")
            << dataPath(QStringLiteral("figure6-v1.json")) << QStringLiteral("lamps") << true
            << true
            << QByteArray("5e9f03c33102294ee6284b5f8ba9215fede6501c06007b945c669a56e70068c3")
            << QByteArray() << QStringLiteral("slide");
        QTest::newRow("evolved arena michel")
            << dataPath(QStringLiteral("evolved.json")) << QStringLiteral("arena") << false << true
            << QByteArray("e7d45c26b287ad4a28a579f3fba1eff4daedb3f82f666476aeaa53156937306e")
            << QByteArray("2ea79356c5f3836099ac25754c3923e74797910feb450c78a6b4a6136ca26b84")
            << QStringLiteral("slide");
        QTest::newRow("evolved arena kheperaII")
            << dataPath(QStringLiteral("evolved.json")) << QStringLiteral("arena") << true << true
            << QByteArray("af6352e5fde5dbbd8c2f5f54aa24e98146a6b44554170af46644d09b881b4bbc")
            << QByteArray() << QStringLiteral("slide");
        QTest::newRow("bench10 obstacles50 michel")
            << dataPath(QStringLiteral("bench10.json")) << QStringLiteral("cluttered50.json")
            << false << true
            << QByteArray("9e7016b79bbd5318d09d727fb18948ec2a7a167cbd0f3f7a79dd9ac6a18898c0")
            << QByteArray("e550453770c1cdcd7a8381d3d4fe58df4cb5f0509087926091403b7d54f2eba3")
            << QStringLiteral("slide");
        QTest::newRow("bench10 obstacles50 no noise")
            << dataPath(QStringLiteral("bench10.json")) << QStringLiteral("cluttered50.json")
            << false << false
            << QByteArray("c60354c79a129a4ff6ace53b198270c31ada9e95be1a7b0ce2eec82585ee6d2d")
            << QByteArray() << QStringLiteral("slide");
        QTest::newRow("bench10 obstacles50 kheperaII")
            << dataPath(QStringLiteral("bench10.json")) << QStringLiteral("cluttered50.json")
            << true << true
            << QByteArray("57fb4a30b47e0928ff46e05cc324376fa967c2faed19a57eb0a868a2f4d72d84")
            << QByteArray() << QStringLiteral("slide");
        QTest::newRow("bench10 lamps michel")
            << dataPath(QStringLiteral("bench10.json")) << QStringLiteral("lamps") << false << true
            << QByteArray("0c7a451cf0751fc2715f5dff6278dbe8205de40e2002ca76c70eb5d4697fd2f9")
            << QByteArray() << QStringLiteral("slide");
        QTest::newRow("bench50 arena michel")
            << dataPath(QStringLiteral("bench50.json")) << QStringLiteral("arena") << false << true
            << QByteArray("53c999b844883531b0b6e24586c56dccbbd12e0c027e8739875b2246a0b9abb7")
            << QByteArray("c18ff46e4c342ea95e1966fa5a7d6f6103945e622fbec514d7f80a52d88e59d7")
            << QStringLiteral("slide");
        // The same runs under the default KSim contacts and under friction (recorded when
        // the contact models were introduced).
        QTest::newRow("figure2 arena michel ksim")
            << dataPath(QStringLiteral("figure2-v1.json")) << QStringLiteral("arena") << false
            << true
            << QByteArray("ee1025f82e4639cb70fb751135305a11c47a958748214a38f40d4ec07e5167e1")
            << QByteArray("af4ecdfaf8391adb3716e579458f711db401df281eae2623beb960daf97d6a77")
            << QStringLiteral("ksim");
        QTest::newRow("figure6 lamps michel ksim")
            << examplePath(QStringLiteral("figure6.json")) << QStringLiteral("lamps") << false
            << true
            << QByteArray("daadd0a543484f3409d1d30f5fe75cefc495323e961686e5ba51f0361685ba88")
            << QByteArray("e338ab37ccab5f3a9168ec7f8effda01e7333f537b32c082660dbbc7567558fe")
            << QStringLiteral("ksim");
        QTest::newRow("bench10 obstacles50 no noise ksim")
            << dataPath(QStringLiteral("bench10.json")) << QStringLiteral("cluttered50.json")
            << false << false
            << QByteArray("fd1a3b0594aac33ef69be8e92c179a4f0ef2b28bf3537d5028b862a3fc072bbb")
            << QByteArray() << QStringLiteral("ksim");
        // This network never touches a wall: the contact model changes nothing.
        QTest::newRow("evolved arena michel ksim, no contact")
            << dataPath(QStringLiteral("evolved.json")) << QStringLiteral("arena") << false << true
            << QByteArray("e7d45c26b287ad4a28a579f3fba1eff4daedb3f82f666476aeaa53156937306e")
            << QByteArray("2ea79356c5f3836099ac25754c3923e74797910feb450c78a6b4a6136ca26b84")
            << QStringLiteral("ksim");
        QTest::newRow("figure2 arena michel friction")
            << dataPath(QStringLiteral("figure2-v1.json")) << QStringLiteral("arena") << false
            << true
            << QByteArray("8daf73f19659ba7cb133b41d2edf08e11356c5af2c428304301b7ce88316aaf8")
            << QByteArray("623e817230a21ee24a2496d6ebb11e282dc3f89845cff4808ee7767158df73c7")
            << QStringLiteral("friction");
    }
    void goldenTraces() {
        QFETCH(QString, network);
        QFETCH(QString, world);
        QFETCH(bool, kheperaII);
        QFETCH(bool, noise);
        QFETCH(QByteArray, traceHash);
        QFETCH(QByteArray, spikeHash);
        QFETCH(QString, contact);
        SimulationParams p;
        p.seed = 1;
        QVERIFY(contactModelFromString(contact.toLatin1().constData(), p.robot.contact));
        p.robot.irModel = kheperaII ? IrModel::KheperaII : IrModel::Michel1996;
        p.robot.sensorNoise = noise;
        p.robot.motorNoise = noise;
        Simulation sim(worldNamed(world), readNetworkFile(network), p);
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString tracePath = dir.filePath(QStringLiteral("trace.csv"));
        const QString spikePath = dir.filePath(QStringLiteral("spikes.csv"));
        TraceWriter trace(tracePath, {});
        SpikeWriter spikes(spikePath, {});
        for (int i = 0; i < 10019; ++i) {
            sim.step();
            trace.append(sim.lastRecord());
            spikes.append(sim.lastSpikes());
        }
        trace.finish();
        spikes.finish();
        QCOMPARE(rowsHash(tracePath), traceHash);
        if (!spikeHash.isEmpty())
            QCOMPARE(rowsHash(spikePath), spikeHash);
    }

    void clearanceMapIsTheChessboardDistance_data() {
        QTest::addColumn<bool>("solidBorder");
        QTest::newRow("solid border") << true;
        QTest::newRow("open border") << false;
    }
    void clearanceMapIsTheChessboardDistance() {
        QFETCH(bool, solidBorder);
        World w;
        w.width = 0.2;
        w.height = 0.13;
        w.solidBorder = solidBorder;
        WorldObject a;
        a.x = 0.05, a.y = 0.04, a.angle = 0.3, a.length = 0.05, a.width = 0.02;
        w.add(a);
        WorldObject b;
        b.kind = ObjectKind::Cork;
        b.x = 0.15, b.y = 0.1, b.length = 0.016, b.width = 0.016;
        w.add(b);
        const ObstacleRaster r(w);
        const double px = r.pixelSize();
        for (int row = 0; row < r.rows(); ++row) {
            for (int col = 0; col < r.columns(); ++col) {
                int d = ObstacleRaster::kMaxClearance;
                for (int j = -1; j <= r.rows(); ++j) {
                    for (int i = -1; i <= r.columns(); ++i) {
                        const bool outside = i < 0 || j < 0 || i >= r.columns() || j >= r.rows();
                        if (outside ? solidBorder : r.pixel(i, j))
                            d = std::min(d, std::max(std::abs(i - col), std::abs(j - row)));
                    }
                }
                QCOMPARE(r.clearanceAt((col + 0.5) * px, (row + 0.5) * px), d);
            }
        }
    }

    void michelSumsEqualThePlainModel_data() {
        QTest::addColumn<QString>("world");
        QTest::newRow("arena") << QStringLiteral("arena");
        QTest::newRow("lamps") << QStringLiteral("lamps");
        QTest::newRow("obstacles50") << QStringLiteral("cluttered50.json");
    }
    void michelSumsEqualThePlainModel() {
        QFETCH(QString, world);
        const World w = worldNamed(world);
        const ObstacleRaster raster(w);
        KheperaParams params;
        params.sensorNoise = false;
        KheperaSim robot(w, params);
        Rng rng(11), unused(0);
        int seen = 0;
        for (int n = 0; n < 20000; ++n) {
            // Poses anywhere, also overlapping obstacles or the border: setPose pushes them out.
            robot.setPose(
                {rng.uniform(0.0, w.width), rng.uniform(0.0, w.height), rng.uniform(-4.0, 4.0)});
            const SensorFrame f = robot.sense(unused);
            for (int i = 0; i < kSensorCount; ++i) {
                double expected = plainMichelSum(raster, robot.pose(), i);
                expected = expected < 7.0 ? 0.0 : std::min(expected, 1023.0);
                if (f.ir[static_cast<std::size_t>(i)] != expected) {
                    QFAIL(qPrintable(QStringLiteral("pose %1 %2 %3 sensor %4: %5, plain %6")
                                         .arg(robot.pose().x, 0, 'g', 17)
                                         .arg(robot.pose().y, 0, 'g', 17)
                                         .arg(robot.pose().theta, 0, 'g', 17)
                                         .arg(i)
                                         .arg(f.ir[static_cast<std::size_t>(i)])
                                         .arg(expected)));
                }
                seen += expected > 0.0 ? 1 : 0;
            }
        }
        QVERIFY(seen > 1000);  // the poses did meet obstacles
    }

    void evaluatorEqualsFreshSimulations() {
        const World w = worldNamed(QStringLiteral("cluttered50.json"));
        EvaluationParams e;
        e.steps = 400;
        e.trials = 3;
        Rng rng(5);
        const std::vector<Pose> starts = startPosesFor(w, e, rng);
        const NetworkEvaluator evaluator(w, e);
        for (const QString& name : {QStringLiteral("bench10.json"), QStringLiteral("bench50.json"),
                                    QStringLiteral("evolved.json")}) {
            const Network net = readNetworkFile(dataPath(name));
            double sum = 0.0;
            for (std::size_t t = 0; t < starts.size(); ++t) {
                const SimulationParams p = evaluationSimulationParams(e, Rng::derive(99, t));
                sum +=
                    runTrial(w, net, p, starts[t], e.steps).scaledValue(e.k, e.contactCoefficient);
            }
            const double reference = sum / static_cast<double>(starts.size());
            QCOMPARE(evaluator.evaluate(net, starts, 99), reference);
            QCOMPARE(evaluateNetwork(w, net, e, starts, 99), reference);
        }
    }

    void checkpointEqualsTheWholeDocument() {
        EvolutionConfig c;
        c.populationSize = 30;
        c.generations = 4;
        c.runs = 1;
        c.evaluation.steps = 50;
        EvolutionRun run(c, builtinWorld(QStringLiteral("arena")), 0);
        for (int g = 0; g < 4; ++g) QVERIFY(run.runGeneration());
        EvolutionCheckpoint cp = run.checkpoint();
        QCOMPARE(checkpointToJson(cp), documentCheckpoint(cp));

        // Values that QJsonValue stores as integers or writes with an exponent, signed zeros,
        // labels, diagram positions, a synapse on a synapse, an empty network.
        Rng rng(8);
        for (std::size_t i = 0; i < cp.population.size(); ++i) {
            Network& net = cp.population[i];
            std::vector<Neuron> neurons = net.neurons();
            for (Neuron& n : neurons) {
                n.params.tauMs = i % 3 == 0 ? 1e-7 * rng.uniform(1.0, 2.0) : 20.0;
                n.params.restingMv = i % 4 == 1 ? -0.0 : -70.25;
                n.params.refractoryMs = i % 5 == 2 ? 123456.0 : 0.1 + 0.2;
            }
            Network changed;
            changed.setMotorParams({i % 2 == 0 ? 1e5 : 99.5, i % 3 == 1 ? -0.0 : 1.0});
            for (const Neuron& n : neurons) changed.addNeuron(n);
            for (Synapse s : net.synapses()) {
                if (i % 2 == 0)
                    s.weightMv = std::round(s.weightMv);
                if (i % 4 == 1 && changed.synapses().empty())
                    s.weightMv = -0.0;
                changed.addSynapse(s);
            }
            if (i == 5 && !neurons.empty()) {
                Neuron labelled = neurons.back();
                labelled.id = 900;
                labelled.label = QStringLiteral("r\u00e9flexe \"1\"\n");
                labelled.diagramX = 12.5;
                labelled.diagramY = -3.0;
                changed.addNeuron(labelled);
            }
            if (i == 6 && !net.synapses().empty()) {
                Synapse onSynapse;
                onSynapse.id = 990;
                onSynapse.pre = neurons.front().id;
                onSynapse.postSynapse = net.synapses().front().id;
                onSynapse.weightMv = 3.0;
                changed.addSynapse(onSynapse);
            }
            changed.setNextIds(std::max(net.nextNeuronId(), 901),
                               std::max(net.nextSynapseId(), 991));
            net = i == 7 ? Network{} : changed;
        }
        cp.scores[3] = 2.0;
        cp.scores[4] = -0.0;
        QCOMPARE(checkpointToJson(cp), documentCheckpoint(cp));
    }
};

QTEST_GUILESS_MAIN(TestFastPath)
#include "tst_fastpath.moc"
