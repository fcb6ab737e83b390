// Whole evolutionary runs: determinism across thread counts, resume after an interruption (it
// continues from the checkpoint and leaves the earlier generations' files alone), the output
// directory policy, that selection actually improves fitness, and that parsimony pressure
// shrinks the genomes.
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>

#include "evolution/EvolutionJob.h"
#include "evolution/EvolutionRun.h"
#include "evolution/Fitness.h"
#include "network/Pruning.h"
#include "support/ResumeEvidence.h"
#include "util/InputError.h"
#include "world/BuiltinWorlds.h"

using namespace arbib;
using arbib::testsupport::ResumeEvidence;

class TestEvolutionRun : public QObject {
    Q_OBJECT
private slots:
    void sameResultForOneAndTwoThreads_data();
    void sameResultForOneAndTwoThreads();
    void checkpointRoundTrip();
    void resumeEqualsUninterruptedRun_data();
    void resumeEqualsUninterruptedRun();
    void existingDirectoryIsRefused();
    void resumingAFinishedJobEvaluatesNothing();
    void smallEvolutionImprovesFitness();
    void sizePenaltyShrinksTheGenomes();
    void redundancyPenaltyRemovesRedundantNeurons();
};

namespace {

EvolutionConfig smallConfig() {
    EvolutionConfig c;
    c.populationSize = 12;
    c.generations = 5;
    c.runs = 1;
    c.seed = 2024;
    c.evaluation.steps = 150;
    c.evaluation.trials = 2;
    return c;
}

/// The last generation of a 20 x 12 rank-selected run of smallConfig() with the given
/// parsimony pressure.
struct LastGeneration {
    std::vector<Network> population;
    std::vector<double> scores;
    GenerationStats stats;
};
LastGeneration parsimonyRun(double sizePenalty, double redundancyPenalty) {
    EvolutionConfig c = smallConfig();
    c.populationSize = 20;
    c.generations = 12;
    c.selection = SelectionScaling::Rank;
    c.sizePenalty = sizePenalty;
    c.redundancyPenalty = redundancyPenalty;
    const World world = builtinWorld(QStringLiteral("arena"));
    EvolutionRun run(c, world, 0);
    while (!run.finished()) {
        if (!run.runGeneration())
            return {};
    }
    return {run.population(), run.scores(), run.lastStats()};
}

QByteArray readFile(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

/// stats.csv without the wall-time column (the one figure that is not reproducible).
QByteArray statsWithoutWallTime(const QString& path) {
    QByteArray out;
    for (const QByteArray& line : readFile(path).split('\n')) {
        if (line.startsWith('#') || line.isEmpty()) {
            out += line + '\n';
        } else {
            out += line.left(line.lastIndexOf(',')) + '\n';
        }
    }
    return out;
}

/// Every file of the job, stats.csv without wall time, keyed by relative path.
QMap<QString, QByteArray> jobFiles(const QString& dir) {
    QMap<QString, QByteArray> files;
    QDir root(dir);
    const QStringList runs = root.entryList({QStringLiteral("run-*")}, QDir::Dirs);
    files.insert(QStringLiteral("config.json"),
                 readFile(root.filePath(QStringLiteral("config.json"))));
    for (const QString& r : runs) {
        QDir rd(root.filePath(r));
        for (const QString& f : rd.entryList(QDir::Files)) {
            const QString path = rd.filePath(f);
            files.insert(r + QLatin1Char('/') + f, f == QLatin1String("stats.csv")
                                                       ? statsWithoutWallTime(path)
                                                       : readFile(path));
        }
    }
    return files;
}

/// Resumes the job in `dir` and returns what it did wrong by ResumeEvidence (empty when every
/// run continued from its checkpoint and the earlier files were left alone).
QString resumeProblems(const EvolutionConfig& c, const World& world, const QString& dir,
                       int threads, std::atomic<bool>* cancel = nullptr) {
    const ResumeEvidence before(dir);
    std::map<int, int> first;
    const JobOutcome outcome = runEvolutionJob(
        c, world, {dir, threads, true, false}, cancel,
        [&](const EvolutionProgress& p) { first.try_emplace(p.run, p.stats.generation); });
    if (outcome != JobOutcome::Finished)
        return QStringLiteral("the resumed job did not finish");
    return before.problems(first);
}

}  // namespace

void TestEvolutionRun::sameResultForOneAndTwoThreads_data() {
    QTest::addColumn<int>("learning");
    QTest::newRow("learning off") << int(LearningMode::Off);
    QTest::newRow("baldwinian") << int(LearningMode::Baldwinian);
    QTest::newRow("lamarckian") << int(LearningMode::Lamarckian);
}

void TestEvolutionRun::sameResultForOneAndTwoThreads() {
    QFETCH(int, learning);
    const World world = builtinWorld(QStringLiteral("arena"));
    QTemporaryDir one, two;
    EvolutionJobOptions o1{one.path(), 1, false, true};
    EvolutionJobOptions o2{two.path(), 2, false, true};
    EvolutionConfig c = smallConfig();
    c.evaluation.learning = LearningMode(learning);
    c.runs = 2;
    c.generations = 3;
    QVERIFY(runEvolutionJob(c, world, o1) == JobOutcome::Finished);
    QVERIFY(runEvolutionJob(c, world, o2) == JobOutcome::Finished);
    const auto a = jobFiles(one.path()), b = jobFiles(two.path());
    QCOMPARE(a.keys(), b.keys());
    QVERIFY(a.contains(QStringLiteral("run-01/best-gen-002.json")));
    for (const QString& k : a.keys()) QVERIFY2(a[k] == b[k], qPrintable(k));
    // The statistics file: preamble, header, one row per generation.
    const QList<QByteArray> lines =
        readFile(one.filePath(QStringLiteral("run-00/stats.csv"))).split('\n');
    QVERIFY(lines[0].startsWith('#'));
    QVERIFY(lines[1].contains("config_hash=" + configHashString(c).toLatin1()));
    QCOMPARE(QString::fromLatin1(lines[2]), statsCsvHeader());
    QVERIFY(lines[5].startsWith("2,"));
    // With learning, the genomes do carry plastic synapses (the comparison covered them).
    const QByteArray best = a[QStringLiteral("run-01/best-gen-002.json")];
    QCOMPARE(best.contains("\"plastic\""), c.evaluation.learning != LearningMode::Off);
}

void TestEvolutionRun::checkpointRoundTrip() {
    const World world = builtinWorld(QStringLiteral("arena"));
    EvolutionConfig c = smallConfig();
    c.generations = 2;
    EvolutionRun run(c, world, 0);
    QVERIFY(run.runGeneration());
    const EvolutionCheckpoint cp = run.checkpoint();
    const QByteArray bytes = checkpointToJson(cp);
    const EvolutionCheckpoint back = parseCheckpoint(bytes, QStringLiteral("cp.json"));
    QVERIFY(back.config == cp.config);
    QCOMPARE(back.generation, 0);
    QCOMPARE(back.scores, cp.scores);
    QCOMPARE(back.bestSoFar, cp.bestSoFar);
    QCOMPARE(back.population.size(), cp.population.size());
    for (std::size_t i = 0; i < cp.population.size(); ++i)
        QVERIFY(back.population[i] == cp.population[i]);
    QCOMPARE(checkpointToJson(back), bytes);

    // Continuing from the parsed checkpoint equals continuing the original.
    EvolutionRun resumed(back, world);
    QVERIFY(run.runGeneration());
    QVERIFY(resumed.runGeneration());
    QVERIFY(run.lastStats() == resumed.lastStats());
    QCOMPARE(checkpointToJson(run.checkpoint()), checkpointToJson(resumed.checkpoint()));

    try {
        parseCheckpoint(bytes.left(bytes.size() / 2), QStringLiteral("cut.json"));
        QFAIL("a truncated checkpoint was accepted");
    } catch (const InputError& e) {
        QVERIFY(e.message().startsWith(QStringLiteral("cut.json")));
    }
}

void TestEvolutionRun::resumeEqualsUninterruptedRun_data() {
    QTest::addColumn<int>("stopAfterRun");
    QTest::addColumn<int>("stopAfterGeneration");
    QTest::addColumn<bool>("orphanRow");  // a row written after the last checkpoint (kill -9)
    QTest::addColumn<int>("learning");
    QTest::newRow("first run, generation 1") << 0 << 1 << false << int(LearningMode::Off);
    QTest::newRow("second run, generation 0, row after checkpoint")
        << 1 << 0 << true << int(LearningMode::Off);
    QTest::newRow("first run, generation 3") << 0 << 3 << true << int(LearningMode::Off);
    QTest::newRow("lamarckian, first run, generation 2")
        << 0 << 2 << true << int(LearningMode::Lamarckian);
    QTest::newRow("baldwinian, second run, generation 1")
        << 1 << 1 << false << int(LearningMode::Baldwinian);
}

void TestEvolutionRun::resumeEqualsUninterruptedRun() {
    QFETCH(int, stopAfterRun);
    QFETCH(int, stopAfterGeneration);
    QFETCH(bool, orphanRow);
    QFETCH(int, learning);
    const World world = builtinWorld(QStringLiteral("arena"));
    EvolutionConfig c = smallConfig();
    c.runs = 2;
    c.evaluation.learning = LearningMode(learning);
    QTemporaryDir whole, parts;
    QVERIFY(runEvolutionJob(c, world, {whole.path(), 2, false, false}) == JobOutcome::Finished);

    std::atomic<bool> cancel{false};
    const auto stopper = [&](const EvolutionProgress& p) {
        if (p.run == stopAfterRun && p.stats.generation == stopAfterGeneration)
            cancel = true;
    };
    QVERIFY(runEvolutionJob(c, world, {parts.path(), 2, false, false}, &cancel, stopper) ==
            JobOutcome::Cancelled);
    const QString stats = runDirectory(parts.path(), stopAfterRun) + QStringLiteral("/stats.csv");
    if (orphanRow) {
        QFile f(stats);
        QVERIFY(f.open(QIODevice::Append));
        f.write(QByteArray::number(stopAfterGeneration + 1) + ",999,1,1,1,1,0,1,4,0,0,0.1\n");
    }
    cancel = false;
    const ResumeEvidence saved(parts.path());
    QCOMPARE(saved.checkpointGeneration(stopAfterRun), stopAfterGeneration);
    QVERIFY(saved.stampedCount() >= stopAfterGeneration + 1);
    const QString wrong = resumeProblems(c, world, parts.path(), 1, &cancel);
    QVERIFY2(wrong.isEmpty(), qPrintable(wrong));
    const auto a = jobFiles(whole.path()), b = jobFiles(parts.path());
    QCOMPARE(a.keys(), b.keys());
    for (const QString& k : a.keys()) QVERIFY2(a[k] == b[k], qPrintable(k));
}

void TestEvolutionRun::existingDirectoryIsRefused() {
    const World world = builtinWorld(QStringLiteral("arena"));
    EvolutionConfig c = smallConfig();
    c.generations = 1;
    c.populationSize = 4;
    c.evaluation.steps = 20;
    QTemporaryDir dir;
    QVERIFY(runEvolutionJob(c, world, {dir.path(), 1, false, false}) == JobOutcome::Finished);
    QVERIFY_THROWS_EXCEPTION(InputError, runEvolutionJob(c, world, {dir.path(), 1, false, false}));
    EvolutionConfig other = c;
    other.seed = 5;
    QVERIFY_THROWS_EXCEPTION(InputError,
                             runEvolutionJob(other, world, {dir.path(), 1, true, false}));
    // --force starts again.
    QVERIFY(runEvolutionJob(other, world, {dir.path(), 1, false, true}) == JobOutcome::Finished);
    QCOMPARE(readEvolutionConfigFile(dir.filePath(QStringLiteral("config.json"))).seed,
             std::uint64_t(5));
}

void TestEvolutionRun::resumingAFinishedJobEvaluatesNothing() {
    const World world = builtinWorld(QStringLiteral("arena"));
    EvolutionConfig c = smallConfig();
    c.runs = 2;
    c.generations = 2;
    QTemporaryDir dir;
    QVERIFY(runEvolutionJob(c, world, {dir.path(), 2, false, false}) == JobOutcome::Finished);
    const auto before = jobFiles(dir.path());
    const ResumeEvidence finished(dir.path());
    QVERIFY(finished.finished());
    QCOMPARE(finished.stampedCount(), 2 * (2 + 1));  // best-gen-000, -001 and the checkpoint
    // No progress report (no generation evaluated), no file written again, the same job.
    const QString wrong = resumeProblems(c, world, dir.path(), 2);
    QVERIFY2(wrong.isEmpty(), qPrintable(wrong));
    QCOMPARE(jobFiles(dir.path()), before);
}

void TestEvolutionRun::smallEvolutionImprovesFitness() {
    const World world = builtinWorld(QStringLiteral("arena"));
    EvolutionConfig c;
    c.populationSize = 20;
    c.generations = 10;
    c.seed = 1;
    c.evaluation.steps = 300;
    c.evaluation.trials = 2;
    c.evaluation.startPoses = StartPoses::Random;
    EvolutionRun run(c, world, 0);
    std::vector<GenerationStats> history;
    std::vector<Network> initial;
    while (!run.finished()) {
        QVERIFY(run.runGeneration());
        if (initial.empty())
            initial = run.population();
        history.push_back(run.lastStats());
        QCOMPARE(static_cast<int>(run.population().size()), c.populationSize);
    }
    QCOMPARE(history.size(), std::size_t(10));
    QCOMPARE(history.back().evaluations, std::int64_t(200));
    QVERIFY(history.back().bestSoFar > history.front().best);

    // Generations see different start poses and noise, so their statistics are not directly
    // comparable. Re-evaluate the initial and the final population under the same fixed
    // conditions (8 poses, the same seeds): selection must have raised both the best and
    // the mean. (Seeds 1-8 tried: the mean rose by 0.6-1.5 in every one; the best rose in
    // 7 of 8, seed 7 losing a lucky initial individual to evaluation noise.)
    EvaluationParams fixed = c.evaluation;
    fixed.trials = 8;
    Rng poseRng(99);
    const std::vector<Pose> starts = startPosesFor(world, fixed, poseRng);
    auto score = [&](const std::vector<Network>& pop, double& best, double& mean) {
        best = -1e300;
        mean = 0.0;
        for (std::size_t i = 0; i < pop.size(); ++i) {
            const double a = evaluateNetwork(world, pop[i], fixed, starts, 1000 + i);
            best = std::max(best, a);
            mean += a / static_cast<double>(pop.size());
        }
    };
    double best0 = 0, mean0 = 0, best9 = 0, mean9 = 0;
    score(initial, best0, mean0);
    score(run.population(), best9, mean9);
    qInfo("fixed conditions: initial best %.3f mean %.3f, final best %.3f mean %.3f", best0, mean0,
          best9, mean9);
    QVERIFY(best9 > best0);
    QVERIFY(mean9 > mean0 + 0.25);
}

void TestEvolutionRun::sizePenaltyShrinksTheGenomes() {
    // The same run with and without parsimony pressure. At 1 fitness unit per non-motor neuron
    // (the largest allowed) size outweighs any difference of a_j in 150-step evaluations, so
    // selection must shrink the genomes; the reported statistics stay raw a_j.
    const LastGeneration free = parsimonyRun(0.0, 0.0);
    const LastGeneration penalised = parsimonyRun(1.0, 0.0);
    for (const LastGeneration* g : {&free, &penalised}) {
        QCOMPARE(g->stats.best, *std::max_element(g->scores.begin(), g->scores.end()));
    }
    qInfo("mean neurons (motor included) at the last generation: %.2f free, %.2f penalised",
          free.stats.meanNeurons, penalised.stats.meanNeurons);
    // The four motor neurons are never removed; what is above them must at least halve.
    QVERIFY2(penalised.stats.meanNeurons - 4.0 < 0.5 * (free.stats.meanNeurons - 4.0),
             qPrintable(QString::number(penalised.stats.meanNeurons)));
}

void TestEvolutionRun::redundancyPenaltyRemovesRedundantNeurons() {
    // Parsimony pressure on the neurons pruning removes only: at 1 fitness unit each, the last
    // generation must hold at most half the redundant neurons of the same run without it.
    auto meanRedundant = [](const LastGeneration& g) {
        double sum = 0.0;
        for (const Network& net : g.population)
            sum += static_cast<double>(pruneNetwork(net).removed.size());
        return sum / static_cast<double>(g.population.size());
    };
    const double free = meanRedundant(parsimonyRun(0.0, 0.0));
    const double penalised = meanRedundant(parsimonyRun(0.0, 1.0));
    qInfo("mean redundant neurons at the last generation: %.2f free, %.2f penalised", free,
          penalised);
    QVERIFY(free > 0.0);
    QVERIFY2(penalised <= 0.5 * free, qPrintable(QString::number(penalised)));
}

QTEST_GUILESS_MAIN(TestEvolutionRun)
#include "tst_evolutionrun.moc"
