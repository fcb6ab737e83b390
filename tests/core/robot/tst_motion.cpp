// Differential-drive motion and contacts: exact kinematics without noise, no penetration of
// obstacles or escape from the arena however hard the robot is driven into a wall, contact
// counting, and identical trajectories for identical seeds.
#include <QtTest>
#include <algorithm>
#include <cmath>

#include "RobotTestSupport.h"
#include "robot/Khepera.h"
#include "world/BuiltinWorlds.h"
#include "world/RectGeometry.h"

using namespace arbib;
using arbib::test::emptyArena;
using arbib::test::gap;

namespace {

/// Noise off, and the frictionless `slide` contacts whose push-out these tests describe (the
/// other contact models are tst_contactmodel's).
KheperaParams noiseFree() {
    KheperaParams p;
    p.motorNoise = false;
    p.sensorNoise = false;
    p.contact = ContactModel::Slide;
    return p;
}

double wrap(double a) {
    return std::remainder(a, 2.0 * M_PI);
}

}  // namespace

class TestMotion : public QObject {
    Q_OBJECT
private slots:
    void straightLine_data();
    void straightLine();
    void spinInPlace();
    void arcIsExact();
    void motorNoiseBounds();
    void drivenIntoWall_data();
    void drivenIntoWall();
    void setPosePushesOut();
    void sameSeedSameTrajectory();
};

void TestMotion::straightLine_data() {
    QTest::addColumn<double>("theta");
    QTest::addColumn<double>("speed");
    QTest::newRow("east") << 0.0 << 0.05;
    QTest::newRow("north-east") << 0.7 << 0.08;
    QTest::newRow("backwards west") << 0.0 << -0.04;
    QTest::newRow("south") << -M_PI / 2 << 0.02;
}

void TestMotion::straightLine() {
    QFETCH(double, theta);
    QFETCH(double, speed);
    World w = emptyArena();
    w.robotStart = {0.5 - 0.15 * std::cos(theta) * (speed > 0 ? 1 : -1),
                    0.5 - 0.15 * std::sin(theta) * (speed > 0 ? 1 : -1), theta};
    KheperaSim sim(w, noiseFree());
    const Pose start = sim.pose();
    Rng rng(1);
    const double dt = 0.03;
    const int steps = 200;
    for (int i = 0; i < steps; ++i) QCOMPARE(sim.move({speed, speed}, dt, rng), 0);
    const double dist = speed * dt * steps;
    const double ex = start.x + dist * std::cos(theta), ey = start.y + dist * std::sin(theta);
    const double err = std::hypot(sim.pose().x - ex, sim.pose().y - ey);
    QVERIFY2(err <= 1e-9 * std::abs(dist), qPrintable(QString::number(err, 'g', 6)));
    QCOMPARE(sim.pose().theta, wrap(theta));
}

void TestMotion::spinInPlace() {
    KheperaSim sim(emptyArena(), noiseFree());
    Rng rng(1);
    const double v = 0.05, dt = 0.03;
    const int steps = 300;
    for (int i = 0; i < steps; ++i) sim.move({-v, v}, dt, rng);
    QCOMPARE(sim.pose().x, 0.5);
    QCOMPARE(sim.pose().y, 0.5);
    const double omega = 2.0 * v / sim.params().wheelBase;
    QVERIFY(std::abs(wrap(sim.pose().theta - omega * dt * steps)) < 1e-9);
}

void TestMotion::arcIsExact() {
    // One long move and many short ones follow the same circle: integration is exact.
    World w = emptyArena();
    w.robotStart = {0.5, 0.3, 0.0};
    KheperaSim once(w, noiseFree());
    KheperaSim many(w, noiseFree());
    Rng rng(1);
    const WheelSpeeds cmd{0.03, 0.05};
    once.move(cmd, 1.5, rng);
    for (int i = 0; i < 150; ++i) many.move(cmd, 0.01, rng);
    QVERIFY(std::abs(once.pose().x - many.pose().x) < 1e-12);
    QVERIFY(std::abs(once.pose().y - many.pose().y) < 1e-12);
    QVERIFY(std::abs(wrap(once.pose().theta - many.pose().theta)) < 1e-12);
    // And the circle is the right one: radius R = v / w about (x, y + R).
    const double v = 0.04, om = 0.02 / once.params().wheelBase, R = v / om;
    const double th = om * 1.5;
    QVERIFY(std::abs(once.pose().x - (0.5 + R * std::sin(th))) < 1e-12);
    QVERIFY(std::abs(once.pose().y - (0.3 + R - R * std::cos(th))) < 1e-12);
}

void TestMotion::motorNoiseBounds() {
    KheperaParams p = noiseFree();
    p.motorNoise = true;
    Rng rng(11);
    double lo = 1e9, hi = 0.0;
    for (int i = 0; i < 500; ++i) {
        KheperaSim sim(emptyArena(), p);
        sim.move({0.05, 0.05}, 1.0, rng);
        const double d = sim.pose().x - 0.5;
        QVERIFY(d >= 0.9 * 0.05 - 1e-12 && d < 1.1 * 0.05 + 1e-12);
        lo = std::min(lo, d);
        hi = std::max(hi, d);
    }
    QVERIFY(hi - lo > 0.15 * 0.05);
}

void TestMotion::drivenIntoWall_data() {
    QTest::addColumn<QString>("world");
    QTest::addColumn<double>("x");
    QTest::addColumn<double>("y");
    QTest::addColumn<double>("theta");
    QTest::addColumn<bool>("noise");
    QTest::addColumn<int>("minContacts");
    QTest::newRow("head-on right wall") << "arena" << 0.5 << 0.15 << 0.0 << false << 1;
    QTest::newRow("oblique, slides along") << "arena" << 0.5 << 0.15 << 0.4 << true << 1;
    QTest::newRow("into the corner") << "arena" << 0.8 << 0.2 << -M_PI / 4 << false << 2;
    QTest::newRow("into a brick") << "arena" << 0.30 << 0.20 << M_PI / 2 << false << 1;
    QTest::newRow("border only") << "" << 0.5 << 0.5 << 2.0 << true << 1;
    QTest::newRow("lamp cluster") << "lamps" << 0.40 << 0.60 << 2.3 << true << 1;
}

void TestMotion::drivenIntoWall() {
    QFETCH(QString, world);
    QFETCH(double, x);
    QFETCH(double, y);
    QFETCH(double, theta);
    QFETCH(bool, noise);
    QFETCH(int, minContacts);
    const World w = world.isEmpty() ? emptyArena() : builtinWorld(world);
    KheperaParams p = noiseFree();
    p.motorNoise = noise;
    KheperaSim sim(w, p);
    sim.setPose({x, y, theta});
    QVERIFY(gap(w, sim.pose(), p.radius) > 0.0);
    Rng rng(7);
    const double dt = 0.03;
    int touchingSteps = 0, lastContacts = 0;
    for (int i = 0; i < static_cast<int>(10.0 / dt); ++i) {
        lastContacts = sim.move({0.08, 0.08}, dt, rng);
        const double g = gap(w, sim.pose(), p.radius);
        QVERIFY2(g >= -1e-4,
                 qPrintable(QStringLiteral("step %1: penetration %2 m").arg(i).arg(-g)));
        QCOMPARE(lastContacts, sim.contactCount());
        if (lastContacts > 0) {
            ++touchingSteps;
            QVERIFY(g < 1e-4);  // counted contacts are real
        }
    }
    QVERIFY(touchingSteps > 0);
    QVERIFY2(lastContacts >= minContacts, qPrintable(QString::number(lastContacts)));
}

void TestMotion::setPosePushesOut() {
    const World w = builtinWorld(QStringLiteral("arena"));
    KheperaSim sim(w, noiseFree());
    const WorldObject& brick = w.objects[4];
    sim.setPose({brick.x + 0.001, brick.y + 0.002, 1.0});
    QVERIFY(gap(w, sim.pose(), 0.0275) >= -1e-4);
    QVERIFY(std::hypot(sim.pose().x - brick.x, sim.pose().y - brick.y) < 0.1);
    sim.setPose({-1.0, 2.0, 0.0});  // outside the arena: brought back in
    QVERIFY(gap(w, sim.pose(), 0.0275) >= -1e-4);
    // The start pose of each built-in world is free and kept as given.
    for (const QString& n : builtinWorldNames()) {
        const World bw = builtinWorld(n);
        const KheperaSim s(bw);
        QCOMPARE(s.pose().x, bw.robotStart.x);
        QCOMPARE(s.pose().y, bw.robotStart.y);
        QCOMPARE(s.contactCount(), 0);
    }
}

void TestMotion::sameSeedSameTrajectory() {
    const World w = builtinWorld(QStringLiteral("lamps"));
    auto run = [&w](std::uint64_t seed) {
        KheperaSim sim(w);  // all noise on
        Rng rng(seed);
        std::vector<double> trace;
        for (int i = 0; i < 2000; ++i) {
            const SensorFrame f = sim.sense(rng);
            // A crude Braitenberg controller so the path depends on the sensors.
            const double l = 0.06 - 0.00004 * (f.ir[4] + f.ir[5]) + 0.00002 * f.ir[0];
            const double r = 0.06 - 0.00004 * (f.ir[0] + f.ir[1]) + 0.00002 * f.ir[5];
            sim.move({l, r}, 0.03, rng);
            trace.push_back(sim.pose().x);
            trace.push_back(sim.pose().y);
            trace.push_back(sim.pose().theta);
            trace.push_back(f.ir[2] + f.light[2]);
        }
        return trace;
    };
    const std::vector<double> a = run(123), b = run(123), c = run(124);
    QVERIFY(a == b);
    QVERIFY(a != c);
}

QTEST_GUILESS_MAIN(TestMotion)
#include "tst_motion.moc"
