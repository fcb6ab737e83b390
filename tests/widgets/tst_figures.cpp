// The figures of `arbib reproduce`, rendered headless: each figure has content (not a blank
// image), the network figure draws the pruned Figure 2 network, the spike figure one row per
// motor neuron, and a tiny reproduction writes all four PNG files for the chosen run.
#include <QTemporaryDir>
#include <QtTest>
#include <set>

#include "analysis/Reproduction.h"
#include "figures/Figures.h"
#include "network/NetworkJson.h"
#include "world/BuiltinWorlds.h"

using namespace arbib;

namespace {

/// Fraction of pixels that are not white, and the number of distinct colours.
std::pair<double, int> inkAndColours(const QImage& img) {
    const QImage rgb = img.convertToFormat(QImage::Format_RGB32);
    std::set<QRgb> colours;
    qint64 ink = 0;
    for (int y = 0; y < rgb.height(); ++y) {
        const QRgb* line = reinterpret_cast<const QRgb*>(rgb.constScanLine(y));
        for (int x = 0; x < rgb.width(); ++x) {
            if (qGray(line[x]) < 245)
                ++ink;
            if (colours.size() < 1000)
                colours.insert(line[x]);
        }
    }
    return {static_cast<double>(ink) / (rgb.width() * rgb.height()),
            static_cast<int>(colours.size())};
}

/// Number of pixels close to `c`.
int pixelsNear(const QImage& img, QColor c) {
    const QImage rgb = img.convertToFormat(QImage::Format_RGB32);
    int n = 0;
    for (int y = 0; y < rgb.height(); ++y) {
        for (int x = 0; x < rgb.width(); ++x) {
            const QColor p = rgb.pixelColor(x, y);
            if (std::abs(p.red() - c.red()) + std::abs(p.green() - c.green()) +
                    std::abs(p.blue() - c.blue()) <
                30)
                ++n;
        }
    }
    return n;
}

/// The pixels that are `c` blended with the white background (anti-aliased thin lines are
/// mostly such blends): how many, and their bounding box.
struct Extent {
    int pixels = 0;
    QRect box;
};
Extent tintExtent(const QImage& img, QColor c) {
    const QImage rgb = img.convertToFormat(QImage::Format_RGB32);
    const double d[3] = {255.0 - c.red(), 255.0 - c.green(), 255.0 - c.blue()};
    const double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    Extent e;
    for (int y = 0; y < rgb.height(); ++y) {
        for (int x = 0; x < rgb.width(); ++x) {
            const QColor p = rgb.pixelColor(x, y);
            const double q[3] = {255.0 - p.red(), 255.0 - p.green(), 255.0 - p.blue()};
            // p = a c + (1 - a) white, with a fitted by least squares.
            const double a = (q[0] * d[0] + q[1] * d[1] + q[2] * d[2]) / dd;
            double residual = 0.0;
            for (int i = 0; i < 3; ++i) residual += std::abs(q[i] - a * d[i]);
            if (a > 0.25 && residual < 24.0) {
                ++e.pixels;
                e.box |= QRect(x, y, 1, 1);
            }
        }
    }
    return e;
}

void verifyNotBlank(const QImage& img, double minInk) {
    QVERIFY(!img.isNull());
    const auto [ink, colours] = inkAndColours(img);
    QVERIFY2(ink > minInk, qPrintable(QStringLiteral("ink %1").arg(ink)));
    QVERIFY2(colours > 8, qPrintable(QStringLiteral("%1 colours").arg(colours)));
}

Network figure2() {
    return readNetworkFile(QStringLiteral(ARBIB_SOURCE_DIR "/examples/networks/figure2.json"));
}

}  // namespace

class TestFigures : public QObject {
    Q_OBJECT
private slots:
    void networkFigureDrawsNeuronsAndBothSigns();
    void pathFigureDrawsWorldAndTrail();
    void spikeFigureHasOneRowPerMotorNeuron();
    void fitnessFigureDraws();
    void tinyReproductionWritesFigures();
};

void TestFigures::networkFigureDrawsNeuronsAndBothSigns() {
    Network net = pruneNetwork(figure2()).network;
    const QImage img = renderNetworkFigure(net, QStringLiteral("Figure 2"));
    QCOMPARE(img.size(), QSize(1000, 720));
    verifyNotBlank(img, 0.02);
    // Figure 2 has only excitatory synapses: blue arrows, no red ones.
    QVERIFY(pixelsNear(img, QColor(31, 111, 180)) > 200);
    const int redBefore = pixelsNear(img, QColor(214, 39, 40));
    net.findSynapse(3)->weightMv = -20.0;
    const QImage inhibited = renderNetworkFigure(net, QStringLiteral("Figure 2"));
    QVERIFY(pixelsNear(inhibited, QColor(214, 39, 40)) > redBefore + 100);
}

void TestFigures::pathFigureDrawsWorldAndTrail() {
    const World world = builtinWorld(QStringLiteral("lamps"));
    SimulationParams p;
    Simulation sim(world, figure2(), p);
    std::vector<StepRecord> trace;
    for (int i = 0; i < 1500; ++i) {
        sim.step();
        trace.push_back(sim.lastRecord());
    }
    const QImage empty = renderPathFigure(world, {}, QStringLiteral("Figure 3"));
    const QImage img = renderPathFigure(world, trace, QStringLiteral("Figure 3"));
    verifyNotBlank(empty, 0.05);
    verifyNotBlank(img, 0.05);
    QVERIFY(pixelsNear(img, QColor(165, 72, 45)) > 500);  // the bricks
    QVERIFY(pixelsNear(img, QColor(240, 200, 0)) > 100);  // the lamps
    // The trail adds ink of its own.
    QVERIFY(inkAndColours(img).first > inkAndColours(empty).first);
}

void TestFigures::spikeFigureHasOneRowPerMotorNeuron() {
    // Figure 2's motor neurons 101-104 (left forward, left reverse, right forward, right
    // reverse): neuron k spikes every 10 control steps during its first (k + 1) x 200 steps.
    // Each row is drawn in its own colour: row k must be a band of its own, below row k - 1,
    // holding neuron k's ticks (the longest train is the lowest row).
    const Network net = figure2();
    std::vector<SpikeEvent> spikes;
    for (int k = 0; k < 4; ++k) {
        for (int step = 0; step < (k + 1) * 200; step += 10)
            spikes.push_back({step * 30.0, 101 + k});
    }
    const QImage none = renderMotorSpikeFigure(net, {}, 30.0, 1000, QStringLiteral("Figure 4"));
    const QImage img = renderMotorSpikeFigure(net, spikes, 30.0, 1000, QStringLiteral("Figure 4"));
    verifyNotBlank(img, 0.01);
    const QColor rowColours[4] = {QColor(31, 119, 180), QColor(255, 127, 14), QColor(44, 160, 44),
                                  QColor(148, 103, 189)};
    QRect previous;
    for (int k = 0; k < 4; ++k) {
        QCOMPARE(tintExtent(none, rowColours[k]).pixels, 0);  // no spikes, no ticks
        const Extent e = tintExtent(img, rowColours[k]);
        const QString where = QStringLiteral("row %1: %2 pixels in x %3..%4, y %5..%6")
                                  .arg(k)
                                  .arg(e.pixels)
                                  .arg(e.box.left())
                                  .arg(e.box.right())
                                  .arg(e.box.top())
                                  .arg(e.box.bottom());
        qInfo("%s", qPrintable(where));
        QVERIFY2(e.pixels > 100, qPrintable(where));
        QVERIFY2(e.box.height() < img.height() / 8, qPrintable(where));  // one band
        if (k > 0) {
            QVERIFY2(e.box.top() > previous.bottom(), qPrintable(where));         // below the last
            QVERIFY2(e.box.right() > previous.right() + 100, qPrintable(where));  // longer
        }
        previous = e.box;
    }
}

void TestFigures::fitnessFigureDraws() {
    FitnessHistory h;
    for (int g = 0; g < 30; ++g) {
        h.generation.push_back(g);
        h.best.push_back(1.0 + 0.05 * g);
        h.mean.push_back(0.2 + 0.03 * g);
    }
    const QImage img = renderFitnessFigure(h, QStringLiteral("fitness"));
    verifyNotBlank(img, 0.01);
    QVERIFY(pixelsNear(img, QColor(214, 39, 40)) > 200);   // best
    QVERIFY(pixelsNear(img, QColor(31, 119, 180)) > 200);  // mean
}

void TestFigures::tinyReproductionWritesFigures() {
    QTemporaryDir tmp;
    QVERIFY(tmp.isValid());
    EvolutionConfig config = presetConfig(ReproductionPreset::Wall);
    config.runs = 2;
    config.generations = 3;
    config.populationSize = 10;
    config.evaluation.steps = 60;
    ReproductionOptions options;
    options.outDir = tmp.path();
    options.threads = 2;
    options.testSteps = 500;
    const World world = builtinWorld(config.world);
    std::vector<ReproductionRunResult> results;
    QVERIFY(runReproduction(config, world, options, results));
    const FitnessHistory history = readFitnessHistory(
        runDirectory(reproductionEvolutionDirectory(tmp.path()), 1) + QStringLiteral("/stats.csv"));
    QCOMPARE(history.generation, (std::vector<int>{0, 1, 2}));
    writeReproductionFigures(tmp.path(), world, config, results[1], history);
    for (const QString& f : reproductionFigureFiles(1)) {
        QImage img;
        QVERIFY2(img.load(tmp.filePath(f), "PNG"), qPrintable(f));
        verifyNotBlank(img, 0.005);
    }
    QVERIFY(reproductionFigureFiles(1).first().startsWith(QStringLiteral("figures/run-01-")));
}

QTEST_MAIN(TestFigures)
#include "tst_figures.moc"
