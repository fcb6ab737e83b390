// CompiledNetwork against the readable ObjectModelEvaluator on random networks and random,
// changing sensor input: both must give the same spikes and bit-identical potentials, through
// every neuron-update path the build contains (scalar, SSE2, AVX), not only the one this
// processor would pick.
#include <QtTest>
#include <map>

#include "network/CompiledNetwork.h"
#include "network/ObjectModelEvaluator.h"
#include "util/Rng.h"

using namespace arbib;

Q_DECLARE_METATYPE(arbib::CompiledNetwork::UpdatePath)

namespace {

using UpdatePath = CompiledNetwork::UpdatePath;

/// The paths a build may contain, with the row names of the tests.
const std::pair<UpdatePath, const char*> kPaths[] = {
    {UpdatePath::Scalar, "scalar"}, {UpdatePath::Sse2, "sse2"}, {UpdatePath::Avx, "avx"}};

/// Random seeds per update path in matchesObjectModel.
constexpr int kSeeds = 200;

/// A synapse delay in neuron steps: mostly short (1..5, what evolution makes), often up to 60
/// (rings of many slots), sometimes up to kMaxDelaySteps (a ring longer than the run).
int randomDelay(Rng& rng) {
    const double u = rng.uniform01();
    if (u < 0.6)
        return rng.uniformInt(1, 5);
    if (u < 0.95)
        return rng.uniformInt(6, 60);
    return rng.uniformInt(61, kMaxDelaySteps);
}

/// A random valid network: 1-40 neurons of random kinds and parameters, random synapses
/// (weights -30..30 mV, delays of randomDelay()), some synapse-on-synapse connections (which
/// both evaluators ignore), and ids with gaps so that ids and dense indices differ.
Network randomNetwork(Rng& rng) {
    Network net;
    net.setNextIds(rng.uniformInt(1, 50), rng.uniformInt(1, 50));
    const int neurons = rng.uniformInt(1, 40);
    std::vector<int> ids;
    for (int i = 0; i < neurons; ++i) {
        Neuron n;
        n.kind = NeuronKind(rng.uniformInt(0, 3));
        n.sensor = SensorType(rng.uniformInt(0, 1));
        n.sensorPosition = rng.uniformInt(0, 7);
        n.mode = SensorMode(rng.uniformInt(0, 1));
        n.motor = MotorRole(rng.uniformInt(0, 3));
        if (rng.bernoulli(0.5)) {
            n.params.tauMs = rng.uniform(2.0, 50.0);
            n.params.refractoryMs = rng.uniform(0.0, 40.0);
            n.params.resetMv = rng.uniform(-80.0, -60.0);
            n.params.thresholdMv = rng.uniform(-60.0, -45.0);
            n.params.sensorGainMv = rng.uniform(0.0, 80.0);
        }
        if (rng.bernoulli(0.2))
            net.setNextIds(net.nextNeuronId() + rng.uniformInt(1, 5), net.nextSynapseId());
        ids.push_back(net.addNeuron(n));
    }
    const int synapses = rng.uniformInt(0, neurons * 4);
    std::vector<int> synapseIds;
    for (int k = 0; k < synapses; ++k) {
        Synapse s;
        s.pre = ids[size_t(rng.uniformInt(0, neurons - 1))];
        s.weightMv = rng.uniform(-30.0, 30.0);
        s.delaySteps = randomDelay(rng);
        if (!synapseIds.empty() && rng.bernoulli(0.05)) {
            s.postSynapse = synapseIds[size_t(rng.uniformInt(0, int(synapseIds.size()) - 1))];
        } else {
            s.post = ids[size_t(rng.uniformInt(0, neurons - 1))];
        }
        synapseIds.push_back(net.addSynapse(s));
    }
    return net;
}

SensorFrame randomFrame(Rng& rng) {
    SensorFrame f;
    for (int i = 0; i < kSensorCount; ++i) {
        f.ir[size_t(i)] = rng.uniform(-50.0, 1100.0);
        f.light[size_t(i)] = rng.uniform(0.0, 550.0);
    }
    return f;
}

}  // namespace

class TestCompiledNetwork : public QObject {
    Q_OBJECT

private slots:
    void cleanupTestCase();
    void everyUpdatePathOfTheBuildRuns();
    void matchesObjectModel_data();
    void matchesObjectModel();
    void resetRestartsIdentically();
    void indexOfMapsIds();
    void emptyNetworkSteps();

private:
    std::map<UpdatePath, long long> totalSpikes_;
    std::map<UpdatePath, long long> longDelaySynapses_;
    std::map<UpdatePath, int> rowsRun_;
};

void TestCompiledNetwork::everyUpdatePathOfTheBuildRuns() {
    QVERIFY(CompiledNetwork::updatePathAvailable(UpdatePath::Scalar));
#if defined(__SSE2__)
    QVERIFY(CompiledNetwork::updatePathAvailable(UpdatePath::Sse2));
#endif
    // Auto is the widest available path, and an unavailable one is refused without a change.
    CompiledNetwork net(Network{}, 10.0);
    const UpdatePath widest =
        CompiledNetwork::updatePathAvailable(UpdatePath::Avx)    ? UpdatePath::Avx
        : CompiledNetwork::updatePathAvailable(UpdatePath::Sse2) ? UpdatePath::Sse2
                                                                 : UpdatePath::Scalar;
    QCOMPARE(net.updatePath(), widest);
    QVERIFY(net.setUpdatePath(UpdatePath::Scalar));
    QCOMPARE(net.updatePath(), UpdatePath::Scalar);
    for (const auto& [path, name] : kPaths) {
        if (!CompiledNetwork::updatePathAvailable(path)) {
            qInfo("update path %s: not in this build or not on this processor", name);
            QVERIFY(!net.setUpdatePath(path));
            QCOMPARE(net.updatePath(), UpdatePath::Scalar);
        }
    }
    QVERIFY(net.setUpdatePath(UpdatePath::Auto));
    QCOMPARE(net.updatePath(), widest);
}

void TestCompiledNetwork::matchesObjectModel_data() {
    QTest::addColumn<UpdatePath>("path");
    QTest::addColumn<quint64>("seed");
    QTest::addColumn<double>("stepMs");
    for (const auto& [path, name] : kPaths) {
        if (!CompiledNetwork::updatePathAvailable(path))
            continue;  // reported by everyUpdatePathOfTheBuildRuns
        for (quint64 seed = 1; seed <= kSeeds; ++seed) {
            const double h = seed % 4 == 0 ? 1.0 : 10.0;
            QTest::addRow("%s, seed %llu", name, static_cast<unsigned long long>(seed))
                << path << seed << h;
        }
    }
}

void TestCompiledNetwork::matchesObjectModel() {
    QFETCH(UpdatePath, path);
    QFETCH(quint64, seed);
    QFETCH(double, stepMs);
    Rng rng(seed);
    const Network net = randomNetwork(rng);
    const std::vector<QString> problems = net.validate();
    QVERIFY2(problems.empty(), problems.empty() ? "" : qPrintable(problems.front()));
    CompiledNetwork compiled(net, stepMs);
    QVERIFY(compiled.setUpdatePath(path));
    ObjectModelEvaluator reference(net, stepMs);
    QCOMPARE(compiled.size(), int(net.neurons().size()));

    SensorFrame frame = randomFrame(rng);
    long long spikes = 0;
    for (int n = 1; n <= 500; ++n) {
        if (rng.bernoulli(0.1))
            frame = randomFrame(rng);  // input changes every ~10 steps
        compiled.step(frame);
        reference.step(frame);
        QCOMPARE(compiled.stepCount(), reference.stepCount());
        for (int i = 0; i < compiled.size(); ++i) {
            const int id = compiled.neuronId(i);
            if (compiled.spiked(i) != reference.spiked(id) ||
                compiled.potential(i) != reference.potential(id)) {
                QFAIL(
                    qPrintable(QStringLiteral("step %1 neuron %2: compiled %3/%4, reference %5/%6")
                                   .arg(n)
                                   .arg(id)
                                   .arg(compiled.spiked(i))
                                   .arg(compiled.potential(i), 0, 'g', 17)
                                   .arg(reference.spiked(id))
                                   .arg(reference.potential(id), 0, 'g', 17)));
            }
            spikes += compiled.spiked(i) ? 1 : 0;
        }
        QCOMPARE(compiled.motorSpikes(), reference.motorSpikes());
    }
    totalSpikes_[path] += spikes;
    ++rowsRun_[path];
    for (const Synapse& s : net.synapses()) {
        if (!s.postSynapse && s.delaySteps > 5)
            ++longDelaySynapses_[path];
    }
}

void TestCompiledNetwork::cleanupTestCase() {
    // Guards against a comparison that passes because nothing ever fires, or because the
    // random networks never have long delays.
    for (const auto& [path, rows] : rowsRun_) {
        if (rows == kSeeds) {
            QVERIFY2(totalSpikes_[path] > 10000, qPrintable(QString::number(totalSpikes_[path])));
            QVERIFY2(longDelaySynapses_[path] > 1000,
                     qPrintable(QString::number(longDelaySynapses_[path])));
        }
    }
}

void TestCompiledNetwork::resetRestartsIdentically() {
    Rng rng(4242);
    Network net;
    while (net.synapses().size() < 20) net = randomNetwork(rng);
    CompiledNetwork compiled(net, 10.0);
    std::vector<SensorFrame> frames;
    for (int n = 0; n < 200; ++n) frames.push_back(randomFrame(rng));
    std::vector<double> first;
    for (const SensorFrame& f : frames) {
        compiled.step(f);
        for (int i = 0; i < compiled.size(); ++i) first.push_back(compiled.potential(i));
    }
    compiled.reset();
    QCOMPARE(compiled.stepCount(), std::int64_t{0});
    for (int i = 0; i < compiled.size(); ++i) {
        QCOMPARE(compiled.potential(i), net.neurons()[size_t(i)].params.restingMv);
    }
    std::vector<double> second;
    for (const SensorFrame& f : frames) {
        compiled.step(f);
        for (int i = 0; i < compiled.size(); ++i) second.push_back(compiled.potential(i));
    }
    QCOMPARE(second, first);
}

void TestCompiledNetwork::indexOfMapsIds() {
    Network net;
    Neuron n;
    n.id = 7;
    net.addNeuron(n);
    n.id = 3;
    net.addNeuron(n);
    const CompiledNetwork compiled(net, 10.0);
    QCOMPARE(compiled.indexOf(7), 0);
    QCOMPARE(compiled.indexOf(3), 1);
    QCOMPARE(compiled.indexOf(5), -1);
    QCOMPARE(compiled.neuronId(1), 3);
}

void TestCompiledNetwork::emptyNetworkSteps() {
    CompiledNetwork compiled(Network{}, 10.0);
    compiled.step(SensorFrame{});
    QCOMPARE(compiled.size(), 0);
    QCOMPARE(compiled.stepCount(), std::int64_t{1});
    QCOMPARE(compiled.motorSpikes(), (std::array<int, 4>{0, 0, 0, 0}));
}

QTEST_GUILESS_MAIN(TestCompiledNetwork)
#include "tst_compilednetwork.moc"
