// Non-solid objects (markers, e.g. the object list of a Michel .world file): the robot drives
// through them and its IR sensors do not see them, they shadow no lamp, and a non-solid lit lamp
// still gives light, unshadowed by the solid pixels that draw it (within its footprint's
// circumscribed circle) but shadowed by a solid obstacle between it and the sensor.
#include <QtTest>
#include <algorithm>
#include <cmath>

#include "robot/Khepera.h"

using namespace arbib;

namespace {

constexpr double kRobotX = 0.4, kRobotY = 0.5;

KheperaParams quiet(IrModel ir = IrModel::Michel1996) {
    KheperaParams p;
    p.sensorNoise = false;
    p.motorNoise = false;
    // Frictionless push-out, so that a robot pressing into a wall ends touching it exactly:
    // these tests are about what is solid, not about the contact model.
    p.contact = ContactModel::Slide;
    p.lightOcclusion = true;
    p.irModel = ir;
    return p;
}

/// An empty 1 m arena with the robot at (kRobotX, kRobotY) facing +x.
World openWorld() {
    World w;
    w.robotStart = {kRobotX, kRobotY, 0.0};
    return w;
}

WorldObject rect(double x, double y, double length, double width, bool solid) {
    WorldObject o;
    o.kind = ObjectKind::Rect;
    o.x = x;
    o.y = y;
    o.length = length;
    o.width = width;
    o.solid = solid;
    return o;
}

/// Sensor 2 (front left, axis +x) of the robot at its start pose.
double sensorX() {
    return kRobotX + sensorPose(2).x;
}
double sensorY() {
    return kRobotY + sensorPose(2).y;
}

}  // namespace

class TestNonSolid : public QObject {
    Q_OBJECT
private slots:
    void robotDrivesThroughMarkers_data();
    void robotDrivesThroughMarkers();
    void irIgnoresMarkers_data();
    void irIgnoresMarkers();
    void lampLight_data();
    void lampLight();
};

void TestNonSolid::robotDrivesThroughMarkers_data() {
    QTest::addColumn<bool>("solid");
    QTest::newRow("solid wall") << true;
    QTest::newRow("marker wall") << false;
}

void TestNonSolid::robotDrivesThroughMarkers() {
    // A 4 mm wall across the path at x = 0.6 m; 5 s at 0.08 m/s would reach x = 0.8 m.
    QFETCH(bool, solid);
    World w = openWorld();
    w.add(rect(0.6, 0.5, 0.004, 0.4, solid));
    KheperaSim sim(w, quiet());
    const double radius = sim.params().radius;
    QVERIFY(std::abs(sim.clearance() - (solid ? 0.198 - radius : kRobotX - radius)) < 1e-9);
    Rng rng(3);
    int touching = 0;
    for (int i = 0; i < 100; ++i) touching += sim.move({0.08, 0.08}, 0.05, rng) > 0;
    if (solid) {
        QVERIFY(std::abs(sim.pose().x - (0.598 - radius)) < 1e-4);
        QVERIFY(touching > 0);
    } else {
        QVERIFY(std::abs(sim.pose().x - 0.8) < 1e-9);
        QCOMPARE(touching, 0);
        // Placed on the marker, the robot stays where it was put.
        sim.setPose({0.6, 0.5, 1.0});
        QCOMPARE(sim.pose().x, 0.6);
        QCOMPARE(sim.pose().y, 0.5);
        QCOMPARE(sim.contactCount(), 0);
    }
}

void TestNonSolid::irIgnoresMarkers_data() {
    QTest::addColumn<bool>("michel");  // the IR model: Michel 1996, else Khepera II
    QTest::addColumn<bool>("solid");
    QTest::newRow("Michel, solid") << true << true;
    QTest::newRow("Michel, marker") << true << false;
    QTest::newRow("Khepera II, solid") << false << true;
    QTest::newRow("Khepera II, marker") << false << false;
}

void TestNonSolid::irIgnoresMarkers() {
    // A wall 20 mm ahead of the front sensors: seen when solid, invisible as a marker.
    QFETCH(bool, michel);
    QFETCH(bool, solid);
    World w = openWorld();
    w.add(rect(sensorX() + 0.020, kRobotY, 0.004, 0.2, solid));
    const KheperaSim sim(w, quiet(michel ? IrModel::Michel1996 : IrModel::KheperaII));
    Rng rng(1);
    const SensorFrame f = sim.sense(rng);
    const double front = std::max(f.ir[2], f.ir[3]);
    if (solid)
        QVERIFY2(front > 400.0, qPrintable(QString::number(front)));
    else
        QCOMPARE(front, 0.0);
}

void TestNonSolid::lampLight_data() {
    // A lamp 100 mm straight ahead of sensor 2 (500 - (150 / 250) 450 = 230 when it shines).
    QTest::addColumn<bool>("lampSolid");
    QTest::addColumn<bool>("lampOn");
    QTest::addColumn<bool>("ownPixels");  // a solid 34 x 2 mm cross drawn on the lamp
    QTest::addColumn<int>("between");     // halfway: 0 nothing, 1 a marker brick, 2 a brick
    QTest::addColumn<double>("expected");
    QTest::newRow("solid lamp") << true << true << false << 0 << 230.0;
    QTest::newRow("marker lamp") << false << true << false << 0 << 230.0;
    QTest::newRow("marker lamp, off") << false << false << false << 0 << 500.0;
    QTest::newRow("marker lamp on its pixels") << false << true << true << 0 << 230.0;
    QTest::newRow("solid lamp on pixels") << true << true << true << 0 << 500.0;
    QTest::newRow("marker lamp, marker between") << false << true << false << 1 << 230.0;
    QTest::newRow("solid lamp, marker between") << true << true << false << 1 << 230.0;
    QTest::newRow("marker lamp, brick between") << false << true << false << 2 << 500.0;
}

void TestNonSolid::lampLight() {
    QFETCH(bool, lampSolid);
    QFETCH(bool, lampOn);
    QFETCH(bool, ownPixels);
    QFETCH(int, between);
    QFETCH(double, expected);
    World w = openWorld();
    const double lx = sensorX() + 0.100, ly = sensorY();
    WorldObject lamp;
    lamp.kind = ObjectKind::Lamp;
    lamp.x = lx;
    lamp.y = ly;
    lamp.length = 0.034;
    lamp.width = 0.034;
    lamp.lampOn = lampOn;
    lamp.solid = lampSolid;
    w.add(lamp);
    if (ownPixels) {
        w.add(rect(lx, ly, 0.034, 0.002, true));
        w.add(rect(lx, ly, 0.002, 0.034, true));
    }
    if (between > 0) {
        WorldObject brick = rect(sensorX() + 0.050, sensorY(), 0.02, 0.05, between == 2);
        brick.kind = ObjectKind::Brick;
        w.add(brick);
    }
    const KheperaSim sim(w, quiet());
    Rng rng(1);
    const double v = sim.sense(rng).light[2];
    QVERIFY2(std::abs(v - expected) < 1e-9, qPrintable(QString::number(v)));
}

QTEST_GUILESS_MAIN(TestNonSolid)
#include "tst_nonsolid.moc"
