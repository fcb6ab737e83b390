// The live plots receive the runner's activity: spikes land in the raster, motor-neuron
// potentials in the traces, old data is trimmed, a reset clears, and exports write files.
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <qcustomplot.h>

#include "network/NetworkJson.h"
#include "plots/LivePlots.h"
#include "sim/SimulationRunner.h"
#include "world/BuiltinWorlds.h"

using namespace arbib;

class TestLivePlots : public QObject {
    Q_OBJECT
private slots:
    void receivesSpikesAndPotentials();
    void tracesTheMotorNeuronsByDefault();
    void exports();
};

namespace {
Network figure2() {
    return readNetworkFile(QStringLiteral(ARBIB_SOURCE_DIR "/examples/networks/figure2.json"));
}
}  // namespace

void TestLivePlots::receivesSpikesAndPotentials() {
    const Network net = figure2();
    SimulationRunner runner(builtinWorld(QStringLiteral("arena")), net);
    LivePlots plots;
    plots.setNetwork(net);
    QObject::connect(&runner, &SimulationRunner::activityReady, &plots, &LivePlots::addFrame);
    std::size_t spikes = 0;
    QObject::connect(&runner, &SimulationRunner::activityReady,
                     [&](const ActivityFrame& f) { spikes += f.spikes.size(); });
    for (int i = 0; i < 300; ++i) runner.stepOnce();
    QVERIFY(spikes > 0);
    QCOMPARE(plots.rasterPointCount(), static_cast<int>(spikes));
    QCOMPARE(plots.tracePointCount(), 300 * static_cast<int>(plots.tracedNeurons().size()));
    plots.setWindowSeconds(2.0);
    for (int i = 0; i < 300; ++i) runner.stepOnce();  // 18 s in all; > 2 x 2 s window trimmed
    QVERIFY(plots.tracePointCount() < 300 * static_cast<int>(plots.tracedNeurons().size()));
    runner.reset();
    QCOMPARE(plots.rasterPointCount(), 0);
}

void TestLivePlots::tracesTheMotorNeuronsByDefault() {
    const Network net = figure2();
    LivePlots plots;
    plots.setNetwork(net);
    std::set<int> motors;
    for (const Neuron& n : net.neurons())
        if (n.kind == NeuronKind::Motor)
            motors.insert(n.id);
    QCOMPARE(plots.tracedNeurons(), motors);
    QCOMPARE(plots.tracePlot()->graphCount(), static_cast<int>(motors.size()));
}

void TestLivePlots::exports() {
    const Network net = figure2();
    SimulationRunner runner(builtinWorld(QStringLiteral("arena")), net);
    LivePlots plots;
    plots.setNetwork(net);
    QObject::connect(&runner, &SimulationRunner::activityReady, &plots, &LivePlots::addFrame);
    for (int i = 0; i < 100; ++i) runner.stepOnce();
    QTemporaryDir dir;
    QString error;
    QVERIFY2(plots.exportFile(dir.filePath(QStringLiteral("p.png")), &error), qPrintable(error));
    QVERIFY2(plots.exportFile(dir.filePath(QStringLiteral("p.pdf")), &error), qPrintable(error));
    QVERIFY(QImage(dir.filePath(QStringLiteral("p.png"))).width() == 900);
    QVERIFY(QFileInfo(dir.filePath(QStringLiteral("p.pdf"))).size() > 1000);
}

QTEST_MAIN(TestLivePlots)
#include "tst_liveplots.moc"
