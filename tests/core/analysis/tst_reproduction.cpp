// The reproduction batch (`arbib reproduce` without its figures): a tiny experiment writes the
// summary with the documented columns and one row per run, the per-run files, refuses an
// existing output directory unless resumed or forced, and resuming a finished reproduction
// evolves nothing again and gives the same summary.
#include <QTemporaryDir>
#include <QtTest>

#include "analysis/Reproduction.h"
#include "evolution/Fitness.h"
#include "network/NetworkJson.h"
#include "support/ResumeEvidence.h"
#include "util/AtomicFile.h"
#include "util/InputError.h"
#include "world/BuiltinWorlds.h"

using namespace arbib;

namespace {

EvolutionConfig tinyConfig() {
    EvolutionConfig c = presetConfig(ReproductionPreset::Wall);
    c.runs = 2;
    c.generations = 3;
    c.populationSize = 10;
    c.evaluation.steps = 60;
    return c;
}

ReproductionOptions tinyOptions(const QString& dir) {
    ReproductionOptions o;
    o.outDir = dir;
    o.threads = 2;
    o.testSteps = 400;
    o.preset = QStringLiteral("wall");
    return o;
}

QStringList lines(const QString& path) {
    return QString::fromUtf8(readWholeFile(path)).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
}

}  // namespace

class TestReproduction : public QObject {
    Q_OBJECT
private slots:
    void tinyReproductionWritesSummaryAndRunFiles();
    void existingDirectoryRefusedWithoutResumeOrForce();
    void resumeGivesTheSameSummary();
    void phototaxisPresetRewardsBrightness();
    void presetNames();
};

void TestReproduction::tinyReproductionWritesSummaryAndRunFiles() {
    QTemporaryDir tmp;
    QVERIFY(tmp.isValid());
    const QString dir = tmp.filePath(QStringLiteral("out"));
    const EvolutionConfig config = tinyConfig();
    std::vector<ReproductionRunResult> results;
    QVERIFY(runReproduction(config, builtinWorld(config.world), tinyOptions(dir), results));
    QCOMPARE(results.size(), std::size_t(2));

    const QStringList csv = lines(dir + QStringLiteral("/summary.csv"));
    QCOMPARE(csv.size(), 3);
    const QStringList header = csv[0].split(QLatin1Char(','));
    for (const char* col : {"run", "seed", "best_fitness", "behaviour", "neurons_before",
                            "neurons_after", "path_length_m", "near_wall_fraction", "along_wall_m",
                            "coverage", "collision_fraction"}) {
        QVERIFY2(header.contains(QLatin1String(col)), col);
    }
    for (int r = 0; r < 2; ++r) {
        const QStringList row = csv[r + 1].split(QLatin1Char(','));
        QCOMPARE(row.size(), header.size());
        QCOMPARE(row[static_cast<int>(header.indexOf(QStringLiteral("run")))], QString::number(r));
        QCOMPARE(row[static_cast<int>(header.indexOf(QStringLiteral("seed")))],
                 QString::number(runSeed(config, r)));
        QCOMPARE(row[static_cast<int>(header.indexOf(QStringLiteral("behaviour")))],
                 toString(results[static_cast<std::size_t>(r)].report.behaviour));
        const int after =
            row[static_cast<int>(header.indexOf(QStringLiteral("neurons_after")))].toInt();
        const int before =
            row[static_cast<int>(header.indexOf(QStringLiteral("neurons_before")))].toInt();
        QVERIFY(after <= before);
        QCOMPARE(after, results[static_cast<std::size_t>(r)].pruning.neuronsAfter);
        // The best network on file is the last generation's, and the pruned file is its pruning.
        const QString runDir = reproductionRunDirectory(dir, r);
        const Network best = readNetworkFile(runDir + QStringLiteral("/best.json"));
        QCOMPARE(best, readNetworkFile(runDirectory(reproductionEvolutionDirectory(dir), r) +
                                       QStringLiteral("/best-gen-002.json")));
        QCOMPARE(readNetworkFile(runDir + QStringLiteral("/pruned.json")),
                 pruneNetwork(best).network);
        QCOMPARE(lines(runDir + QStringLiteral("/trace.csv"))
                     .filter(QRegularExpression(QStringLiteral("^[0-9]")))
                     .size(),
                 400);
        QVERIFY(QFileInfo::exists(runDir + QStringLiteral("/spikes.csv")));
    }

    const QString md = QString::fromUtf8(readWholeFile(dir + QStringLiteral("/summary.md")));
    const int walls = countBehaviour(results, Behaviour::WallFollowing);
    QVERIFY2(md.contains(QStringLiteral("wall-following in %1 of 2 runs").arg(walls)),
             qPrintable(md));
    QVERIFY(md.contains(configHashString(config)));
    QVERIFY(md.contains(QStringLiteral("| run |")));
}

void TestReproduction::existingDirectoryRefusedWithoutResumeOrForce() {
    QTemporaryDir tmp;
    QVERIFY(tmp.isValid());
    const EvolutionConfig config = tinyConfig();
    const World world = builtinWorld(config.world);
    writeFileAtomically(tmp.filePath(QStringLiteral("something")), "x");
    std::vector<ReproductionRunResult> results;
    QVERIFY_THROWS_EXCEPTION(InputError,
                             runReproduction(config, world, tinyOptions(tmp.path()), results));
    QVERIFY(!QFileInfo::exists(tmp.filePath(QStringLiteral("summary.csv"))));
    ReproductionOptions forced = tinyOptions(tmp.path());
    forced.force = true;
    QVERIFY(runReproduction(config, world, forced, results));
    QVERIFY(QFileInfo::exists(tmp.filePath(QStringLiteral("summary.csv"))));
    // --force removes only what a reproduction writes.
    QVERIFY(QFileInfo::exists(tmp.filePath(QStringLiteral("something"))));
    QVERIFY_THROWS_EXCEPTION(InputError,
                             runReproduction(config, world, tinyOptions(tmp.path()), results));
}

void TestReproduction::resumeGivesTheSameSummary() {
    QTemporaryDir tmp;
    QVERIFY(tmp.isValid());
    const EvolutionConfig config = tinyConfig();
    const World world = builtinWorld(config.world);
    std::vector<ReproductionRunResult> results;
    QVERIFY(runReproduction(config, world, tinyOptions(tmp.path()), results));
    const QByteArray first = readWholeFile(tmp.filePath(QStringLiteral("summary.csv")));
    const testsupport::ResumeEvidence evolved(reproductionEvolutionDirectory(tmp.path()));
    QVERIFY(evolved.finished());
    ReproductionOptions resumed = tinyOptions(tmp.path());
    resumed.resume = true;
    std::map<int, int> firstEvolved;  // run -> first generation evolved by the resume
    QVERIFY(runReproduction(
        config, world, resumed, results, nullptr, [&](const ReproductionProgress& p) {
            if (p.stage == ReproductionProgress::Stage::Evolution)
                firstEvolved.try_emplace(p.evolution.run, p.evolution.stats.generation);
        }));
    const QString wrong = evolved.problems(firstEvolved);
    QVERIFY2(wrong.isEmpty(), qPrintable(wrong));
    QCOMPARE(readWholeFile(tmp.filePath(QStringLiteral("summary.csv"))), first);
    // Resuming with another configuration is refused.
    EvolutionConfig other = config;
    other.seed = 99;
    QVERIFY_THROWS_EXCEPTION(InputError, runReproduction(other, world, resumed, results));
}

void TestReproduction::phototaxisPresetRewardsBrightness() {
    const EvolutionConfig c = presetConfig(ReproductionPreset::Phototaxis);
    QCOMPARE(c.world, QStringLiteral("lamps"));
    Accumulator bright, dark;
    SensorFrame b, d;
    b.light.fill(50.0);   // raw light is low when bright
    d.light.fill(500.0);  // and high in the dark
    bright.add(b, {0, 0, 0, 0});
    dark.add(d, {0, 0, 0, 0});
    QVERIFY(bright.scaledValue(c.evaluation.k) > dark.scaledValue(c.evaluation.k));
    // The wall preset ignores light.
    const EvolutionConfig w = presetConfig(ReproductionPreset::Wall);
    QCOMPARE(bright.scaledValue(w.evaluation.k), dark.scaledValue(w.evaluation.k));
    // The wall preset is the defaults with selection by rank and parsimony pressure on
    // redundant neurons; the others keep the shift and no parsimony.
    EvolutionConfig expected;
    expected.selection = SelectionScaling::Rank;
    expected.redundancyPenalty = 0.1;
    QCOMPARE(w, expected);
    QVERIFY(c.selection == SelectionScaling::Shift);
    QVERIFY(presetConfig(ReproductionPreset::Paper).selection == SelectionScaling::Shift);
    QCOMPARE(c.redundancyPenalty, 0.0);
    QCOMPARE(presetConfig(ReproductionPreset::Paper).redundancyPenalty, 0.0);
}

void TestReproduction::presetNames() {
    ReproductionPreset p = ReproductionPreset::Wall;
    QVERIFY(reproductionPresetFromString(QStringLiteral("phototaxis"), p));
    QVERIFY(p == ReproductionPreset::Phototaxis);
    QCOMPARE(toString(p), QStringLiteral("phototaxis"));
    QVERIFY(!reproductionPresetFromString(QStringLiteral("walls"), p));
    QVERIFY(p == ReproductionPreset::Phototaxis);
}

QTEST_GUILESS_MAIN(TestReproduction)
#include "tst_reproduction.moc"
