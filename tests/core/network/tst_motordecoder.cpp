// MotorDecoder: activity traces and the wheel commands derived from them.
#include <QtTest>
#include <cmath>

#include "network/MotorDecoder.h"

using namespace arbib;

namespace {
constexpr std::size_t kLF = std::size_t(MotorRole::LeftForward);
constexpr std::size_t kLR = std::size_t(MotorRole::LeftReverse);
constexpr std::size_t kRF = std::size_t(MotorRole::RightForward);
constexpr std::size_t kRR = std::size_t(MotorRole::RightReverse);
}  // namespace

class TestMotorDecoder : public QObject {
    Q_OBJECT

private slots:
    void startsAtRest();
    void constantFiringDrivesTraceToOne();
    void traceFollowsExponentialStep();
    void traceDecaysWithoutSpikes();
    void forwardMinusReverse_data();
    void forwardMinusReverse();
    void resetClearsTraces();
};

void TestMotorDecoder::startsAtRest() {
    const MotorDecoder d(MotorParams{}, 10.0);
    QCOMPARE(d.leftCommand(), 0.0);
    QCOMPARE(d.rightCommand(), 0.0);
}

void TestMotorDecoder::constantFiringDrivesTraceToOne() {
    MotorDecoder d(MotorParams{}, 10.0);
    for (int n = 0; n < 500; ++n) d.update({1, 0, 1, 0});
    QVERIFY(std::abs(d.traces()[kLF] - 1.0) < 1e-12);
    QVERIFY(std::abs(d.traces()[kRF] - 1.0) < 1e-12);
    QCOMPARE(d.traces()[kLR], 0.0);
    QVERIFY(std::abs(d.leftCommand() - 1.0) < 1e-12);
    QVERIFY(std::abs(d.rightCommand() - 1.0) < 1e-12);
}

void TestMotorDecoder::traceFollowsExponentialStep() {
    // a_n = 1 - exp(-n h / tau) for a neuron firing at every step from rest.
    MotorParams p;
    p.tauMs = 50.0;
    MotorDecoder d(p, 10.0);
    for (int n = 1; n <= 20; ++n) {
        d.update({0, 0, 0, 1});
        QVERIFY(std::abs(d.traces()[kRR] - (1.0 - std::exp(-n * 10.0 / 50.0))) < 1e-12);
    }
    QVERIFY(d.rightCommand() < 0.0);
}

void TestMotorDecoder::traceDecaysWithoutSpikes() {
    MotorDecoder d(MotorParams{}, 10.0);
    d.update({1, 0, 0, 0});
    const double first = d.traces()[kLF];
    QCOMPARE(first, 1.0 - std::exp(-0.1));
    d.update({0, 0, 0, 0});
    QCOMPARE(d.traces()[kLF], first * std::exp(-0.1));
}

void TestMotorDecoder::forwardMinusReverse_data() {
    QTest::addColumn<double>("gain");
    QTest::addColumn<int>("forwardEvery");  // a neuron firing every k-th step, 0 = silent
    QTest::addColumn<int>("reverseEvery");
    QTest::addColumn<double>("expectedLeft");
    QTest::newRow("forward only") << 1.0 << 1 << 0 << 1.0;
    QTest::newRow("reverse only") << 1.0 << 0 << 1 << -1.0;
    QTest::newRow("balanced") << 1.0 << 1 << 1 << 0.0;
    QTest::newRow("half rate") << 1.0 << 2 << 0 << 0.5;
    QTest::newRow("gain 0.5 halves") << 0.5 << 1 << 0 << 0.5;
    QTest::newRow("gain 4 clamps at +1") << 4.0 << 2 << 0 << 1.0;
    QTest::newRow("gain 4 clamps at -1") << 4.0 << 0 << 2 << -1.0;
    QTest::newRow("gain 1.5, forward minus half reverse") << 1.5 << 1 << 2 << 0.75;
}

void TestMotorDecoder::forwardMinusReverse() {
    QFETCH(double, gain);
    QFETCH(int, forwardEvery);
    QFETCH(int, reverseEvery);
    QFETCH(double, expectedLeft);
    MotorParams p;
    p.gain = gain;
    p.tauMs = 2000.0;  // long trace: a neuron firing every k-th step averages to 1/k
    MotorDecoder d(p, 10.0);
    double sum = 0.0;
    const int steps = 20000;
    for (int n = 1; n <= steps; ++n) {
        const int f = forwardEvery > 0 && n % forwardEvery == 0 ? 1 : 0;
        const int r = reverseEvery > 0 && n % reverseEvery == 0 ? 1 : 0;
        d.update({f, r, 0, 0});
        if (n > steps / 2)
            sum += d.leftCommand();
        QVERIFY(d.leftCommand() >= -1.0 && d.leftCommand() <= 1.0);
    }
    QVERIFY2(std::abs(sum / (steps / 2) - expectedLeft) < 1e-2,
             qPrintable(QString::number(sum / (steps / 2))));
    QCOMPARE(d.rightCommand(), 0.0);
}

void TestMotorDecoder::resetClearsTraces() {
    MotorDecoder d(MotorParams{}, 10.0);
    d.update({1, 1, 1, 1});
    d.reset();
    QCOMPARE(d.traces(), (std::array<double, 4>{0.0, 0.0, 0.0, 0.0}));
}

QTEST_GUILESS_MAIN(TestMotorDecoder)
#include "tst_motordecoder.moc"
