// The three contact models of the simulated Khepera (docs/robot-model.md, "Contacts"): a robot
// pushed head-on into a wall makes no progress; pushed obliquely it creeps under KSim's rule
// at the rate the reference table gives (ksim-fidelity.md: 1.73 and 0.78 mm per 5 mm step at
// 20 and 45 degrees), is slowed by friction below free sliding, and glides under `slide`;
// under every model it never leaves the arena nor overlaps anything by more than 0.1 mm.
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

Q_DECLARE_METATYPE(arbib::ContactModel)

namespace {

constexpr double kSpeed = 0.08;            // m/s, both wheels (Khepera speed 10)
constexpr double kStepS = 0.005 / kSpeed;  // one step covers 5 mm, KSim's step at speed 10

KheperaParams params(ContactModel model) {
    KheperaParams p;
    p.motorNoise = false;
    p.sensorNoise = false;
    p.contact = model;
    return p;
}

/// Mean progress along the east wall (mm per 5 mm step) of a robot driven straight at
/// `angleDeg` into it, over steps 20..139 (after the first contact, before the corner).
double progressAlongWall(ContactModel model, double angleDeg) {
    const World w = emptyArena();
    KheperaSim sim(w, params(model));
    const double r = sim.params().radius;
    const double theta = (90.0 - angleDeg) * M_PI / 180.0;
    sim.setPose({w.width - r - 0.002, 0.05, theta});
    Rng rng(1);
    double y20 = 0.0;
    for (int i = 0; i < 140; ++i) {
        if (i == 20)
            y20 = sim.pose().y;
        sim.move({kSpeed, kSpeed}, kStepS, rng);
    }
    return (sim.pose().y - y20) * 1000.0 / 120.0;
}

}  // namespace

class TestContactModel : public QObject {
    Q_OBJECT
private slots:
    void names();
    void headOnMakesNoProgress_data();
    void headOnMakesNoProgress();
    void ksimObliqueMatchesReference_data();
    void ksimObliqueMatchesReference();
    void frictionSlowsBelowFreeSliding_data();
    void frictionSlowsBelowFreeSliding();
    void slideGlides();
    void ksimSideHitBumpsAndSpinFrees();
    void neverLeavesNorOverlaps_data();
    void neverLeavesNorOverlaps();
};

void TestContactModel::names() {
    for (ContactModel m : {ContactModel::KSim, ContactModel::Friction, ContactModel::Slide}) {
        ContactModel back = ContactModel::Slide == m ? ContactModel::KSim : ContactModel::Slide;
        QVERIFY(contactModelFromString(toString(m), back));
        QCOMPARE(back, m);
    }
    ContactModel untouched = ContactModel::Friction;
    QVERIFY(!contactModelFromString("glide", untouched));
    QCOMPARE(untouched, ContactModel::Friction);
    QCOMPARE(KheperaParams{}.contact, ContactModel::KSim);  // the documented default
}

void TestContactModel::headOnMakesNoProgress_data() {
    QTest::addColumn<ContactModel>("model");
    QTest::newRow("ksim") << ContactModel::KSim;
    QTest::newRow("friction") << ContactModel::Friction;
    QTest::newRow("slide") << ContactModel::Slide;
}

void TestContactModel::headOnMakesNoProgress() {
    QFETCH(ContactModel, model);
    const World w = emptyArena();
    KheperaSim sim(w, params(model));
    sim.setPose({0.9, 0.4, 0.0});
    Rng rng(1);
    int bumps = 0;
    for (int i = 0; i < 200; ++i) bumps += sim.move({kSpeed, kSpeed}, kStepS, rng) > 0 ? 1 : 0;
    QVERIFY(bumps > 150);
    QCOMPARE(sim.pose().y, 0.4);
    QCOMPARE(sim.pose().theta, 0.0);
    QVERIFY(gap(w, sim.pose(), sim.params().radius) >= -1e-4);
    QVERIFY(gap(w, sim.pose(), sim.params().radius) < 0.0051);  // it did reach the wall
}

void TestContactModel::ksimObliqueMatchesReference_data() {
    QTest::addColumn<double>("angle");
    QTest::addColumn<double>("reference");  // mm per 5 mm step, ksim-fidelity.md
    QTest::newRow("20 deg") << 20.0 << 1.73;
    QTest::newRow("45 deg") << 45.0 << 0.78;
    // 80 deg: the hit lies 10 deg off the heading, inside the front octant (+-22.5 deg): the
    // step is cancelled, as KSim does on the walls where its octant test calls it a front hit
    // (the reference's 0.15 is its side-hit figure).
    QTest::newRow("80 deg") << 80.0 << 0.0;
}

void TestContactModel::ksimObliqueMatchesReference() {
    QFETCH(double, angle);
    QFETCH(double, reference);
    const double progress = progressAlongWall(ContactModel::KSim, angle);
    const QString text = QStringLiteral("%1 mm/step, reference %2").arg(progress).arg(reference);
    qInfo("ksim at %g deg: %s", angle, qPrintable(text));
    if (reference == 0.0)
        QVERIFY2(progress == 0.0, qPrintable(text));
    else
        QVERIFY2(std::abs(progress - reference) <= 0.25 * reference, qPrintable(text));
}

void TestContactModel::frictionSlowsBelowFreeSliding_data() {
    QTest::addColumn<double>("angle");
    QTest::newRow("20 deg") << 20.0;
    QTest::newRow("45 deg") << 45.0;
    QTest::newRow("80 deg") << 80.0;
}

void TestContactModel::frictionSlowsBelowFreeSliding() {
    QFETCH(double, angle);
    const double free = progressAlongWall(ContactModel::Slide, angle);
    const double friction = progressAlongWall(ContactModel::Friction, angle);
    const double mu = KheperaParams{}.frictionCoefficient;
    const double a = angle * M_PI / 180.0;
    // Coulomb: 5 mm (cos a - mu sin a) when positive, else stuck.
    const double expected = std::max(0.0, 5.0 * (std::cos(a) - mu * std::sin(a)));
    const QString text = QStringLiteral("friction %1, free %2, Coulomb %3 mm/step")
                             .arg(friction)
                             .arg(free)
                             .arg(expected);
    qInfo("at %g deg: %s", angle, qPrintable(text));
    QVERIFY2(friction < free, qPrintable(text));
    QVERIFY2(std::abs(friction - expected) < 0.05, qPrintable(text));
}

void TestContactModel::slideGlides() {
    for (double angle : {20.0, 45.0, 80.0}) {
        const double expected = 5.0 * std::cos(angle * M_PI / 180.0);
        QVERIFY2(std::abs(progressAlongWall(ContactModel::Slide, angle) - expected) < 0.05,
                 qPrintable(QString::number(angle)));
    }
}

void TestContactModel::ksimSideHitBumpsAndSpinFrees() {
    const World w = emptyArena();
    KheperaSim sim(w, params(ContactModel::KSim));
    const double r = sim.params().radius;
    // Beside the east wall, 0.5 mm off it, heading 30 deg into it: a side hit.
    sim.setPose({w.width - r - 0.0005, 0.5, (90.0 - 30.0) * M_PI / 180.0});
    Rng rng(1);
    QCOMPARE(sim.move({kSpeed, kSpeed}, kStepS, rng), 1);
    QVERIFY(sim.bumped());
    QCOMPARE(sim.contactCount(), 0);  // pushed 1 mm off: bumped, not touching
    QVERIFY(std::abs(gap(w, sim.pose(), r) - 0.0015) < 1e-9);
    QCOMPARE(sim.pose().y, 0.5);  // no slide on the bump itself
    // Head-on against the wall, a pure spin is free (a disc turning overlaps nothing).
    sim.setPose({w.width - r - 0.0001, 0.5, 0.0});
    QVERIFY(sim.move({kSpeed, kSpeed}, kStepS, rng) > 0);
    QCOMPARE(sim.pose().theta, 0.0);  // front hit: heading restored too
    QCOMPARE(sim.move({-kSpeed, kSpeed}, kStepS, rng), 0);
    QVERIFY(!sim.bumped());
    QVERIFY(sim.pose().theta > 0.1);
}

void TestContactModel::neverLeavesNorOverlaps_data() {
    QTest::addColumn<ContactModel>("model");
    QTest::addColumn<QString>("world");
    for (const char* world : {"arena", "lamps"}) {
        QTest::addRow("ksim %s", world) << ContactModel::KSim << QString::fromLatin1(world);
        QTest::addRow("friction %s", world) << ContactModel::Friction << QString::fromLatin1(world);
        QTest::addRow("slide %s", world) << ContactModel::Slide << QString::fromLatin1(world);
    }
}

void TestContactModel::neverLeavesNorOverlaps() {
    QFETCH(ContactModel, model);
    QFETCH(QString, world);
    const World w = builtinWorld(world);
    KheperaParams p = params(model);
    p.motorNoise = true;
    KheperaSim sim(w, p);
    Rng rng(11);
    int bumps = 0;
    // Random wheel commands held for a second each: walls, corners, bricks and lamps get hit
    // from every angle.
    WheelSpeeds cmd;
    for (int i = 0; i < 20000; ++i) {
        if (i % 33 == 0)
            cmd = {rng.uniform(-0.02, 0.08), rng.uniform(-0.02, 0.08)};
        bumps += sim.move(cmd, 0.03, rng) > 0 ? 1 : 0;
        const Pose& q = sim.pose();
        QVERIFY(q.x > 0.0 && q.x < w.width && q.y > 0.0 && q.y < w.height);
        const double g = gap(w, q, p.radius);
        QVERIFY2(g >= -1e-4, qPrintable(QStringLiteral("step %1: overlap %2 m").arg(i).arg(-g)));
    }
    QVERIFY(bumps > 100);
}

QTEST_GUILESS_MAIN(TestContactModel)
#include "tst_contactmodel.moc"
