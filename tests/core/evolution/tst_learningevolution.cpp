// Evolution with learning (docs/baldwin.md): the plastic-genome operators and crossover keep
// networks valid, Baldwinian evaluation carries no learned state between individuals, and
// Lamarckian evaluation writes back exactly the efficacies the individual learned.
#include <QtTest>

#include "evolution/EvolutionRun.h"
#include "evolution/Fitness.h"
#include "evolution/GenomeOperators.h"
#include "network/NetworkJson.h"
#include "sim/Simulation.h"
#include "world/BuiltinWorlds.h"

using namespace arbib;

namespace {

int facilitatoryCount(const Network& net) {
    return static_cast<int>(
        std::count_if(net.synapses().begin(), net.synapses().end(),
                      [](const Synapse& s) { return s.postSynapse.has_value(); }));
}

/// A small population of plastic genomes grown by both kinds of operator.
std::vector<Network> plasticPopulation(Rng& rng, int count) {
    const OperatorParams caps;
    const GenomeOperators ops(caps);
    const LearningOperators learning(LearningOperatorParams{}, caps);
    std::vector<Network> pop;
    for (int i = 0; i < count; ++i) {
        Network net = motorOnlyNetwork();
        for (int k = 0; k < 8; ++k) ops.applyRandom(net, rng, true);
        for (int k = 0; k < 6; ++k) learning.applyRandom(net, rng);
        pop.push_back(net);
    }
    return pop;
}

}  // namespace

class TestLearningEvolution : public QObject {
    Q_OBJECT

private slots:
    void operatorsKeepNetworksValid();
    void plasticityPerturbationStaysWithinItsBounds();
    void crossoverKeepsFacilitatorsWhoseEndsSurvive();
    void baldwinianEvaluationIsOrderIndependent();
    void lamarckianWritesBackTheLearnedEfficacies();
    void lamarckianRunBreedsFromLearnedGenomes();
};

// 10^4 random applications of the constructive, deletion and learning functions and of
// crossover: every network stays valid (no dangling or misdirected facilitatory synapse), and
// the population does hold plastic and facilitatory synapses.
void TestLearningEvolution::operatorsKeepNetworksValid() {
    Rng rng(13);
    OperatorParams caps;
    const GenomeOperators ops(caps);
    const LearningOperators learning(LearningOperatorParams{}, caps);
    std::vector<Network> pop = plasticPopulation(rng, 20);
    int plastic = 0, facilitatory = 0, crossed = 0;
    for (int i = 0; i < 10000; ++i) {
        Network& net = pop[static_cast<std::size_t>(rng.uniformInt(0, 19))];
        const double u = rng.uniform01();
        if (u < 0.4) {
            ops.applyRandom(net, rng);
        } else if (u < 0.8) {
            learning.applyRandom(net, rng);
        } else if (u < 0.9) {
            ops.perturbWeights(net, rng, 0.3, 5.0, LearningOperatorParams{}.facilitationMaxMv);
        } else {
            Network& other = pop[static_cast<std::size_t>(rng.uniformInt(0, 19))];
            auto children = crossover(net, other, rng, caps);
            net = children.first;
            other = children.second;
            ++crossed;
        }
        const std::vector<QString> problems = net.validate();
        if (!problems.empty())
            QFAIL(qPrintable(QStringLiteral("application %1: %2").arg(i).arg(problems.front())));
        // Every operator, the weight perturbation included, keeps a facilitation within the
        // learning operators' [0, facilitation_max_mv].
        for (const Synapse& syn : net.synapses()) {
            if (syn.postSynapse && !(syn.weightMv >= 0.0 && syn.weightMv <= 3.0))
                QFAIL(qPrintable(QStringLiteral("application %1: facilitation %2 mV")
                                     .arg(i)
                                     .arg(syn.weightMv)));
        }
        // Every network written reads back as itself.
        if (i % 500 == 0)
            QVERIFY(parseNetwork(networkToJson(net), QStringLiteral("genome")) == net);
    }
    for (const Network& net : pop) {
        QVERIFY(net.validate().empty());
        plastic +=
            static_cast<int>(std::count_if(net.synapses().begin(), net.synapses().end(),
                                           [](const Synapse& s) { return s.plastic.has_value(); }));
        facilitatory += facilitatoryCount(net);
    }
    QVERIFY2(
        plastic > 20 && facilitatory > 10,
        qPrintable(QStringLiteral("%1 plastic, %2 facilitatory").arg(plastic).arg(facilitatory)));
    QVERIFY(crossed > 500);
}

// perturb_plasticity (docs/baldwin.md): 10^4 applications keep every parameter within the
// documented bounds (habituation [0, 1], associative gain [0, 10], pairing window [0, 5000] ms,
// recovery [100, 600000] ms, facilitation [0, facilitation_max_mv = 3] mV), and each of the five
// parameters is moved, some of them all the way to a bound.
void TestLearningEvolution::plasticityPerturbationStaysWithinItsBounds() {
    Rng rng(17);
    const OperatorParams caps;
    const LearningOperatorParams params;
    QCOMPARE(params.facilitationMaxMv, 3.0);
    const LearningOperators learning(params, caps);
    std::vector<Network> pop = plasticPopulation(rng, 20);
    struct Range {
        double lo, hi;
        int moved = 0, atBound = 0;
    };
    Range habituation{0.0, 1.0}, gain{0.0, 10.0}, window{0.0, 5000.0}, recovery{100.0, 600000.0},
        facilitation{0.0, 3.0};
    const auto check = [](Range& r, double before, double after, const char* what) {
        if (!(after >= r.lo && after <= r.hi))
            QFAIL(qPrintable(QStringLiteral("%1 %2 outside [%3, %4]")
                                 .arg(QLatin1String(what))
                                 .arg(after)
                                 .arg(r.lo)
                                 .arg(r.hi)));
        if (after != before) {
            ++r.moved;
            r.atBound += after == r.lo || after == r.hi ? 1 : 0;
        }
    };
    for (int i = 0; i < 10000; ++i) {
        Network& net = pop[static_cast<std::size_t>(rng.uniformInt(0, 19))];
        const Network before = net;
        learning.perturbPlasticity(net, rng);
        QCOMPARE(net.synapses().size(), before.synapses().size());
        for (std::size_t k = 0; k < net.synapses().size(); ++k) {
            const Synapse& a = before.synapses()[k];
            const Synapse& b = net.synapses()[k];
            if (b.postSynapse)
                check(facilitation, a.weightMv, b.weightMv, "facilitation");
            if (!b.plastic)
                continue;
            check(habituation, a.plastic->habituation, b.plastic->habituation, "habituation");
            check(gain, a.plastic->associativeGain, b.plastic->associativeGain, "associative gain");
            check(window, a.plastic->pairingWindowMs, b.plastic->pairingWindowMs, "pairing window");
            check(recovery, a.plastic->recoveryMs, b.plastic->recoveryMs, "recovery");
        }
    }
    for (const Range* r : {&habituation, &gain, &window, &recovery, &facilitation})
        QVERIFY2(r->moved > 500, qPrintable(QString::number(r->moved)));
    QVERIFY(habituation.atBound + gain.atBound + window.atBound + recovery.atBound +
                facilitation.atBound >
            0);
}

// A facilitatory synapse survives crossover exactly when its source neuron and its target
// synapse are both in the child (from the same parent); it then targets the child's copy.
void TestLearningEvolution::crossoverKeepsFacilitatorsWhoseEndsSurvive() {
    Rng rng(21);
    std::vector<Network> pop = plasticPopulation(rng, 30);
    int kept = 0, pruned = 0;
    for (std::size_t i = 0; i + 1 < pop.size(); ++i) {
        const std::vector<int> common = commonNeuronIds(pop[i], pop[i + 1]);
        for (int point : common) {
            const auto children = crossoverAt(pop[i], pop[i + 1], point);
            for (const auto& [child, low, high] :
                 {std::tuple<const Network&, const Network&, const Network&>{children.first, pop[i],
                                                                             pop[i + 1]},
                  std::tuple<const Network&, const Network&, const Network&>{children.second,
                                                                             pop[i + 1], pop[i]}}) {
                QVERIFY(child.validate().empty());
                for (const Network* parent : {&low, &high}) {
                    const bool lowPart = parent == &low;
                    for (const Synapse& f : parent->synapses()) {
                        if (!f.postSynapse || (lowPart ? f.pre > point : f.pre <= point))
                            continue;
                        const Synapse* target = parent->findSynapse(*f.postSynapse);
                        const bool targetTaken =
                            (lowPart ? target->pre <= point : target->pre > point) &&
                            child.findNeuron(target->post) != nullptr;
                        // Is there a facilitatory synapse in the child from f's source onto a
                        // synapse with the target's ends and weight?
                        bool found = false;
                        for (const Synapse& g : child.synapses()) {
                            if (!g.postSynapse || g.pre != f.pre || g.weightMv != f.weightMv)
                                continue;
                            const Synapse* t = child.findSynapse(*g.postSynapse);
                            found = found || (t->pre == target->pre && t->post == target->post &&
                                              t->weightMv == target->weightMv);
                        }
                        QCOMPARE(found, targetTaken);
                        (found ? kept : pruned) += 1;
                    }
                }
            }
        }
    }
    QVERIFY2(kept > 50 && pruned > 50, qPrintable(QStringLiteral("%1/%2").arg(kept).arg(pruned)));
}

// Baldwinian: an evaluation depends on the genome and the seed only. The same individuals in
// another order, and the same individual twice, score the same; with learning off the scores
// are those of the genomes with learning frozen.
void TestLearningEvolution::baldwinianEvaluationIsOrderIndependent() {
    Rng rng(5);
    const std::vector<Network> pop = plasticPopulation(rng, 8);
    const World world = builtinWorld(QStringLiteral("arena"));
    EvaluationParams e;
    e.steps = 400;
    e.trials = 2;
    e.learning = LearningMode::Baldwinian;
    const NetworkEvaluator evaluator(world, e);
    const std::vector<Pose> starts(2, world.robotStart);
    std::vector<double> forward, backward(pop.size());
    for (std::size_t i = 0; i < pop.size(); ++i)
        forward.push_back(evaluator.evaluate(pop[i], starts, 100 + i));
    for (std::size_t i = pop.size(); i-- > 0;)
        backward[i] = evaluator.evaluate(pop[i], starts, 100 + i);
    QCOMPARE(forward, backward);
    EvaluationParams off = e;
    off.learning = LearningMode::Off;
    const NetworkEvaluator frozen(world, off);
    int differ = 0;
    for (std::size_t i = 0; i < pop.size(); ++i)
        differ += frozen.evaluate(pop[i], starts, 100 + i) != forward[i] ? 1 : 0;
    QVERIFY(differ > 0);  // learning changed some lifetimes
}

// Lamarckian: the genome handed back carries, as baselines, exactly the efficacies its last
// trial ended with (recomputed here with a Simulation of that trial); nothing else changes.
void TestLearningEvolution::lamarckianWritesBackTheLearnedEfficacies() {
    Rng rng(8);
    const std::vector<Network> pop = plasticPopulation(rng, 6);
    const World world = builtinWorld(QStringLiteral("arena"));
    EvaluationParams e;
    e.steps = 500;
    e.trials = 2;
    e.learning = LearningMode::Lamarckian;
    const NetworkEvaluator evaluator(world, e);
    const std::vector<Pose> starts(2, world.robotStart);
    int moved = 0;
    for (std::size_t i = 0; i < pop.size(); ++i) {
        Network learned;
        evaluator.evaluate(pop[i], starts, 7 + i, &learned);
        SimulationParams p = evaluationSimulationParams(e, Rng::derive(7 + i, 1));
        Simulation sim(world, pop[i], p);
        sim.setPose(starts[1]);
        for (int s = 0; s < e.steps; ++s) sim.step();
        const CompiledNetwork& c = sim.compiled();
        QCOMPARE(learned.synapses().size(), pop[i].synapses().size());
        QCOMPARE(learned.neurons().size(), pop[i].neurons().size());
        for (int k = 0; k < c.plasticCount(); ++k) {
            const Synapse* s = learned.findSynapse(c.plasticSynapseId(k));
            QCOMPARE(s->weightMv, c.efficacy(k));
            moved += s->weightMv != pop[i].findSynapse(s->id)->weightMv ? 1 : 0;
        }
        for (const Synapse& s : learned.synapses()) {
            if (!s.plastic)
                QCOMPARE(s.weightMv, pop[i].findSynapse(s.id)->weightMv);
        }
        QVERIFY(learned.validate().empty());
    }
    QVERIFY(moved > 0);
}

// In a run, the Lamarckian population after a generation is the Baldwinian one (same seed,
// same genomes, same scores) with the learned efficacies as baselines: the two differ exactly in
// plastic synapses' weights.
void TestLearningEvolution::lamarckianRunBreedsFromLearnedGenomes() {
    const World world = builtinWorld(QStringLiteral("arena"));
    EvolutionConfig c;
    c.populationSize = 12;
    c.generations = 2;
    c.evaluation.steps = 300;
    c.evaluation.learning = LearningMode::Baldwinian;
    EvolutionRun baldwin(c, world, 0);
    c.evaluation.learning = LearningMode::Lamarckian;
    EvolutionRun lamarck(c, world, 0);
    QVERIFY(baldwin.runGeneration());
    QVERIFY(lamarck.runGeneration());
    const EvolutionCheckpoint b = baldwin.checkpoint(), l = lamarck.checkpoint();
    QCOMPARE(b.scores, l.scores);
    int changed = 0;
    for (std::size_t i = 0; i < b.population.size(); ++i) {
        const Network& nb = b.population[i];
        const Network& nl = l.population[i];
        QCOMPARE(nl.synapses().size(), nb.synapses().size());
        for (std::size_t k = 0; k < nb.synapses().size(); ++k) {
            const Synapse& sb = nb.synapses()[k];
            const Synapse& sl = nl.synapses()[k];
            QCOMPARE(sl.id, sb.id);
            if (sb.plastic) {
                changed += sl.weightMv != sb.weightMv ? 1 : 0;
                QVERIFY(sl.weightMv >= sl.plastic->minMv && sl.weightMv <= sl.plastic->maxMv);
            } else {
                QCOMPARE(sl.weightMv, sb.weightMv);
            }
        }
    }
    QVERIFY(changed > 0);
}

QTEST_GUILESS_MAIN(TestLearningEvolution)
#include "tst_learningevolution.moc"
