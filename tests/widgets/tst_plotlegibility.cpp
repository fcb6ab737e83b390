// The live plots stay legible however many neurons there are and however small the dock is:
// raster rows lower than a label are labelled sparsely instead of printing over each other,
// and the potentials' legend sits above the traces, never over them.
#include <qcustomplot.h>
#include <QSplitter>
#include <QTest>

#include "plots/LivePlots.h"

using namespace arbib;

namespace {

/// `sensors` IR sensory neurons, `inter` interneurons and the four motor neurons.
Network network(int sensors, int inter) {
    Network net;
    for (int i = 0; i < sensors; ++i) {
        Neuron n;
        n.kind = NeuronKind::Sensory;
        n.sensor = SensorType::Ir;
        n.sensorPosition = i % kSensorCount;
        net.addNeuron(n);
    }
    for (int i = 0; i < inter; ++i) {
        Neuron n;
        n.kind = NeuronKind::Inter;
        net.addNeuron(n);
    }
    for (MotorRole r : {MotorRole::LeftForward, MotorRole::LeftReverse, MotorRole::RightForward,
                        MotorRole::RightReverse}) {
        Neuron n;
        n.kind = NeuronKind::Motor;
        n.motor = r;
        net.addNeuron(n);
    }
    return net;
}

/// Labels the raster's y axis prints (non-empty tick labels).
int shownLabels(QCustomPlot* raster) {
    auto ticker = raster->yAxis->ticker().dynamicCast<QCPAxisTickerText>();
    if (!ticker)
        return -1;
    int n = 0;
    for (const QString& label : ticker->ticks()) n += label.isEmpty() ? 0 : 1;
    return n;
}

/// The smallest vertical distance (px) between two consecutive labelled raster rows.
double labelSpacingPx(QCustomPlot* raster) {
    auto ticker = raster->yAxis->ticker().dynamicCast<QCPAxisTickerText>();
    double last = -1.0, best = 1e9;
    for (auto it = ticker->ticks().constBegin(); it != ticker->ticks().constEnd(); ++it) {
        if (it.value().isEmpty())
            continue;
        const double px = raster->yAxis->coordToPixel(it.key());
        if (last >= 0.0)
            best = std::min(best, std::abs(px - last));
        last = px;
    }
    return best;
}

}  // namespace

class TestPlotLegibility : public QObject {
    Q_OBJECT
private slots:
    void crowdedRowsAreLabelledSparsely();
    void legendStaysOffTheTraces();
};

void TestPlotLegibility::crowdedRowsAreLabelledSparsely() {
    LivePlots plots;
    plots.setNetwork(network(16, 20));  // 40 rows
    plots.resize(600, 420);
    plots.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plots));
    QCustomPlot* raster = plots.rasterPlot();
    raster->replot();
    const double fontPx = QFontMetricsF(raster->yAxis->tickLabelFont()).height();
    QVERIFY2(plots.rasterLabelEvery() > 1, qPrintable(QString::number(raster->height())));
    QVERIFY(shownLabels(raster) < 40);
    QVERIFY(shownLabels(raster) > 1);
    QVERIFY2(labelSpacingPx(raster) >= fontPx - 1.0,
             qPrintable(QStringLiteral("labels %1 px apart, font %2 px")
                            .arg(labelSpacingPx(raster))
                            .arg(fontPx)));

    // With room for every row, every neuron is labelled.
    plots.resize(600, 2400);
    QTRY_COMPARE(plots.rasterLabelEvery(), 1);
    QCOMPARE(shownLabels(raster), 40);
}

void TestPlotLegibility::legendStaysOffTheTraces() {
    LivePlots plots;
    const Network net = network(2, 2);
    plots.setNetwork(net);
    std::set<int> all;
    for (const Neuron& n : net.neurons()) all.insert(n.id);
    plots.setTracedNeurons(all);  // eight traces, eight legend items
    plots.resize(500, 500);
    plots.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plots));
    QCustomPlot* traces = plots.tracePlot();
    traces->replot();
    QCOMPARE(traces->legend->itemCount(), 8);
    QVERIFY(traces->legend->visible());
    const QRect data = traces->axisRect()->rect();
    for (int i = 0; i < traces->legend->itemCount(); ++i)
        QVERIFY2(!traces->legend->item(i)->outerRect().intersects(data),
                 qPrintable(QStringLiteral("legend item %1 covers the data").arg(i)));
    // The time axes of the three plots stay aligned.
    QCOMPARE(traces->axisRect()->left(), plots.rasterPlot()->axisRect()->left());
}

QTEST_MAIN(TestPlotLegibility)
#include "tst_plotlegibility.moc"
