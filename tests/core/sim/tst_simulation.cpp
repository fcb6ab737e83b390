// The control loop: reproducible runs, logs that read back as written.
#include <QTemporaryDir>
#include <QtTest>

#include "network/NetworkJson.h"
#include "sim/Simulation.h"
#include "sim/TraceIO.h"
#include "util/InputError.h"
#include "world/BuiltinWorlds.h"

using namespace arbib;

namespace {
Network figure2() {
    return readNetworkFile(QStringLiteral(ARBIB_SOURCE_DIR "/examples/networks/figure2.json"));
}

std::vector<StepRecord> runFor(const World& w, const Network& n, std::uint64_t seed, int steps) {
    SimulationParams p;
    p.seed = seed;
    Simulation sim(w, n, p);
    std::vector<StepRecord> rows;
    for (int i = 0; i < steps; ++i) {
        sim.step();
        rows.push_back(sim.lastRecord());
    }
    return rows;
}

bool same(const StepRecord& a, const StepRecord& b) {
    return a.step == b.step && a.timeS == b.timeS && a.pose.x == b.pose.x && a.pose.y == b.pose.y &&
           a.pose.theta == b.pose.theta && a.sensors.ir == b.sensors.ir &&
           a.sensors.light == b.sensors.light && a.speeds.left == b.speeds.left &&
           a.speeds.right == b.speeds.right && a.collisions == b.collisions;
}
}  // namespace

class TestSimulation : public QObject {
    Q_OBJECT
private slots:
    void sameSeedSameRunDifferentSeedDifferentRun() {
        const World w = builtinWorld(QStringLiteral("arena"));
        const Network n = figure2();
        const auto a = runFor(w, n, 7, 2000);
        const auto b = runFor(w, n, 7, 2000);
        const auto c = runFor(w, n, 8, 2000);
        bool differs = false;
        for (std::size_t i = 0; i < a.size(); ++i) {
            QVERIFY2(same(a[i], b[i]), qPrintable(QStringLiteral("step %1").arg(i)));
            differs |= !same(a[i], c[i]);
        }
        QVERIFY(differs);
    }
    void resetRepeatsTheRun() {
        Simulation sim(builtinWorld(QStringLiteral("arena")), figure2());
        std::vector<StepRecord> first;
        for (int i = 0; i < 500; ++i) {
            sim.step();
            first.push_back(sim.lastRecord());
        }
        sim.reset();
        QCOMPARE(sim.stepCount(), std::int64_t{0});
        for (int i = 0; i < 500; ++i) {
            sim.step();
            QVERIFY(same(sim.lastRecord(), first[i]));
        }
    }
    void timingOfAStep() {
        Simulation sim(builtinWorld(QStringLiteral("arena")), figure2());
        sim.step();
        sim.step();
        QCOMPARE(sim.lastRecord().step, std::int64_t{1});
        QCOMPARE(sim.lastRecord().timeS, 0.030);
        QCOMPARE(sim.timeS(), 0.060);
        for (const SpikeEvent& s : sim.lastSpikes()) {
            QVERIFY(s.timeMs > 30.0 && s.timeMs <= 60.0 + 1e-9);
        }
    }
    void traceRoundTrip() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("trace.csv"));
        const auto rows = runFor(builtinWorld(QStringLiteral("arena")), figure2(), 3, 300);
        TraceWriter w(path, {QStringLiteral("test run")});
        for (const auto& r : rows) w.append(r);
        w.finish();
        const TraceData back = readTraceFile(path);
        QCOMPARE(back.comments, QStringList{QStringLiteral("test run")});
        QCOMPARE(back.rows.size(), rows.size());
        for (std::size_t i = 0; i < rows.size(); ++i) QVERIFY(same(back.rows[i], rows[i]));
    }
    void unfinishedTraceLeavesExistingFileAlone() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("trace.csv"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("precious");
        f.close();
        {
            TraceWriter w(path, {});
            StepRecord r;
            w.append(r);
            // destroyed without finish(): an interrupted run
        }
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), QByteArray("precious"));
    }
    void malformedTraceNamesFileAndLine() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("bad.csv"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("step,t_s\n1,2\n");
        f.close();
        try {
            readTraceFile(path);
            QFAIL("expected InputError");
        } catch (const InputError& e) {
            QVERIFY(e.message().contains(path));
            QVERIFY(e.message().contains(QStringLiteral("x_m")));
        }
    }
};

QTEST_GUILESS_MAIN(TestSimulation)
#include "tst_simulation.moc"
