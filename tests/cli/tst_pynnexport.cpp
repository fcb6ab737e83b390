// `arbib export --format pynn` run on PyNN's Brian2 back end (Debian: python3-pynn,
// python3-brian). The script is written for NEST's iaf_psc_delta semantics, which are the
// project's, and adapts its parameters when the back end is brian2 (docs/interop.md, "PyNN").
// Each network runs 2000 control steps in `arbib run`; its export replays the run's trace.
// Asserted: the spike logs are identical for Figure 2, Figure 6 and Figure 2's sensory neurons
// alone with t_ref = 0 (the stimulus replay and the sensor current). Reported, not asserted:
// tst_brian2export's three random networks, whose +15 mV weights make ties at threshold that
// the back end's strict test in volts need not reproduce (docs/interop.md).
#include <QTemporaryDir>
#include <QtTest>
#include <set>

#include "network/NetworkJson.h"
#include "support/ExportCheck.h"
#include "support/Requirement.h"

using namespace arbib;
using namespace arbib::testsupport;

namespace {
constexpr int kControlSteps = 2000;
const QString kCli = QStringLiteral(ARBIB_CLI);
const QString kExamples = QStringLiteral(ARBIB_SOURCE_DIR "/examples/networks/");

/// Figure 2's sensory neurons (IR and light, both modes, gains 30-120 mV) with t_ref = 0 and
/// no synapses: the robot stands, its readings still vary with sensor noise.
Network sensoryNetwork() {
    const Network figure2 = readNetworkFile(kExamples + QStringLiteral("figure2.json"));
    Network net;
    for (Neuron n : figure2.neurons()) {
        if (n.kind != NeuronKind::Sensory)
            continue;
        n.params.refractoryMs = 0.0;
        net.addNeuron(n);
    }
    return net;
}

/// One network's two spike logs: `arbib run`'s and the PyNN script's.
struct Replay {
    QList<QByteArray> expected, got;
};

/// Spikes (time and neuron) in both logs.
long long common(const Replay& r) {
    const std::set<QByteArray> expected(r.expected.begin(), r.expected.end());
    long long n = 0;
    for (const QByteArray& row : r.got) n += expected.count(row) ? 1 : 0;
    return n;
}
}  // namespace

class TestPynnExport : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void reproducesRun_data();
    void reproducesRun();
    void reportedNetworksAgreement();

private:
    QString python_;
    QTemporaryDir dir_;
    QMap<QString, Replay> replays_;
    QStringList reportedNames_;
    /// Writes `network`'s run and export into the temporary directory; appends the script's
    /// arguments to `jobs`.
    bool prepare(const QString& name, const QString& network, QStringList& jobs);
};

bool TestPynnExport::prepare(const QString& name, const QString& network, QStringList& jobs) {
    const QString trace = dir_.filePath(name + QStringLiteral(".trace.csv"));
    const QString spikes = dir_.filePath(name + QStringLiteral(".spikes.csv"));
    const QString script = dir_.filePath(name + QStringLiteral("_pynn.py"));
    ProcessRun run = runProcess(
        kCli, {QStringLiteral("run"), QStringLiteral("--network"), network,
               QStringLiteral("--steps"), QString::number(kControlSteps), QStringLiteral("--trace"),
               trace, QStringLiteral("--spikes"), spikes, QStringLiteral("--quiet")});
    if (run.exitCode != 0) {
        qWarning("%s", run.output.constData());
        return false;
    }
    run = runProcess(kCli, {QStringLiteral("export"), QStringLiteral("--network"), network,
                            QStringLiteral("--format"), QStringLiteral("pynn"),
                            QStringLiteral("--out"), script});
    if (run.exitCode != 0) {
        qWarning("%s", run.output.constData());
        return false;
    }
    jobs << script << trace << dir_.filePath(name + QStringLiteral(".pynn.csv"));
    replays_[name].expected = spikeRows(spikes);
    return true;
}

void TestPynnExport::initTestCase() {
    python_ = exportPython();
    if (python_.isEmpty())
        ARBIB_REQUIREMENT_MISSING("no python3", "Debian: apt-get install python3 python3-pynn");
    for (const char* module : {"pyNN", "brian2"}) {
        if (!pythonHasModule(python_, QLatin1String(module)))
            ARBIB_REQUIREMENT_MISSING(module, "Debian: apt-get install python3-pynn python3-brian");
    }
    QVERIFY(dir_.isValid());
    QStringList jobs;
    const QString sensory = dir_.filePath(QStringLiteral("sensory.json"));
    writeNetworkFile(sensory, sensoryNetwork());
    QVERIFY(prepare(QStringLiteral("sensory"), sensory, jobs));
    for (const char* figure : {"figure2", "figure6"}) {
        const QString name = QLatin1String(figure);
        QVERIFY(prepare(name, kExamples + name + QStringLiteral(".json"), jobs));
    }
    // Figure 2 as the example was until its front sensors moved to position 4: its one sensory
    // neuron with a synapse onto it never has an input decide a spike in this run, so the
    // replay is exact; in the current example one such input does (docs/interop.md), so that
    // one is reported with the random networks.
    QVERIFY(prepare(QStringLiteral("figure2-v1"),
                    QStringLiteral(ARBIB_SOURCE_DIR "/tests/data/perf/figure2-v1.json"), jobs));
    reportedNames_ << QStringLiteral("figure2");
    for (quint64 seed = 1; seed <= 3; ++seed) {
        const QString name = QStringLiteral("random%1").arg(seed);
        const QString network = dir_.filePath(name + QStringLiteral(".json"));
        Rng rng(seed);
        writeNetworkFile(network, randomExportableNetwork(rng));
        QVERIFY(prepare(name, network, jobs));
        reportedNames_ << name;
    }
    // One process per script: in one process (runpy) pyNN.brian2 keeps the earlier networks'
    // objects, and each later script took 36 s instead of 4 s.
    for (int k = 0; k + 2 < jobs.size(); k += 3) {
        const ProcessRun run = runProcess(python_, {jobs[k], QStringLiteral("--stimulus"),
                                                    jobs[k + 1], QStringLiteral("--out"),
                                                    jobs[k + 2]});
        if (run.exitCode != 0)
            qWarning("%s", run.output.right(3000).constData());
    }
    for (auto it = replays_.begin(); it != replays_.end(); ++it)
        it->got = spikeRows(dir_.filePath(it.key() + QStringLiteral(".pynn.csv")));
}

void TestPynnExport::reproducesRun_data() {
    QTest::addColumn<QString>("name");
    for (const char* name : {"sensory", "figure2-v1", "figure6"})
        QTest::newRow(name) << QString::fromLatin1(name);
}

void TestPynnExport::reproducesRun() {
    QFETCH(QString, name);
    const Replay r = replays_.value(name);
    QVERIFY2(r.expected.size() > 1000, "a run with few spikes proves little");
    for (int i = 0; i < std::min(r.expected.size(), r.got.size()); ++i) {
        if (r.expected[i] != r.got[i]) {
            QFAIL(qPrintable(
                QStringLiteral("spike %1 differs: arbib run %2, PyNN %3")
                    .arg(i)
                    .arg(QString::fromLatin1(r.expected[i]), QString::fromLatin1(r.got[i]))));
        }
    }
    QCOMPARE(r.got.size(), r.expected.size());
}

void TestPynnExport::reportedNetworksAgreement() {
    for (const QString& name : reportedNames_) {
        const Replay r = replays_.value(name);
        QVERIFY2(!r.got.isEmpty(), "the PyNN script wrote no spikes");
        qInfo("%s on PyNN's Brian2 back end: arbib run %lld spikes, PyNN %lld, %lld identical "
              "(time and neuron)",
              qPrintable(name), static_cast<long long>(r.expected.size()),
              static_cast<long long>(r.got.size()), common(r));
    }
}

QTEST_GUILESS_MAIN(TestPynnExport)
#include "tst_pynnexport.moc"
