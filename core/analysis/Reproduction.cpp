#include "analysis/Reproduction.h"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QLocale>
#include <QRegularExpression>
#include <algorithm>
#include <cmath>
#include <map>

#include "evolution/EvolutionRun.h"
#include "evolution/Fitness.h"
#include "network/NetworkJson.h"
#include "sim/TraceIO.h"
#include "util/AtomicFile.h"
#include "util/InputError.h"

namespace arbib {

namespace {

QString num(double x, int digits = 4) {
    return QString::number(x, 'g', digits);
}

QString exact(double x) {
    return QString::number(x, 'g', QLocale::FloatingPointShortest);
}

double median(std::vector<int> v) {
    if (v.empty())
        return 0.0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// Removes what an earlier reproduction wrote into outDir, apart from the evolution job, which
/// runEvolutionJob clears itself.
void clearReproduction(const QString& outDir) {
    const QDir dir(outDir);
    for (const QString& sub : {QStringLiteral("runs"), QStringLiteral("figures")}) {
        QDir d(dir.filePath(sub));
        if (d.exists() && !d.removeRecursively())
            throw InputError(d.path(),
                             QCoreApplication::translate("arbib::Reproduction",
                                                         "cannot remove the earlier results"));
    }
    QFile::remove(dir.filePath(QStringLiteral("summary.csv")));
    QFile::remove(dir.filePath(QStringLiteral("summary.md")));
}

}  // namespace

QString toString(ReproductionPreset p) {
    switch (p) {
        case ReproductionPreset::Phototaxis:
            return QStringLiteral("phototaxis");
        case ReproductionPreset::Paper:
            return QStringLiteral("paper");
        case ReproductionPreset::Wall:
            break;
    }
    return QStringLiteral("wall");
}

bool reproductionPresetFromString(const QString& name, ReproductionPreset& out) {
    if (name == QLatin1String("wall")) {
        out = ReproductionPreset::Wall;
        return true;
    }
    if (name == QLatin1String("phototaxis")) {
        out = ReproductionPreset::Phototaxis;
        return true;
    }
    if (name == QLatin1String("paper")) {
        out = ReproductionPreset::Paper;
        return true;
    }
    return false;
}

std::array<double, 20> paperCoefficients() {
    std::array<double, 20> k{};
    for (std::size_t i = 0; i < 8; ++i) k[i] = kPaperIrCoefficient;
    k[16] = 1.0;
    k[17] = -1.0;
    k[18] = 1.0;
    k[19] = -1.0;
    return k;
}

EvolutionConfig presetConfig(ReproductionPreset p) {
    EvolutionConfig c;
    if (p == ReproductionPreset::Wall) {
        // Rank: 23 low-contact followers of 30 over seeds 1-3, against 15 under the shift.
        c.selection = SelectionScaling::Rank;
        // Parsimony on redundant neurons: median 8.5-10.5 non-motor neurons before pruning over
        // seeds 1-5, against 16.5-20.5 without (docs/reproduction.md, "Fifth round").
        c.redundancyPenalty = 0.1;
    }
    if (p == ReproductionPreset::Phototaxis) {
        c.world = QStringLiteral("lamps");
        for (std::size_t i = 8; i < 16; ++i) c.evaluation.k[i] = kPhototaxisLightCoefficient;
    }
    if (p == ReproductionPreset::Paper) {
        c.evaluation.k = paperCoefficients();
        c.evaluation.contactCoefficient = 0.0;
    }
    return c;
}

QString reproductionRunDirectory(const QString& outDir, int run) {
    return QDir(outDir).filePath(QStringLiteral("runs/run-%1").arg(run, 2, 10, QLatin1Char('0')));
}

QString reproductionEvolutionDirectory(const QString& outDir) {
    return QDir(outDir).filePath(QStringLiteral("evolution"));
}

FitnessHistory readFitnessHistory(const QString& statsPath) {
    const QStringList lines = QString::fromUtf8(readWholeFile(statsPath)).split(QLatin1Char('\n'));
    FitnessHistory h;
    int colGen = -1, colBest = -1, colMean = -1;
    for (int i = 0; i < lines.size(); ++i) {
        const QString& line = lines[i];
        if (line.isEmpty() || line.startsWith(QLatin1Char('#')))
            continue;
        const QStringList f = line.split(QLatin1Char(','));
        if (colGen < 0) {
            colGen = static_cast<int>(f.indexOf(QStringLiteral("generation")));
            colBest = static_cast<int>(f.indexOf(QStringLiteral("best")));
            colMean = static_cast<int>(f.indexOf(QStringLiteral("mean")));
            if (colGen < 0 || colBest < 0 || colMean < 0) {
                throw InputError(statsPath,
                                 QCoreApplication::translate("arbib::Reproduction",
                                                             "line %1: expected a header with "
                                                             "generation, best and mean")
                                     .arg(i + 1));
            }
            continue;
        }
        bool ok[3] = {false, false, false};
        const int maxCol = std::max({colGen, colBest, colMean});
        if (f.size() > maxCol) {
            h.generation.push_back(f[colGen].toInt(&ok[0]));
            h.best.push_back(f[colBest].toDouble(&ok[1]));
            h.mean.push_back(f[colMean].toDouble(&ok[2]));
        }
        if (!ok[0] || !ok[1] || !ok[2]) {
            throw InputError(statsPath, QCoreApplication::translate(
                                            "arbib::Reproduction",
                                            "line %1: expected numbers in the generation, best "
                                            "and mean columns")
                                            .arg(i + 1));
        }
    }
    return h;
}

std::vector<RobustnessTrial> robustnessTrials(const World& world) {
    const double w = world.width, h = world.height;
    const double lo = 0.15, hi = 0.85;
    auto towardsCentre = [&](double x, double y) {
        return Pose{x, y, std::atan2(0.5 * h - y, 0.5 * w - x)};
    };
    std::vector<RobustnessTrial> trials(5);
    trials[0].name = QStringLiteral("centre");
    trials[0].start = {0.5 * w, 0.5 * h, 0.0};
    trials[1].name = QStringLiteral("lower_left");
    trials[1].start = towardsCentre(lo * w, lo * h);
    trials[2].name = QStringLiteral("upper_left");
    trials[2].start = towardsCentre(lo * w, hi * h);
    trials[3].name = QStringLiteral("upper_right");
    trials[3].start = towardsCentre(hi * w, hi * h);
    trials[4].name = QStringLiteral("khepera2");
    trials[4].start = world.robotStart;
    trials[4].kheperaII = true;
    return trials;
}

Behaviour targetBehaviour(const World& world) {
    for (const WorldObject& o : world.objects) {
        if (o.kind == ObjectKind::Lamp && o.lampOn)
            return Behaviour::Phototaxis;
    }
    return Behaviour::WallFollowing;
}

namespace {

/// The classification rules for the body simulated (its radius: the gap to a wall is the body's).
BehaviourRules rulesFor(const SimulationParams& params) {
    BehaviourRules rules;
    rules.robotRadiusM = params.robot.radius;
    return rules;
}

/// The behaviour and contact fraction of `net` run for `steps` from trial.start.
void runRobustnessTrial(const EvolutionConfig& config, const World& world, std::uint64_t seed,
                        const Network& net, int steps, RobustnessTrial& trial) {
    SimulationParams params = evaluationSimulationParams(config.evaluation, seed);
    if (trial.kheperaII)
        params.robot.irModel = IrModel::KheperaII;
    Simulation sim(world, net, params);
    sim.setPose(trial.start);
    std::vector<StepRecord> trace;
    trace.reserve(static_cast<std::size_t>(steps));
    for (int i = 0; i < steps; ++i) {
        sim.step();
        trace.push_back(sim.lastRecord());
    }
    const BehaviourReport report = classifyBehaviour(trace, world, rulesFor(params));
    trial.behaviour = report.behaviour;
    trial.collisionFraction = report.measures.collisionFraction;
}

}  // namespace

ReproductionRunResult testBestNetwork(const EvolutionConfig& config, const World& world, int run,
                                      const Network& best, int steps) {
    ReproductionRunResult r;
    r.run = run;
    r.seed = runSeed(config, run);
    r.best = best;
    const SimulationParams params = evaluationSimulationParams(config.evaluation, r.seed);
    Simulation sim(world, best, params);
    r.trace.reserve(static_cast<std::size_t>(steps));
    for (int i = 0; i < steps; ++i) {
        sim.step();
        r.trace.push_back(sim.lastRecord());
        r.spikes.insert(r.spikes.end(), sim.lastSpikes().begin(), sim.lastSpikes().end());
    }
    r.report = classifyBehaviour(r.trace, world, rulesFor(params));
    r.pruning = pruneNetwork(best);
    r.robustness = robustnessTrials(world);
    for (RobustnessTrial& t : r.robustness)
        runRobustnessTrial(config, world, r.seed, best, steps, t);
    return r;
}

void writeRunFiles(const QString& outDir, const ReproductionRunResult& r,
                   const QStringList& comments) {
    const QDir dir(reproductionRunDirectory(outDir, r.run));
    if (!QDir().mkpath(dir.path()))
        throw InputError(dir.path(), QCoreApplication::translate("arbib::Reproduction",
                                                                 "cannot create the directory"));
    writeNetworkFile(dir.filePath(QStringLiteral("best.json")), r.best);
    writeNetworkFile(dir.filePath(QStringLiteral("pruned.json")), r.pruning.network);
    TraceWriter trace(dir.filePath(QStringLiteral("trace.csv")), comments);
    for (const StepRecord& s : r.trace) trace.append(s);
    trace.finish();
    SpikeWriter spikes(dir.filePath(QStringLiteral("spikes.csv")), comments);
    spikes.append(r.spikes);
    spikes.finish();
}

int countBehaviour(const std::vector<ReproductionRunResult>& results, Behaviour b) {
    return static_cast<int>(std::count_if(results.begin(), results.end(),
                                          [b](const auto& r) { return r.report.behaviour == b; }));
}

QString summaryCsvHeader() {
    return QStringLiteral(
        "run,seed,best_fitness,best_so_far,behaviour,neurons_before,neurons_after,"
        "synapses_before,synapses_after,path_length_m,mean_speed_mps,extent_m,"
        "near_wall_fraction,along_wall_m,coverage,total_turn_rad,collision_fraction,"
        "final_lamp_distance_m,behaviour_centre,behaviour_lower_left,behaviour_upper_left,"
        "behaviour_upper_right,starts_kept,behaviour_khepera2,collision_fraction_khepera2");
}

namespace {

QString robustnessBehaviour(const ReproductionRunResult& r, std::size_t i) {
    return i < r.robustness.size() ? toString(r.robustness[i].behaviour) : QString();
}

/// The run's Khepera II trial (the last of robustnessTrials()), or null when it has none.
const RobustnessTrial* kheperaIITrial(const ReproductionRunResult& r) {
    for (const RobustnessTrial& t : r.robustness) {
        if (t.kheperaII)
            return &t;
    }
    return nullptr;
}

/// Starts (the world's and the four of robustnessTrials()) from which the run shows `target`.
int startsKept(const ReproductionRunResult& r, Behaviour target) {
    int kept = r.report.behaviour == target ? 1 : 0;
    for (const RobustnessTrial& t : r.robustness) {
        if (!t.kheperaII && t.behaviour == target)
            ++kept;
    }
    return kept;
}

}  // namespace

void writeSummary(const QString& outDir, const EvolutionConfig& config, const World& world,
                  const ReproductionOptions& options,
                  const std::vector<ReproductionRunResult>& results, double wallTimeS) {
    const QDir dir(outDir);
    const Behaviour target = targetBehaviour(world);
    QString csv = summaryCsvHeader() + QLatin1Char('\n');
    for (const ReproductionRunResult& r : results) {
        const BehaviourMeasures& m = r.report.measures;
        const RobustnessTrial* k2 = kheperaIITrial(r);
        csv += QStringList{QString::number(r.run),
                           QString::number(r.seed),
                           exact(r.bestFitness),
                           exact(r.bestSoFar),
                           toString(r.report.behaviour),
                           QString::number(r.pruning.neuronsBefore),
                           QString::number(r.pruning.neuronsAfter),
                           QString::number(r.best.synapses().size()),
                           QString::number(r.pruning.network.synapses().size()),
                           exact(m.pathLengthM),
                           exact(m.meanSpeedMps),
                           exact(m.extentM),
                           exact(m.nearWallFraction),
                           exact(m.alongWallM),
                           exact(m.coverage),
                           exact(m.totalTurnRad),
                           exact(m.collisionFraction),
                           m.hasLamps ? exact(m.finalLampDistanceM) : QString(),
                           robustnessBehaviour(r, 0),
                           robustnessBehaviour(r, 1),
                           robustnessBehaviour(r, 2),
                           robustnessBehaviour(r, 3),
                           QString::number(startsKept(r, target)),
                           k2 ? toString(k2->behaviour) : QString(),
                           k2 ? exact(k2->collisionFraction) : QString()}
                   .join(QLatin1Char(',')) +
               QLatin1Char('\n');
    }
    writeFileAtomically(dir.filePath(QStringLiteral("summary.csv")), csv.toUtf8());

    const int n = static_cast<int>(results.size());
    const int walls = countBehaviour(results, Behaviour::WallFollowing);
    const int photo = countBehaviour(results, Behaviour::Phototaxis);
    std::vector<int> after, afterWall;
    for (const auto& r : results) {
        after.push_back(r.pruning.neuronsAfter);
        if (r.report.behaviour == Behaviour::WallFollowing)
            afterWall.push_back(r.pruning.neuronsAfter);
    }
    std::map<QString, int> classes;
    for (const auto& r : results) ++classes[toString(r.report.behaviour)];
    QStringList classText;
    for (const auto& [name, count] : classes)
        classText << QStringLiteral("%1 %2").arg(count).arg(name);

    QString md;
    md += QStringLiteral("# Reproduction of French & Damper 2001 (preset `%1`)\n\n")
              .arg(options.preset.isEmpty() ? QStringLiteral("custom") : options.preset);
    md += QStringLiteral("**wall-following in %1 of %2 runs**").arg(walls).arg(n);
    if (config.world == QLatin1String("lamps") || photo > 0)
        md += QStringLiteral(", **phototaxis in %1 of %2 runs**").arg(photo).arg(n);
    md += QStringLiteral("; median %1 neurons after pruning (all runs)").arg(num(median(after)));
    if (!afterWall.empty())
        md += QStringLiteral(", %1 in the wall-following runs").arg(num(median(afterWall)));
    md += QStringLiteral(
              ". Behaviours: %1. (Paper: wall-following in 7 of 10 runs, 7 neurons "
              "after pruning.)\n\n")
              .arg(classText.join(QStringLiteral(", ")));
    int allStarts = 0, underKheperaII = 0, lowContact = 0;
    for (const auto& r : results) {
        if (startsKept(r, target) == 5)
            ++allStarts;
        const RobustnessTrial* k2 = kheperaIITrial(r);
        if (k2 != nullptr && k2->behaviour == target)
            ++underKheperaII;
        if (r.report.behaviour == target && r.report.measures.collisionFraction <= 0.02)
            ++lowContact;
    }
    md += QStringLiteral(
              "%1 in contact with an obstacle in at most 2 % of the test steps: %2 of %3 runs. "
              "**Keeps %1 from 5 of 5 starts in %4 runs; under the Khepera II IR model in %5 "
              "runs.**\n\n")
              .arg(toString(target))
              .arg(lowContact)
              .arg(n)
              .arg(allStarts)
              .arg(underKheperaII);
    md += QStringLiteral(
              "Neuron counts exclude the four motor neurons, as the paper's \"7 neurons\" do. "
              "Each run's final best network was tested for %1 control steps in `%2` from the "
              "world's start pose.\n\n")
              .arg(options.testSteps)
              .arg(config.world);
    md +=
        QStringLiteral(
            "| run | seed | best a_j | best so far | behaviour | neurons before | neurons after | "
            "synapses after | path m | near wall | along wall m | coverage | collisions |%1\n")
            .arg(config.world == QLatin1String("lamps") ? QStringLiteral(" final lamp m |")
                                                        : QString());
    md += QStringLiteral("|---|---|---|---|---|---|---|---|---|---|---|---|---|%1\n")
              .arg(config.world == QLatin1String("lamps") ? QStringLiteral("---|") : QString());
    for (const auto& r : results) {
        const BehaviourMeasures& m = r.report.measures;
        md += QStringLiteral(
                  "| %1 | %2 | %3 | %4 | %5 | %6 | %7 | %8 | %9 | %10 | %11 | %12 | "
                  "%13 |")
                  .arg(r.run)
                  .arg(r.seed)
                  .arg(num(r.bestFitness), num(r.bestSoFar), toString(r.report.behaviour))
                  .arg(r.pruning.neuronsBefore)
                  .arg(r.pruning.neuronsAfter)
                  .arg(r.pruning.network.synapses().size())
                  .arg(num(m.pathLengthM, 3), num(m.nearWallFraction, 2), num(m.alongWallM, 3),
                       num(m.coverage, 2), num(m.collisionFraction, 2));
        if (config.world == QLatin1String("lamps"))
            md += QStringLiteral(" %1 |").arg(m.hasLamps ? num(m.finalLampDistanceM, 3)
                                                         : QStringLiteral("-"));
        md += QLatin1Char('\n');
    }
    md += QStringLiteral(
        "\n## Robustness and transfer\n\nThe same network and noise seed from four more "
        "starts (centre facing +x; lower left, upper left and upper right corner regions, 15 % "
        "of the arena from both sides, facing the centre) and from the world's start with the "
        "Khepera II IR calibration.\n\n| run | world start | centre | lower left | upper left | "
        "upper right | starts kept | Khepera II | Khepera II collisions |\n"
        "|---|---|---|---|---|---|---|---|---|\n");
    for (const auto& r : results) {
        const RobustnessTrial* k2 = kheperaIITrial(r);
        md += QStringLiteral("| %1 | %2 | %3 | %4 | %5 | %6 | %7 of 5 | %8 | %9 |\n")
                  .arg(r.run)
                  .arg(toString(r.report.behaviour), robustnessBehaviour(r, 0),
                       robustnessBehaviour(r, 1), robustnessBehaviour(r, 2),
                       robustnessBehaviour(r, 3))
                  .arg(startsKept(r, target))
                  .arg(k2 ? toString(k2->behaviour) : QString(),
                       k2 ? num(k2->collisionFraction, 2) : QString());
    }
    const EvaluationParams& e = config.evaluation;
    QStringList k;
    for (double v : e.k) k << exact(v);
    md += QStringLiteral("\n## Configuration\n\n");
    if (!options.commandLine.isEmpty())
        md += QStringLiteral("Command: `%1`\n\n").arg(options.commandLine);
    md += QStringLiteral(
              "- runs %1, generations %2, population %3, master seed %4, world `%5`\n"
              "- evaluation: %6 steps x %7 trials, start poses `%8`, sensor noise %9, motor "
              "noise %10, contact model `%11`, contact coefficient %12, IR saturation %13\n")
              .arg(config.runs)
              .arg(config.generations)
              .arg(config.populationSize)
              .arg(config.seed)
              .arg(config.world)
              .arg(e.steps)
              .arg(e.trials)
              .arg(toString(e.startPoses),
                   e.sensorNoise ? QStringLiteral("on") : QStringLiteral("off"),
                   e.motorNoise ? QStringLiteral("on") : QStringLiteral("off"),
                   QString::fromLatin1(toString(e.contact)), exact(e.contactCoefficient),
                   e.ksimSaturation ? QStringLiteral("ksim") : QStringLiteral("noisy"));
    if (e.robot != RobotKind::Khepera)
        md += QStringLiteral("- robot `%1` (docs/robot-model.md, \"The e-puck\")\n")
                  .arg(QString::fromLatin1(toString(e.robot)));
    if (e.contactCount != ContactCount::Bump)
        md += QStringLiteral("- contact term counts `%1` steps\n").arg(toString(e.contactCount));
    md += QStringLiteral("- coefficients k0..k19: %1\n").arg(k.join(QStringLiteral(", ")));
    md += QStringLiteral("- elites %1, crossover %2, mutation %3 x %4\n")
              .arg(config.eliteCount)
              .arg(config.crossoverProbability)
              .arg(config.mutationAttempts)
              .arg(config.mutationProbability);
    md += QStringLiteral(
              "- config hash %1 (the full configuration is evolution/config.json), "
              "program version %2\n")
              .arg(configHashString(config), evolutionProgramVersion());
    md += QStringLiteral("- wall time %1 s\n").arg(wallTimeS, 0, 'f', 1);
    writeFileAtomically(dir.filePath(QStringLiteral("summary.md")), md.toUtf8());
}

namespace {

/// Tests the final best of runs first..last of the evolution under DIR/evolution, writes their
/// run files and appends them to `results`. False when cancelled.
bool testRuns(const EvolutionConfig& config, const World& world, const ReproductionOptions& options,
              int first, int last, std::vector<ReproductionRunResult>& results,
              const std::atomic<bool>* cancel,
              const std::function<void(const ReproductionProgress&)>& progress) {
    const QString evolutionDir = reproductionEvolutionDirectory(options.outDir);
    for (int r = first; r <= last; ++r) {
        if (cancel != nullptr && cancel->load())
            return false;
        const QDir runDir(runDirectory(evolutionDir, r));
        const int lastGeneration = config.generations - 1;
        const Network best = readNetworkFile(bestNetworkPath(evolutionDir, r, lastGeneration));
        const FitnessHistory history =
            readFitnessHistory(runDir.filePath(QStringLiteral("stats.csv")));
        ReproductionRunResult result = testBestNetwork(config, world, r, best, options.testSteps);
        result.generation = lastGeneration;
        if (!history.best.empty()) {
            result.bestFitness = history.best.back();
            result.bestSoFar = *std::max_element(history.best.begin(), history.best.end());
        }
        const QStringList comments{
            QStringLiteral("arbib reproduce test run: run %1 of %2, best of generation %3")
                .arg(r)
                .arg(config.runs)
                .arg(lastGeneration),
            QStringLiteral("world=%1 seed=%2 steps=%3 start=world config_hash=%4")
                .arg(config.world)
                .arg(result.seed)
                .arg(options.testSteps)
                .arg(configHashString(config))};
        writeRunFiles(options.outDir, result, comments);
        results.push_back(std::move(result));
        if (progress) {
            ReproductionProgress rp;
            rp.stage = ReproductionProgress::Stage::Testing;
            rp.testedRun = r;
            progress(rp);
        }
    }
    return true;
}

void checkTestSteps(const ReproductionOptions& options) {
    if (options.testSteps < 1)
        throw InputError(QCoreApplication::translate("arbib::Reproduction", "test steps"),
                         QCoreApplication::translate("arbib::Reproduction", "must be at least 1"));
}

}  // namespace

bool runReproduction(const EvolutionConfig& config, const World& world,
                     const ReproductionOptions& options,
                     std::vector<ReproductionRunResult>& results, const std::atomic<bool>* cancel,
                     const std::function<void(const ReproductionProgress&)>& progress) {
    QElapsedTimer timer;
    timer.start();
    results.clear();
    checkTestSteps(options);
    const QDir dir(options.outDir);
    const int first = options.selects() ? options.firstRun : 0;
    const int last = options.selects() ? options.lastRun : config.runs - 1;
    if (options.selects()) {
        // A directory shared with the other runs' processes: only this selection's test files
        // are replaced (the evolution job checks its own run directories).
        for (int r = first; r <= last && options.force; ++r) {
            QDir d(reproductionRunDirectory(options.outDir, r));
            if (d.exists() && !d.removeRecursively())
                throw InputError(d.path(),
                                 QCoreApplication::translate("arbib::Reproduction",
                                                             "cannot remove the earlier results"));
        }
    } else if (dir.exists() && !dir.isEmpty()) {
        if (!options.resume && !options.force) {
            throw InputError(options.outDir, QCoreApplication::translate(
                                                 "arbib::Reproduction",
                                                 "already exists and is not empty; use --resume to "
                                                 "continue the reproduction in it or --force to "
                                                 "replace it"));
        }
        if (options.force)
            clearReproduction(options.outDir);
    }
    EvolutionJobOptions job;
    job.outDir = reproductionEvolutionDirectory(options.outDir);
    job.threads = options.threads;
    job.resume = options.resume;
    job.force = options.force;
    job.firstRun = options.firstRun;
    job.lastRun = options.lastRun;
    job.evaluator = options.evaluator;
    const JobOutcome outcome =
        runEvolutionJob(config, world, job, cancel, [&progress](const EvolutionProgress& p) {
            if (progress) {
                ReproductionProgress rp;
                rp.evolution = p;
                progress(rp);
            }
        });
    if (outcome == JobOutcome::Cancelled)
        return false;
    if (!testRuns(config, world, options, first, last, results, cancel, progress))
        return false;
    if (!options.selects()) {
        writeSummary(options.outDir, config, world, options, results,
                     static_cast<double>(timer.elapsed()) / 1000.0);
    }
    return true;
}

bool collectReproduction(const EvolutionConfig& config, const World& world,
                         const ReproductionOptions& options,
                         std::vector<ReproductionRunResult>& results,
                         const std::atomic<bool>* cancel,
                         const std::function<void(const ReproductionProgress&)>& progress) {
    QElapsedTimer timer;
    timer.start();
    results.clear();
    checkTestSteps(options);
    const QString evolutionDir = reproductionEvolutionDirectory(options.outDir);
    for (int r = 0; r < config.runs; ++r) {
        const QString stats =
            QDir(runDirectory(evolutionDir, r)).filePath(QStringLiteral("stats.csv"));
        const int done = QFileInfo::exists(stats)
                             ? static_cast<int>(readFitnessHistory(stats).generation.size())
                             : 0;
        if (done < config.generations ||
            !QFileInfo::exists(bestNetworkPath(evolutionDir, r, config.generations - 1))) {
            throw InputError(runDirectory(evolutionDir, r),
                             QCoreApplication::translate("arbib::Reproduction",
                                                         "run %1 has finished %2 of %3 "
                                                         "generations; run it (arbib reproduce "
                                                         "--run %1 --resume) before collecting")
                                 .arg(r)
                                 .arg(done)
                                 .arg(config.generations));
        }
    }
    for (int r = 0; r < config.runs; ++r) {
        // The run files the tasks wrote name their test length, which the configuration does
        // not hold: a collection with another would summarise other tests.
        const QString trace =
            QDir(reproductionRunDirectory(options.outDir, r)).filePath(QStringLiteral("trace.csv"));
        QFile f(trace);
        if (!f.open(QIODevice::ReadOnly))
            continue;
        static const QRegularExpression stepsRe(QStringLiteral("^#.* steps=(\\d+) "),
                                                QRegularExpression::MultilineOption);
        const QRegularExpressionMatch m = stepsRe.match(QString::fromUtf8(f.read(4096)));
        if (m.hasMatch() && m.captured(1).toInt() != options.testSteps) {
            throw InputError(
                trace, QCoreApplication::translate("arbib::Reproduction",
                                                   "the run was tested for %1 steps; collect with "
                                                   "--test-steps %1 (or run the tasks again)")
                           .arg(m.captured(1)));
        }
    }
    if (!testRuns(config, world, options, 0, config.runs - 1, results, cancel, progress))
        return false;
    writeSummary(options.outDir, config, world, options, results,
                 static_cast<double>(timer.elapsed()) / 1000.0);
    return true;
}

}  // namespace arbib
