// Michel 1996 ambient light: a lit lamp at a known distance and bearing from the front-left
// sensor (2) lowers its reading by cos(1.5 a) * (250 - dist) / 250 * 450 from 500; out of range,
// off or (with occlusion) hidden lamps leave 500.
#include <QtTest>
#include <algorithm>
#include <cmath>

#include "robot/Khepera.h"

using namespace arbib;

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kRobotX = 0.4, kRobotY = 0.5;

/// Sensor 2's position in the world for the robot at (kRobotX, kRobotY) facing +x.
double sensorX() {
    return kRobotX + sensorPose(2).x;
}
double sensorY() {
    return kRobotY + sensorPose(2).y;
}

World lampWorld(double distMm, double bearingDeg, bool on) {
    World w;
    WorldObject lamp;
    lamp.kind = ObjectKind::Lamp;
    lamp.x = sensorX() + distMm / 1000.0 * std::cos(bearingDeg * kDeg);
    lamp.y = sensorY() + distMm / 1000.0 * std::sin(bearingDeg * kDeg);
    lamp.length = 0.034;
    lamp.width = 0.034;
    lamp.lampOn = on;
    w.add(lamp);
    w.robotStart = {kRobotX, kRobotY, 0.0};
    return w;
}

KheperaParams quiet(bool occlusion = true) {
    KheperaParams p;
    p.sensorNoise = false;
    p.lightOcclusion = occlusion;
    return p;
}

double expectedLight(double distMm, double bearingDeg) {
    if (distMm >= 250.0 || std::abs(bearingDeg) > 60.0)
        return 500.0;
    const double d = (250.0 - distMm) / 250.0;
    return std::max(50.0, 500.0 - std::cos(1.5 * bearingDeg * kDeg) * d * 450.0);
}

}  // namespace

class TestLightSensor : public QObject {
    Q_OBJECT
private slots:
    void lampAtDistanceAndBearing_data();
    void lampAtDistanceAndBearing();
    void lampOffReadsDark();
    void occludedLamp_data();
    void occludedLamp();
    void noiseBounds();
    void lampsCombineAndFloor();
};

void TestLightSensor::lampAtDistanceAndBearing_data() {
    QTest::addColumn<double>("distMm");
    QTest::addColumn<double>("bearingDeg");
    QTest::newRow("60 mm ahead") << 60.0 << 0.0;
    QTest::newRow("100 mm at +30") << 100.0 << 30.0;
    QTest::newRow("150 mm at -45") << 150.0 << -45.0;
    QTest::newRow("200 mm at +59") << 200.0 << 59.0;
    QTest::newRow("249 mm ahead") << 249.0 << 0.0;
    QTest::newRow("100 mm at +70 (outside cone)") << 100.0 << 70.0;
    QTest::newRow("260 mm ahead (out of range)") << 260.0 << 0.0;
    QTest::newRow("400 mm ahead") << 400.0 << 0.0;
}

void TestLightSensor::lampAtDistanceAndBearing() {
    QFETCH(double, distMm);
    QFETCH(double, bearingDeg);
    const KheperaSim sim(lampWorld(distMm, bearingDeg, true), quiet());
    QCOMPARE(sim.pose().x, kRobotX);  // the lamp does not touch the robot
    Rng rng(1);
    const SensorFrame f = sim.sense(rng);
    const double expected = expectedLight(distMm, bearingDeg);
    QVERIFY2(std::abs(f.light[2] - expected) < 1e-9,
             qPrintable(QStringLiteral("%1 vs %2").arg(f.light[2]).arg(expected)));
    if (distMm == 60.0)
        QVERIFY(std::abs(expected - (500.0 - 0.76 * 450.0)) < 1e-9);
    // The rear sensors face away from the lamp.
    QCOMPARE(f.light[6], 500.0);
    QCOMPARE(f.light[7], 500.0);
}

void TestLightSensor::lampOffReadsDark() {
    const KheperaSim sim(lampWorld(60.0, 0.0, false), quiet());
    Rng rng(1);
    const SensorFrame f = sim.sense(rng);
    for (int i = 0; i < kSensorCount; ++i) QCOMPARE(f.light[i], 500.0);
}

void TestLightSensor::occludedLamp_data() {
    QTest::addColumn<bool>("occlusion");
    QTest::newRow("occlusion on") << true;
    QTest::newRow("occlusion off") << false;
}

void TestLightSensor::occludedLamp() {
    QFETCH(bool, occlusion);
    World w = lampWorld(150.0, 0.0, true);
    WorldObject brick;  // across the line of sight, halfway
    brick.kind = ObjectKind::Brick;
    brick.x = sensorX() + 0.075;
    brick.y = sensorY();
    brick.angle = M_PI / 2;
    brick.length = 0.05;
    brick.width = 0.02;
    w.add(brick);
    const KheperaSim sim(w, quiet(occlusion));
    Rng rng(1);
    const double v = sim.sense(rng).light[2];
    QCOMPARE(v, occlusion ? 500.0 : expectedLight(150.0, 0.0));
}

void TestLightSensor::noiseBounds() {
    KheperaParams p;
    p.sensorNoise = true;
    const KheperaSim sim(lampWorld(100.0, 20.0, true), p);
    const double e = expectedLight(100.0, 20.0);
    Rng rng(5);
    double lo = 1e9, hi = 0.0;
    for (int i = 0; i < 2000; ++i) {
        const SensorFrame f = sim.sense(rng);
        QVERIFY(f.light[2] >= 0.95 * e - 1e-9 && f.light[2] < 1.05 * e + 1e-9);
        QVERIFY(f.light[6] >= 0.95 * 500.0 && f.light[6] < 1.05 * 500.0);
        lo = std::min(lo, f.light[2]);
        hi = std::max(hi, f.light[2]);
    }
    QVERIFY(hi - lo > 0.08 * e);
}

void TestLightSensor::lampsCombineAndFloor() {
    // Two lamps side by side ahead: contributions add, and the floor of 50 holds.
    World w = lampWorld(60.0, 0.0, true);
    WorldObject second = w.objects.front();
    second.id = 0;
    second.y += 0.035;
    w.add(second);
    const KheperaSim sim(w, quiet(false));
    Rng rng(1);
    const double v = sim.sense(rng).light[2];
    const double dist2 = std::hypot(0.060, 0.035) * 1000.0;
    const double bearing2 = std::atan2(0.035, 0.060) / kDeg;
    const double d1 = 500.0 - expectedLight(60.0, 0.0);
    const double d2 = 500.0 - expectedLight(dist2, bearing2);
    QVERIFY(std::abs(v - std::max(50.0, 500.0 - d1 - d2)) < 1e-9);
    QCOMPARE(v, 50.0);
}

QTEST_GUILESS_MAIN(TestLightSensor)
#include "tst_lightsensor.moc"
