// The example networks do what the paper says of them, in the built-in worlds, from the worlds'
// default start pose, over the paper's 10019-step run and for several noise seeds.
#include <QtTest>

#include "network/NetworkJson.h"
#include "sim/Behaviour.h"
#include "sim/Simulation.h"
#include "world/BuiltinWorlds.h"

using namespace arbib;

namespace {
BehaviourReport runExample(const QString& file, const QString& worldName, std::uint64_t seed) {
    const Network net =
        readNetworkFile(QStringLiteral(ARBIB_SOURCE_DIR "/examples/networks/") + file);
    const World world = builtinWorld(worldName);
    SimulationParams p;
    p.seed = seed;
    Simulation sim(world, net, p);
    std::vector<StepRecord> rows;
    rows.reserve(10019);
    for (int i = 0; i < 10019; ++i) {
        sim.step();
        rows.push_back(sim.lastRecord());
    }
    return classifyBehaviour(rows, world);
}
}  // namespace

class TestExamples : public QObject {
    Q_OBJECT
private slots:
    void figure2WallFollowsInArena_data() {
        QTest::addColumn<int>("seed");
        for (int s : {1, 2, 3, 4, 5})
            QTest::newRow(qPrintable(QStringLiteral("seed %1").arg(s))) << s;
    }
    void figure2WallFollowsInArena() {
        QFETCH(int, seed);
        const BehaviourReport r =
            runExample(QStringLiteral("figure2.json"), QStringLiteral("arena"),
                       static_cast<std::uint64_t>(seed));
        QVERIFY2(r.behaviour == Behaviour::WallFollowing,
                 qPrintable(toString(r.behaviour) + QStringLiteral(": ") + r.reason));
        // It goes round the arena, not along one wall: most of the border's cells are visited.
        QVERIFY2(r.measures.coverage >= 0.30, qPrintable(QString::number(r.measures.coverage)));
        QVERIFY(r.measures.alongWallM > 5.0);
        // And off the wall, as a real Khepera must (KSim contacts, the default): in contact in
        // at most 2 % of the steps (the earlier reconstruction: 44 %).
        QVERIFY2(r.measures.collisionFraction <= 0.02,
                 qPrintable(QString::number(r.measures.collisionFraction)));
    }
    void figure6FollowsTheWallThenHeadsForTheLamps_data() {
        QTest::addColumn<int>("seed");
        for (int s : {1, 2, 3, 4, 5})
            QTest::newRow(qPrintable(QStringLiteral("seed %1").arg(s))) << s;
    }
    void figure6FollowsTheWallThenHeadsForTheLamps() {
        QFETCH(int, seed);
        const BehaviourReport r =
            runExample(QStringLiteral("figure6.json"), QStringLiteral("lamps"),
                       static_cast<std::uint64_t>(seed));
        QVERIFY2(r.behaviour == Behaviour::Phototaxis,
                 qPrintable(toString(r.behaviour) + QStringLiteral(": ") + r.reason));
        QVERIFY2(r.measures.alongWallM > 1.0, qPrintable(QString::number(r.measures.alongWallM)));
        QVERIFY(r.measures.startLampDistanceM > 0.5);
    }
    void figure6WithoutLightDoesNotFindTheLamps() {
        // Control: the same world with the lamps switched off; the network then only follows walls.
        const Network net =
            readNetworkFile(QStringLiteral(ARBIB_SOURCE_DIR "/examples/networks/figure6.json"));
        World world = builtinWorld(QStringLiteral("lamps"));
        for (WorldObject& o : world.objects) o.lampOn = false;
        Simulation sim(world, net);
        std::vector<StepRecord> rows;
        for (int i = 0; i < 10019; ++i) {
            sim.step();
            rows.push_back(sim.lastRecord());
        }
        World lit = builtinWorld(QStringLiteral("lamps"));
        const BehaviourReport r = classifyBehaviour(rows, lit);  // distances to the (lit) lamps
        QVERIFY2(r.behaviour != Behaviour::Phototaxis, qPrintable(r.reason));
    }
};

QTEST_GUILESS_MAIN(TestExamples)
#include "tst_examples.moc"
