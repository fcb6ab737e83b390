// The constructive functions, mutation and crossover of French & Damper 2001, sections 2.1-2.2.
#include <QTest>
#include <set>

#include "evolution/GenomeOperators.h"

using namespace arbib;

class TestGenomeOperators : public QObject {
    Q_OBJECT
private slots:
    void motorOnlyNetworkHasFixedMotorNumbers();
    void everyOperatorKeepsTheNetworkValid_data();
    void everyOperatorKeepsTheNetworkValid();
    void mixedApplicationsRespectTheCaps();
    void constrainedTargets_data();
    void constrainedTargets();
    void addReflexNeedsAReflexInterneuron();
    void crossoverAtSplitsByNeuronNumber();
    void crossoverKeepsChildrenValid();
    void crossoverIsDeterministicForASeed();
    void weightPerturbationStaysInRange();
    void deletionRemovesTheNeuronsItLeavesUnconnected();
};

namespace {

QString problems(const Network& net) {
    QStringList all;
    for (const QString& p : net.validate()) all << p;
    return all.join(QStringLiteral("; "));
}

/// Valid, the four motor neurons with numbers 1..4 present, no synapse-on-synapse, no self
/// synapse, within the caps.
void verifyGenome(const Network& net, const OperatorParams& caps) {
    QVERIFY2(net.validate().empty(), qPrintable(problems(net)));
    for (MotorRole r : {MotorRole::LeftForward, MotorRole::LeftReverse, MotorRole::RightForward,
                        MotorRole::RightReverse}) {
        const Neuron* m = net.findNeuron(motorNeuronId(r));
        QVERIFY(m != nullptr);
        QVERIFY(m->kind == NeuronKind::Motor);
        QVERIFY(m->motor == r);
    }
    for (const Synapse& s : net.synapses()) {
        QVERIFY(!s.postSynapse);
        QVERIFY(net.findNeuron(s.pre) != nullptr);
        QVERIFY(net.findNeuron(s.post) != nullptr);
        QVERIFY(s.pre != s.post);
        QVERIFY(s.delaySteps >= caps.delayMinSteps && s.delaySteps <= caps.delayMaxSteps);
        QVERIFY(std::abs(s.weightMv) <= caps.weightMaxMv);
    }
    QVERIFY(static_cast<int>(net.neurons().size()) <= caps.maxNeurons);
    QVERIFY(static_cast<int>(net.synapses().size()) <= caps.maxSynapses);
}

Network grown(const GenomeOperators& ops, Rng& rng, int applications) {
    Network net = motorOnlyNetwork();
    for (int i = 0; i < applications; ++i) ops.applyRandom(net, rng, true);
    return net;
}

}  // namespace

void TestGenomeOperators::motorOnlyNetworkHasFixedMotorNumbers() {
    const Network net = motorOnlyNetwork();
    QCOMPARE(net.neurons().size(), std::size_t(4));
    QCOMPARE(net.nextNeuronId(), kFirstFreeNeuronId);
    verifyGenome(net, OperatorParams{});
}

void TestGenomeOperators::everyOperatorKeepsTheNetworkValid_data() {
    QTest::addColumn<int>("op");
    for (int i = 0; i < kGenomeOperatorCount; ++i) {
        QTest::newRow(qPrintable(toString(static_cast<GenomeOperator>(i)))) << i;
    }
}

void TestGenomeOperators::everyOperatorKeepsTheNetworkValid() {
    QFETCH(int, op);
    const auto chosen = static_cast<GenomeOperator>(op);
    OperatorParams params;
    params.constraintProbability = 0.5;
    const GenomeOperators ops(params);
    Rng rng(1000 + static_cast<std::uint64_t>(op));
    Network net = grown(ops, rng, 10);
    int changed = 0;
    for (int i = 0; i < 10000; ++i) {
        // Keep the genome in a useful size range by interleaving a random function.
        if (ops.apply(chosen, net, rng))
            ++changed;
        ops.applyRandom(net, rng);
        verifyGenome(net, params);
        if (QTest::currentTestFailed())
            return;
        if (net.neurons().size() >= static_cast<std::size_t>(params.maxNeurons)) {
            net = grown(ops, rng, 5);
        }
    }
    verifyGenome(net, params);
    QVERIFY2(changed > 1000, qPrintable(QStringLiteral("applied only %1 times").arg(changed)));
}

void TestGenomeOperators::mixedApplicationsRespectTheCaps() {
    OperatorParams params;
    params.maxNeurons = 12;
    params.maxSynapses = 15;
    params.weights = {3, 0.1, 3, 0.1, 3, 3, 3, 3, 3};  // almost only growth
    const GenomeOperators ops(params);
    Rng rng(5);
    Network net = motorOnlyNetwork();
    for (int i = 0; i < 10000; ++i) {
        ops.applyRandom(net, rng);
        if (i % 50 == 0)
            verifyGenome(net, params);
    }
    verifyGenome(net, params);
    QVERIFY(net.neurons().size() >= 10);
}

void TestGenomeOperators::constrainedTargets_data() {
    QTest::addColumn<int>("op");
    QTest::addColumn<int>("kind");         // expected kind of the new neuron
    QTest::addColumn<QString>("targets");  // "forward", "turn", "motor-or-inter"
    QTest::newRow("add_sensor_to") << int(GenomeOperator::AddSensorTo) << int(NeuronKind::Sensory)
                                   << QStringLiteral("motor-or-inter");
    QTest::newRow("add_turn") << int(GenomeOperator::AddTurn) << int(NeuronKind::Reflex)
                              << QStringLiteral("turn");
    QTest::newRow("add_interneuron") << int(GenomeOperator::AddInterneuron)
                                     << int(NeuronKind::Inter) << QStringLiteral("motor-or-inter");
    QTest::newRow("add_forward") << int(GenomeOperator::AddForward) << int(NeuronKind::Inter)
                                 << QStringLiteral("forward");
}

void TestGenomeOperators::constrainedTargets() {
    QFETCH(int, op);
    QFETCH(int, kind);
    QFETCH(QString, targets);
    OperatorParams params;
    params.constraintProbability = 1.0;
    const GenomeOperators ops(params);
    Rng rng(77);
    for (int trial = 0; trial < 500; ++trial) {
        Network net = grown(ops, rng, 6);
        const int id = net.nextNeuronId();
        QVERIFY(ops.apply(static_cast<GenomeOperator>(op), net, rng));
        const Neuron* n = net.findNeuron(id);
        QVERIFY(n != nullptr);
        QCOMPARE(int(n->kind), kind);
        std::multiset<int> posts;
        for (const Synapse& s : net.synapses()) {
            if (s.pre == id)
                posts.insert(s.post);
        }
        const int lf = motorNeuronId(MotorRole::LeftForward),
                  lr = motorNeuronId(MotorRole::LeftReverse);
        const int rf = motorNeuronId(MotorRole::RightForward),
                  rr = motorNeuronId(MotorRole::RightReverse);
        if (targets == QLatin1String("forward")) {
            QCOMPARE(posts, (std::multiset<int>{lf, rf}));
        } else if (targets == QLatin1String("turn")) {
            QVERIFY(posts == (std::multiset<int>{lf, rr}) || posts == (std::multiset<int>{rf, lr}));
        } else {
            QCOMPARE(posts.size(), std::size_t(1));
            const NeuronKind k = net.findNeuron(*posts.begin())->kind;
            QVERIFY(k == NeuronKind::Motor || k == NeuronKind::Inter || k == NeuronKind::Reflex);
        }
    }
}

void TestGenomeOperators::addReflexNeedsAReflexInterneuron() {
    OperatorParams params;
    params.constraintProbability = 1.0;
    const GenomeOperators ops(params);
    Rng rng(9);
    Network net = motorOnlyNetwork();
    QVERIFY(!ops.addReflex(net, rng));
    QCOMPARE(net, motorOnlyNetwork());
    QVERIFY(ops.addTurn(net, rng));
    const int reflex = net.nextNeuronId() - 1;
    QVERIFY(ops.addReflex(net, rng));
    QCOMPARE(net.synapses().back().post, reflex);
    QVERIFY(net.findNeuron(net.synapses().back().pre)->kind == NeuronKind::Inter);
}

void TestGenomeOperators::crossoverAtSplitsByNeuronNumber() {
    // Parent A: 5 -> 1, 6 -> 5, 6 -> 3.  Parent B: 5 -> 2, 7 -> 5, 7 -> 6, 6 -> 4.
    auto make = [](std::initializer_list<int> extra,
                   std::initializer_list<std::pair<int, int>> syn) {
        Network net = motorOnlyNetwork();
        for (int id : extra) {
            Neuron n;
            n.id = id;
            net.addNeuron(n);
        }
        for (auto [pre, post] : syn) {
            Synapse s;
            s.pre = pre;
            s.post = post;
            s.weightMv = 10.0 * pre + post;
            net.addSynapse(s);
        }
        return net;
    };
    const Network a = make({5, 6}, {{5, 1}, {6, 5}, {6, 3}});
    const Network b = make({5, 6, 7}, {{5, 2}, {7, 5}, {7, 6}, {6, 4}});
    const auto [c1, c2] = crossoverAt(a, b, 5);
    // Child 1: A's neurons 1..5, B's 6 and 7; A's synapse from 5, B's from 6 and 7.
    std::set<int> n1;
    for (const Neuron& n : c1.neurons()) n1.insert(n.id);
    QCOMPARE(n1, (std::set<int>{1, 2, 3, 4, 5, 6, 7}));
    std::set<std::pair<int, int>> s1;
    for (const Synapse& s : c1.synapses()) s1.insert({s.pre, s.post});
    QCOMPARE(s1, (std::set<std::pair<int, int>>{{5, 1}, {7, 5}, {7, 6}, {6, 4}}));
    // Child 2: B's neurons 1..5, A's 6; B's synapse from 5, A's from 6. Nothing dangles here.
    std::set<std::pair<int, int>> s2;
    for (const Synapse& s : c2.synapses()) s2.insert({s.pre, s.post});
    QCOMPARE(s2, (std::set<std::pair<int, int>>{{5, 2}, {6, 5}, {6, 3}}));
    QCOMPARE(c1.nextNeuronId(), 8);
    QCOMPARE(c2.nextNeuronId(), 8);
    QVERIFY(c1.validate().empty());
    QVERIFY(c2.validate().empty());

    // Pruning: in child 1 (A's 1..6, B has no neuron above 6) A's synapse 6 -> 7 has lost its
    // postsynaptic target and is dropped, not reassigned.
    const Network a2 = make({5, 6, 7}, {{6, 7}});
    const Network b2 = make({5, 6}, {{6, 5}});
    const auto [d1, d2] = crossoverAt(a2, b2, 6);
    QVERIFY(d1.findNeuron(7) == nullptr);
    QVERIFY(d1.synapses().empty());
    QVERIFY(d1.validate().empty());
    QVERIFY(d2.findNeuron(7) != nullptr);
    QCOMPARE(d2.synapses().size(), std::size_t(1));
    QCOMPARE(d2.synapses().front().post, 5);
    QVERIFY(d2.validate().empty());
}

void TestGenomeOperators::crossoverKeepsChildrenValid() {
    OperatorParams params;
    const GenomeOperators ops(params);
    Rng rng(31);
    std::vector<Network> pop;
    for (int i = 0; i < 20; ++i) pop.push_back(grown(ops, rng, rng.uniformInt(2, 10)));
    for (int i = 0; i < 10000; ++i) {
        const std::size_t ia = static_cast<std::size_t>(rng.bounded(pop.size()));
        const std::size_t ib = static_cast<std::size_t>(rng.bounded(pop.size()));
        auto [c1, c2] = crossover(pop[ia], pop[ib], rng, params);
        verifyGenome(c1, params);
        verifyGenome(c2, params);
        if (QTest::currentTestFailed())
            return;
        // Children and mutated children replace their parents, so crossover also meets
        // genomes produced by crossover and every operator.
        ops.applyRandom(c1, rng);
        ops.applyRandom(c2, rng);
        pop[ia] = std::move(c1);
        pop[ib] = std::move(c2);
    }
}

void TestGenomeOperators::crossoverIsDeterministicForASeed() {
    const GenomeOperators ops;
    Rng g(8);
    const Network a = grown(ops, g, 8), b = grown(ops, g, 8);
    Rng r1(99), r2(99);
    const auto x = crossover(a, b, r1, ops.params());
    const auto y = crossover(a, b, r2, ops.params());
    QCOMPARE(x.first, y.first);
    QCOMPARE(x.second, y.second);
}

void TestGenomeOperators::weightPerturbationStaysInRange() {
    const GenomeOperators ops;
    Rng rng(12);
    Network net = grown(ops, rng, 10);
    const Network before = net;
    const int changed = ops.perturbWeights(net, rng, 1.0, 50.0, 3.0);
    QCOMPARE(changed, static_cast<int>(net.synapses().size()));
    verifyGenome(net, ops.params());
    QVERIFY(net != before || net.synapses().empty());
    QCOMPARE(ops.perturbWeights(net, rng, 0.0, 50.0, 3.0), 0);
}

void TestGenomeOperators::deletionRemovesTheNeuronsItLeavesUnconnected() {
    // sensory S -> interneuron I -> left forward motor, and an interneuron N that add_neuron
    // made (no synapses). With remove_orphans a deletion also removes the non-motor neurons it
    // leaves without a synapse, and only those: N stays, the motor neurons stay.
    Network base = motorOnlyNetwork();
    Neuron sensory;
    sensory.kind = NeuronKind::Sensory;
    const int s = base.addNeuron(sensory);
    Neuron inter;
    inter.kind = NeuronKind::Inter;
    const int i = base.addNeuron(inter);
    const int n = base.addNeuron(inter);
    Synapse si;
    si.pre = s;
    si.post = i;
    base.addSynapse(si);
    Synapse im;
    im.pre = i;
    im.post = motorNeuronId(MotorRole::LeftForward);
    base.addSynapse(im);

    OperatorParams params;
    params.removeOrphans = true;
    const GenomeOperators pruning(params);
    const GenomeOperators plain;
    std::set<int> deletedNeuronCases, deletedSynapseCases;
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
        Rng rng(seed), same(seed);
        Network a = base, b = base;
        QVERIFY(pruning.deleteNeuron(a, rng));
        QVERIFY(plain.deleteNeuron(b, same));
        // Which neuron went is the same draw with or without the option.
        const bool tookI = b.findNeuron(i) == nullptr, tookS = b.findNeuron(s) == nullptr;
        QVERIFY(a.findNeuron(n) != nullptr || b.findNeuron(n) == nullptr);
        if (tookI) {  // S lost its only synapse
            QVERIFY(a.findNeuron(s) == nullptr);
            QVERIFY(b.findNeuron(s) != nullptr);
        } else if (tookS) {  // I still drives the motor
            QVERIFY(a.findNeuron(i) != nullptr);
        }
        deletedNeuronCases.insert(tookI ? i : tookS ? s : n);
        QVERIFY(a.validate().empty());

        Network c = base;
        Rng r2(seed);
        QVERIFY(pruning.deleteSynapse(c, r2));
        if (c.findSynapse(2) == nullptr) {  // I -> motor gone: I keeps S -> I, nothing goes
            QVERIFY(c.findNeuron(i) != nullptr && c.findNeuron(s) != nullptr);
            deletedSynapseCases.insert(2);
        } else {  // S -> I gone: S has nothing left, I still drives the motor
            QVERIFY(c.findNeuron(s) == nullptr && c.findNeuron(i) != nullptr);
            deletedSynapseCases.insert(1);
        }
        QVERIFY(c.findNeuron(n) != nullptr);
        for (const MotorRole r : {MotorRole::LeftForward, MotorRole::LeftReverse,
                                  MotorRole::RightForward, MotorRole::RightReverse})
            QVERIFY(c.findNeuron(motorNeuronId(r)) != nullptr);
    }
    // The seeds reached every case.
    QCOMPARE(deletedNeuronCases.size(), std::size_t(3));
    QCOMPARE(deletedSynapseCases.size(), std::size_t(2));
}

QTEST_GUILESS_MAIN(TestGenomeOperators)
#include "tst_genomeoperators.moc"
