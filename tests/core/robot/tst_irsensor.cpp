// IR proximity models: a flat wall at known distances in front of the two front sensors gives
// what the documented Michel 1996 sample points predict (expected values computed here from the
// tables in docs/robot-model.md) and what the Khepera II calibration table says.
#include <QtTest>
#include <algorithm>
#include <cmath>

#include "robot/Khepera.h"

using namespace arbib;

Q_DECLARE_METATYPE(arbib::IrModel)

namespace {

// docs/robot-model.md: forward offsets in 2 mm pixels and the value of each sample point.
const int kSideForward[5] = {2, 4, 8, 13, 20};
const double kSideValue[5] = {1023, 800, 600, 400, 60};
const int kCentreForward[5] = {6, 10, 16, 22, 29};
const double kCentreValue[5] = {900, 750, 650, 160, 40};

/// Expected noise-free Michel reading for a wall perpendicular to the sensor axis, `mm` ahead.
double michelExpected(double mm) {
    double side = 0.0, centre = 0.0;
    for (int k = 0; k < 5; ++k) {
        if (2.0 * kSideForward[k] >= mm) {
            side = kSideValue[k];
            break;
        }
    }
    for (int k = 0; k < 5; ++k) {
        if (2.0 * kCentreForward[k] >= mm) {
            centre = kCentreValue[k];
            break;
        }
    }
    const double sum = 2.0 * side + centre;
    return sum < 7.0 ? 0.0 : std::min(sum, 1023.0);
}

/// An empty 1 m arena with a 0.4 m wide wall whose face is at x = 0.6, and the robot facing it
/// (+x) with its front sensors (2 and 3, 24.5 mm ahead of the centre) `mm` from the face.
KheperaSim robotFacingWall(double mm, IrModel model, bool noise) {
    World w;
    w.name = QStringLiteral("wall test");
    WorldObject wall;
    wall.kind = ObjectKind::Rect;
    wall.x = 0.625;
    wall.y = 0.5;
    wall.length = 0.05;
    wall.width = 0.4;
    w.add(wall);
    w.robotStart = {0.3, 0.5, 0.0};
    KheperaParams p;
    p.irModel = model;
    p.sensorNoise = noise;
    KheperaSim sim(w, p);
    sim.setPose({0.6 - mm / 1000.0 - 0.0245, 0.5, 0.0});
    return sim;
}

}  // namespace

class TestIrSensor : public QObject {
    Q_OBJECT
private slots:
    void michelNoiseFree_data();
    void michelNoiseFree();
    void michelFarWallReadsZero();
    void michelNoiseBounds_data();
    void michelNoiseBounds();
    void michelBorderIsSolid();
    void kheperaIITable_data();
    void kheperaIITable();
    void kheperaIINoiseBounds();
    void noiseSpreadIsTheDocumented_data();
    void noiseSpreadIsTheDocumented();
};

void TestIrSensor::michelNoiseFree_data() {
    QTest::addColumn<double>("mm");
    // Distances chosen >= 1 mm away from every sample point so the 2 mm raster cannot matter.
    for (double mm : {3.0, 5.0, 10.0, 13.0, 22.0, 30.0, 35.0, 41.0, 50.0, 61.0, 70.0}) {
        QTest::newRow(qPrintable(QStringLiteral("%1 mm").arg(mm))) << mm;
    }
}

void TestIrSensor::michelNoiseFree() {
    QFETCH(double, mm);
    const KheperaSim sim = robotFacingWall(mm, IrModel::Michel1996, false);
    QVERIFY(std::abs(sim.pose().x - (0.6 - mm / 1000.0 - 0.0245)) < 1e-12);
    Rng rng(1);
    const SensorFrame f = sim.sense(rng);
    const double expected = michelExpected(mm);
    QCOMPARE(f.ir[2], expected);
    QCOMPARE(f.ir[3], expected);
    // Hand-checked anchors of the table above.
    if (mm == 30.0)
        QCOMPARE(expected, 770.0);  // side 60 + 60, centre 650
    if (mm == 35.0)
        QCOMPARE(expected, 280.0);  // side 60 + 60, centre 160
    if (mm == 41.0)
        QCOMPARE(expected, 160.0);  // centre 160 only
    if (mm == 50.0)
        QCOMPARE(expected, 40.0);  // centre 40 only
    if (mm == 70.0)
        QCOMPARE(expected, 0.0);
    // The rear sensors see nothing.
    QCOMPARE(f.ir[6], 0.0);
    QCOMPARE(f.ir[7], 0.0);
    // No draws are made when noise is off.
    Rng fresh(1);
    QCOMPARE(rng.next(), fresh.next());
}

void TestIrSensor::michelFarWallReadsZero() {
    const KheperaSim sim = robotFacingWall(200.0, IrModel::Michel1996, false);
    Rng rng(3);
    const SensorFrame f = sim.sense(rng);
    for (int i = 0; i < kSensorCount; ++i) QCOMPARE(f.ir[i], 0.0);
}

void TestIrSensor::michelNoiseBounds_data() {
    michelNoiseFree_data();
}

void TestIrSensor::michelNoiseBounds() {
    QFETCH(double, mm);
    const KheperaSim sim = robotFacingWall(mm, IrModel::Michel1996, true);
    const double e = michelExpected(mm);
    const double sum = [&] {  // the unclipped sum
        double s = 0.0;
        for (int k = 0; k < 5; ++k) {
            if (2.0 * kSideForward[k] >= mm) {
                s += 2.0 * kSideValue[k];
                break;
            }
        }
        for (int k = 0; k < 5; ++k) {
            if (2.0 * kCentreForward[k] >= mm) {
                s += kCentreValue[k];
                break;
            }
        }
        return s;
    }();
    Rng rng(42);
    double lo = 1e9, hi = -1e9;
    for (int trial = 0; trial < 2000; ++trial) {
        const SensorFrame f = sim.sense(rng);
        for (int i : {2, 3}) {
            const double v = f.ir[i];
            lo = std::min(lo, v);
            hi = std::max(hi, v);
            if (e == 0.0) {
                QVERIFY(v >= 0.0 && v <= 6.0 && v == std::floor(v));
            } else {
                QVERIFY2(
                    v >= std::min(0.9 * sum, 1023.0) && v <= std::min(1.1 * sum, 1023.0),
                    qPrintable(QStringLiteral("%1 outside bounds for sum %2").arg(v).arg(sum)));
            }
        }
    }
    if (e == 0.0) {
        QCOMPARE(lo, 0.0);  // the whole 0..6 range occurs
        QCOMPARE(hi, 6.0);
    } else if (1.1 * sum < 1023.0) {
        QVERIFY(hi - lo > 0.15 * sum);  // the +-10 % factor is really applied
    }
}

void TestIrSensor::michelBorderIsSolid() {
    // No wall objects: the solid arena border itself is seen at 10 mm.
    World w;
    w.robotStart = {1.0 - 0.010 - 0.0245, 0.5, 0.0};
    KheperaParams p;
    p.sensorNoise = false;
    const KheperaSim sim(w, p);
    Rng rng(1);
    QCOMPARE(sim.sense(rng).ir[2], michelExpected(10.0));
    w.solidBorder = false;
    const KheperaSim open(w, p);
    QCOMPARE(open.sense(rng).ir[2], 0.0);
}

void TestIrSensor::kheperaIITable_data() {
    QTest::addColumn<double>("mm");
    QTest::addColumn<double>("expected");
    QTest::newRow("5") << 5.0 << 1023.0;
    QTest::newRow("8") << 8.0 << 1023.0;
    QTest::newRow("10") << 10.0 << 1000.0;
    QTest::newRow("15") << 15.0 << 725.0;
    QTest::newRow("20") << 20.0 << 450.0;
    QTest::newRow("30") << 30.0 << 275.0;
    QTest::newRow("40") << 40.0 << 190.0;
    QTest::newRow("50") << 50.0 << 150.0;
    QTest::newRow("60") << 60.0 << 125.0;
    QTest::newRow("70") << 70.0 << 112.5;
    QTest::newRow("80") << 80.0 << 100.0;
    QTest::newRow("100") << 100.0 << 80.0;
    QTest::newRow("125") << 125.0 << 40.0;
    QTest::newRow("150") << 150.0 << 0.0;
    QTest::newRow("300") << 300.0 << 0.0;
}

void TestIrSensor::kheperaIITable() {
    QFETCH(double, mm);
    QFETCH(double, expected);
    QVERIFY(std::abs(kheperaIIProximity(mm / 1000.0) - expected) < 1e-9);
    const KheperaSim sim = robotFacingWall(mm, IrModel::KheperaII, false);
    Rng rng(1);
    const SensorFrame f = sim.sense(rng);
    QVERIFY2(std::abs(f.ir[2] - expected) < 1e-6, qPrintable(QString::number(f.ir[2], 'g', 17)));
    QVERIFY(std::abs(f.ir[3] - expected) < 1e-6);
    QCOMPARE(f.ir[6], 0.0);
}

void TestIrSensor::kheperaIINoiseBounds() {
    const KheperaSim sim = robotFacingWall(40.0, IrModel::KheperaII, true);
    Rng rng(9);
    for (int trial = 0; trial < 1000; ++trial) {
        const double v = sim.sense(rng).ir[2];
        QVERIFY(v >= 0.9 * 190.0 - 1e-6 && v < 1.1 * 190.0 + 1e-6);
    }
}

void TestIrSensor::noiseSpreadIsTheDocumented_data() {
    QTest::addColumn<IrModel>("model");
    QTest::addColumn<double>("mm");
    QTest::addColumn<double>("expected");  // the noise-free reading of the front sensors
    QTest::newRow("michel 30 mm") << IrModel::Michel1996 << 30.0 << 770.0;
    QTest::newRow("michel 41 mm") << IrModel::Michel1996 << 41.0 << 160.0;
    QTest::newRow("khepera II 40 mm") << IrModel::KheperaII << 40.0 << 190.0;
    QTest::newRow("khepera II 15 mm") << IrModel::KheperaII << 15.0 << 725.0;
}

void TestIrSensor::noiseSpreadIsTheDocumented() {
    // docs/robot-model.md: with noise a reading S >= 7 is S x U[0.90, 1.10) (clipped at 1023,
    // not reached by these rows); without noise it is S, at every call.
    QFETCH(IrModel, model);
    QFETCH(double, mm);
    QFETCH(double, expected);
    Rng rng(17);
    const KheperaSim quiet = robotFacingWall(mm, model, false);
    const SensorFrame first = quiet.sense(rng);
    QVERIFY(std::abs(first.ir[2] - expected) < 1e-6 && std::abs(first.ir[3] - expected) < 1e-6);
    for (int trial = 0; trial < 100; ++trial) {
        const SensorFrame f = quiet.sense(rng);
        QVERIFY(f.ir[2] == first.ir[2] && f.ir[3] == first.ir[3]);  // bit for bit
    }

    const KheperaSim noisy = robotFacingWall(mm, model, true);
    const int n = 4000;
    double lo = 1e9, hi = -1e9, sum = 0.0, sumSq = 0.0;
    for (int trial = 0; trial < n / 2; ++trial) {
        const SensorFrame f = noisy.sense(rng);
        for (const double v : {f.ir[2], f.ir[3]}) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
            sum += v / expected;
            sumSq += (v / expected) * (v / expected);
        }
    }
    const double mean = sum / n, sd = std::sqrt(sumSq / n - mean * mean);
    qInfo("factor: min %.4f max %.4f mean %.4f sd %.4f", lo / expected, hi / expected, mean, sd);
    QVERIFY(lo >= 0.90 * expected - 1e-9 && hi < 1.10 * expected + 1e-9);  // within +-10 %
    QVERIFY(lo < 0.91 * expected && hi > 1.09 * expected);                 // and all of it
    QVERIFY(std::abs(mean - 1.0) < 0.01);
    const double uniformSd = 0.20 / std::sqrt(12.0);  // of U[0.9, 1.1)
    QVERIFY2(std::abs(sd - uniformSd) < 0.1 * uniformSd, qPrintable(QString::number(sd)));
}

QTEST_GUILESS_MAIN(TestIrSensor)
#include "tst_irsensor.moc"
