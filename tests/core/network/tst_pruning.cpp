// Pruning of redundant components (French & Damper 2001, Figure 2): the paper's network keeps
// its 7 functional neurons, hand-made cases keep exactly the neurons on a sensor-to-motor path,
// and a pruned network drives the robot exactly as the original.
#include <QtTest>
#include <algorithm>

#include "network/Pruning.h"
#include "evolution/EvolutionConfig.h"
#include "evolution/GenomeOperators.h"
#include "network/NetworkJson.h"
#include "sim/Simulation.h"
#include "world/BuiltinWorlds.h"

using namespace arbib;

namespace {

Neuron neuron(int id, NeuronKind kind) {
    Neuron n;
    n.id = id;
    n.kind = kind;
    return n;
}

/// Motor neurons 1..4 plus the neurons given (id, kind) and synapses (pre, post).
Network handMade(const std::vector<std::pair<int, NeuronKind>>& neurons,
                 const std::vector<std::pair<int, int>>& synapses) {
    Network net = motorOnlyNetwork();
    for (const auto& [id, kind] : neurons) net.addNeuron(neuron(id, kind));
    for (const auto& [pre, post] : synapses) {
        Synapse s;
        s.pre = pre;
        s.post = post;
        s.weightMv = 20.0;
        net.addSynapse(s);
    }
    return net;
}

/// Trajectory and motor spikes of `steps` control steps in `arena`, noise seeded with 7.
std::vector<StepRecord> drive(const Network& net, int steps) {
    SimulationParams p;
    p.seed = 7;
    Simulation sim(builtinWorld(QStringLiteral("arena")), net, p);
    std::vector<StepRecord> rows;
    for (int i = 0; i < steps; ++i) {
        sim.step();
        rows.push_back(sim.lastRecord());
    }
    return rows;
}

bool sameTrajectory(const std::vector<StepRecord>& a, const std::vector<StepRecord>& b) {
    if (a.size() != b.size())
        return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i].pose.x != b[i].pose.x || a[i].pose.y != b[i].pose.y ||
            a[i].pose.theta != b[i].pose.theta || a[i].speeds.left != b[i].speeds.left ||
            a[i].speeds.right != b[i].speeds.right)
            return false;
    }
    return true;
}

}  // namespace

class TestPruning : public QObject {
    Q_OBJECT
private slots:
    void figure2KeepsThePapersSevenNeurons();
    void handMadeCases_data();
    void handMadeCases();
    void motorNeuronsAlwaysKept();
    void inertSynapseFromUndrivenMotorNeuronRemoved();
    void pacemakerCountsAsSource();
    void pruningIsIdempotent();
    void prunedFigure2DrivesTheRobotIdentically();
    void prunedRandomGenomesDriveTheRobotIdentically();
    void facilitatorOfAKeptSynapseIsKept();
    void prunedLearningExamplesDriveTheRobotIdentically();
};

void TestPruning::figure2KeepsThePapersSevenNeurons() {
    const Network net =
        readNetworkFile(QStringLiteral(ARBIB_SOURCE_DIR "/examples/networks/figure2.json"));
    const PruningResult r = pruneNetwork(net);
    QCOMPARE(r.neuronsBefore, 9);
    QCOMPARE(r.neuronsAfter, 7);
    QCOMPARE(r.motorNeurons, 4);
    QCOMPARE(r.kept, (std::vector<int>{1, 2, 3, 4, 6, 7, 9}));
    // 5: a light sensory neuron connected to nothing; 8: an interneuron with no sensory input.
    QCOMPARE(r.removed, (std::vector<int>{5, 8}));
    QCOMPARE(r.removedSynapses, 1);
    QCOMPARE(r.network.synapses().size(), std::size_t(8));
    QVERIFY(r.network.findSynapse(9) == nullptr);
    QVERIFY(r.network.findSynapse(8) != nullptr);  // 1 -> 7 lies on the loop 7 -> 6 -> 1 -> 7
    QVERIFY(r.network.validate().empty());
    QCOMPARE(r.network.nonMotorNeuronCount(), 7);
    QCOMPARE(r.network.nextNeuronId(), net.nextNeuronId());
}

void TestPruning::handMadeCases_data() {
    using N = std::vector<std::pair<int, NeuronKind>>;
    using S = std::vector<std::pair<int, int>>;
    const NeuronKind sen = NeuronKind::Sensory, in = NeuronKind::Inter, rx = NeuronKind::Reflex;
    QTest::addColumn<N>("neurons");
    QTest::addColumn<S>("synapses");
    QTest::addColumn<std::vector<int>>("kept");
    QTest::addColumn<int>("synapsesAfter");
    QTest::newRow("sensor straight onto a motor")
        << N{{5, sen}} << S{{5, 1}} << std::vector<int>{5} << 1;
    QTest::newRow("sensor -> inter -> motor")
        << N{{5, sen}, {6, in}} << S{{5, 6}, {6, 3}} << std::vector<int>{5, 6} << 2;
    QTest::newRow("sensor connected to nothing") << N{{5, sen}} << S{} << std::vector<int>{} << 0;
    QTest::newRow("inter onto motor without input")
        << N{{5, in}} << S{{5, 1}} << std::vector<int>{} << 0;
    QTest::newRow("sensor -> inter dead end")
        << N{{5, sen}, {6, in}} << S{{5, 6}} << std::vector<int>{} << 0;
    QTest::newRow("loop of inters without input onto motor")
        << N{{5, in}, {6, in}} << S{{5, 6}, {6, 5}, {6, 2}} << std::vector<int>{} << 0;
    QTest::newRow("sensor feeds a loop that reaches a motor")
        << N{{5, sen}, {6, in}, {7, rx}} << S{{5, 6}, {6, 7}, {7, 6}, {7, 1}, {7, 4}}
        << std::vector<int>{5, 6, 7} << 5;
    QTest::newRow("branch off a useful path is cut")
        << N{{5, sen}, {6, in}, {7, in}, {8, in}} << S{{5, 6}, {6, 1}, {6, 7}, {8, 6}}
        << std::vector<int>{5, 6} << 2;
    QTest::newRow("path through a motor neuron")
        << N{{5, sen}, {6, in}} << S{{5, 1}, {1, 6}, {6, 3}} << std::vector<int>{5, 6} << 3;
    QTest::newRow("two sensors, one useful")
        << N{{5, sen}, {6, sen}, {7, in}} << S{{5, 7}, {7, 2}, {6, 7}} << std::vector<int>{5, 6, 7}
        << 3;
    QTest::newRow("sensor driven by a useless inter keeps only its own path")
        << N{{5, sen}, {6, in}} << S{{6, 5}, {5, 4}} << std::vector<int>{5} << 1;
}

void TestPruning::handMadeCases() {
    using N = std::vector<std::pair<int, NeuronKind>>;
    using S = std::vector<std::pair<int, int>>;
    QFETCH(N, neurons);
    QFETCH(S, synapses);
    QFETCH(std::vector<int>, kept);
    QFETCH(int, synapsesAfter);
    const Network net = handMade(neurons, synapses);
    const PruningResult r = pruneNetwork(net);
    QCOMPARE(r.kept, kept);
    QCOMPARE(r.neuronsBefore, static_cast<int>(neurons.size()));
    QCOMPARE(r.neuronsAfter, static_cast<int>(kept.size()));
    QCOMPARE(static_cast<int>(r.network.synapses().size()), synapsesAfter);
    QCOMPARE(r.removedSynapses, static_cast<int>(synapses.size()) - synapsesAfter);
    QCOMPARE(static_cast<int>(r.kept.size() + r.removed.size()), r.neuronsBefore);
    QVERIFY(r.network.validate().empty());
    for (const Neuron& n : r.network.neurons()) {
        if (n.kind != NeuronKind::Motor)
            QVERIFY(std::binary_search(r.kept.begin(), r.kept.end(), n.id));
    }
}

void TestPruning::motorNeuronsAlwaysKept() {
    const PruningResult r = pruneNetwork(motorOnlyNetwork());
    QCOMPARE(r.motorNeurons, 4);
    QCOMPARE(r.neuronsBefore, 0);
    QCOMPARE(r.neuronsAfter, 0);
    QCOMPARE(r.network, motorOnlyNetwork());
}

void TestPruning::inertSynapseFromUndrivenMotorNeuronRemoved() {
    // 1 -> 3 joins two kept (motor) neurons, but nothing drives 1, so it can never carry a spike.
    const Network net = handMade({{5, NeuronKind::Sensory}}, {{5, 2}, {1, 3}});
    const PruningResult r = pruneNetwork(net);
    QCOMPARE(r.kept, std::vector<int>{5});
    QCOMPARE(r.network.synapses().size(), std::size_t(1));
    QCOMPARE(r.network.synapses().front().pre, 5);
}

void TestPruning::pacemakerCountsAsSource() {
    Network net = handMade({{5, NeuronKind::Inter}, {6, NeuronKind::Inter}}, {{5, 1}, {6, 3}});
    net.findNeuron(5)->params.restingMv = -50.0;  // above the -55 mV threshold: fires by itself
    const PruningResult r = pruneNetwork(net);
    QCOMPARE(r.kept, std::vector<int>{5});
}

void TestPruning::pruningIsIdempotent() {
    const Network net =
        readNetworkFile(QStringLiteral(ARBIB_SOURCE_DIR "/examples/networks/figure2.json"));
    const PruningResult once = pruneNetwork(net);
    const PruningResult twice = pruneNetwork(once.network);
    QCOMPARE(twice.network, once.network);
    QVERIFY(twice.removed.empty());
    QCOMPARE(twice.removedSynapses, 0);
}

void TestPruning::prunedFigure2DrivesTheRobotIdentically() {
    const Network net =
        readNetworkFile(QStringLiteral(ARBIB_SOURCE_DIR "/examples/networks/figure2.json"));
    QVERIFY(sameTrajectory(drive(net, 2000), drive(pruneNetwork(net).network, 2000)));
}

void TestPruning::prunedRandomGenomesDriveTheRobotIdentically() {
    OperatorParams params;
    const GenomeOperators ops(params);
    Rng rng(12345);
    int pruned = 0;
    for (int i = 0; i < 40; ++i) {
        Network net = motorOnlyNetwork();
        const int n = rng.uniformInt(5, 30);
        for (int k = 0; k < n; ++k) ops.applyRandom(net, rng, k < n / 2);
        const PruningResult r = pruneNetwork(net);
        QVERIFY(r.network.validate().empty());
        pruned += static_cast<int>(r.removed.size());
        QVERIFY2(sameTrajectory(drive(net, 300), drive(r.network, 300)),
                 qPrintable(QStringLiteral("genome %1").arg(i)));
    }
    QVERIFY(pruned > 0);  // the sample did exercise removal
}

// A neuron whose only output is a facilitatory synapse onto a kept plastic synapse changes what
// the network does, so it is kept; onto a removed synapse, or in a network that does not learn
// (where facilitation has no effect), it is removed.
void TestPruning::facilitatorOfAKeptSynapseIsKept() {
    for (const bool plastic : {true, false}) {
        Network net = handMade({{10, NeuronKind::Sensory}, {11, NeuronKind::Sensory},
                                {12, NeuronKind::Inter}, {13, NeuronKind::Sensory}},
                               {{10, 12}, {12, motorNeuronId(MotorRole::LeftForward)}});
        const int firstId = net.synapses()[net.synapses().size() - 2].id;  // 10 -> 12
        if (plastic)
            net.findSynapse(firstId)->plastic = PlasticParams{};
        // 13 feeds an interneuron 14 that reaches no motor and facilitates that dead synapse;
        // 11 only facilitates the kept 10 -> 12.
        net.addNeuron(neuron(14, NeuronKind::Inter));
        Synapse dead;
        dead.pre = 13;
        dead.post = 14;
        dead.weightMv = 20.0;
        if (plastic)
            dead.plastic = PlasticParams{};
        const int deadId = net.addSynapse(dead);
        Synapse fac;
        fac.pre = 11;
        fac.postSynapse = firstId;
        fac.weightMv = 2.0;
        net.addSynapse(fac);
        Synapse facDead = fac;
        facDead.pre = 13;
        facDead.postSynapse = deadId;
        net.addSynapse(facDead);
        QVERIFY(net.validate().empty());
        const PruningResult r = pruneNetwork(net);
        QCOMPARE(r.kept, plastic ? (std::vector<int>{10, 11, 12}) : (std::vector<int>{10, 12}));
        QVERIFY(r.network.validate().empty());
    }
}

// The learning examples pruned drive the robot exactly as the originals, learning and all.
void TestPruning::prunedLearningExamplesDriveTheRobotIdentically() {
    for (const char* name : {"arbib-conditioning.json", "arbib-habituation.json"}) {
        const Network net = readNetworkFile(QStringLiteral(ARBIB_SOURCE_DIR "/examples/networks/") +
                                            QLatin1String(name));
        const PruningResult r = pruneNetwork(net);
        QVERIFY(r.network.learns());
        QVERIFY2(sameTrajectory(drive(net, 3000), drive(r.network, 3000)), name);
    }
}

QTEST_GUILESS_MAIN(TestPruning)
#include "tst_pruning.moc"
