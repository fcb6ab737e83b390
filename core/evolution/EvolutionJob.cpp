#include "evolution/EvolutionJob.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLocale>
#include <QStringList>
#include <future>
#include <memory>

#include "evolution/EvolutionCheckpoint.h"
#include "network/NetworkJson.h"
#include "util/AtomicFile.h"
#include "util/InputError.h"

namespace arbib {

namespace {

QString num(double x) {
    return QString::number(x, 'g', QLocale::FloatingPointShortest);
}

QString statsPreamble(const EvolutionConfig& config, int run) {
    return QStringLiteral(
               "# arbib evolve statistics: run %1 of %2\n"
               "# seed=%3 master_seed=%4 config_hash=%5 program_version=%6\n%7\n")
        .arg(run)
        .arg(config.runs)
        .arg(runSeed(config, run))
        .arg(config.seed)
        .arg(configHashString(config), evolutionProgramVersion(), statsCsvHeader());
}

/// Keeps the preamble and the rows of generations 0..lastGeneration (rows written after the
/// checkpoint by an interrupted job are dropped); returns what it wrote.
QByteArray truncateStats(const QString& path, int lastGeneration, const QString& preamble) {
    if (!QFileInfo::exists(path)) {
        writeFileAtomically(path, preamble.toUtf8());
        return preamble.toUtf8();
    }
    const QStringList lines = QString::fromUtf8(readWholeFile(path)).split(QLatin1Char('\n'));
    QString kept;
    for (const QString& line : lines) {
        if (line.isEmpty())
            continue;
        bool isRow = false;
        const int generation = line.section(QLatin1Char(','), 0, 0).toInt(&isRow);
        if (isRow && generation > lastGeneration)
            continue;
        kept += line + QLatin1Char('\n');
    }
    writeFileAtomically(path, kept.toUtf8());
    return kept.toUtf8();
}

/// Removes what an earlier job wrote into `dir` (run directories and config.json only).
void clearJob(const QString& outDir) {
    QDir dir(outDir);
    const QStringList runs =
        dir.entryList({QStringLiteral("run-*")}, QDir::Dirs | QDir::NoDotAndDotDot);
    for (const QString& r : runs) {
        if (!QDir(dir.filePath(r)).removeRecursively()) {
            throw InputError(dir.filePath(r),
                             QCoreApplication::translate("arbib::EvolutionJob",
                                                         "cannot remove the earlier run"));
        }
    }
    QFile::remove(dir.filePath(QStringLiteral("config.json")));
}

/// Checks outDir for a whole job (refused when it holds one unless resume or force) and writes
/// config.json.
void prepareJob(const EvolutionConfig& config, const EvolutionJobOptions& options,
                const QString& configPath) {
    const QDir dir(options.outDir);
    if (dir.exists() && !dir.isEmpty()) {
        if (options.resume) {
            if (!QFileInfo::exists(configPath)) {
                throw InputError(options.outDir, QCoreApplication::translate(
                                                     "arbib::EvolutionJob",
                                                     "has no config.json, so it holds no evolution "
                                                     "job to resume"));
            }
            const EvolutionConfig stored = readEvolutionConfigFile(configPath);
            if (stored != config) {
                throw InputError(
                    configPath,
                    QCoreApplication::translate("arbib::EvolutionJob",
                                                "the job was started with another configuration "
                                                "(hash %1, now %2); resume it with the same "
                                                "options, or use --force to start again")
                        .arg(configHashString(stored), configHashString(config)));
            }
            // Only the job's own kill leftovers, once the job is known to be this one.
            removeStaleTemporaries(options.outDir, {QStringLiteral("config.json")});
        } else if (options.force) {
            clearJob(options.outDir);
        } else {
            throw InputError(
                options.outDir,
                QCoreApplication::translate("arbib::EvolutionJob",
                                            "already exists and is not empty; use --resume to "
                                            "continue the job in it or --force to replace it"));
        }
    }
    if (!QDir().mkpath(options.outDir)) {
        throw InputError(options.outDir, QCoreApplication::translate(
                                             "arbib::EvolutionJob", "cannot create the directory"));
    }
    writeEvolutionConfigFile(configPath, config);
}

/// Checks a job directory shared with other processes for runs firstRun..lastRun: its
/// config.json must be this job's (it is written when missing: concurrent writers write the
/// same bytes, atomically), and each selected run's directory must be empty unless resume
/// (continue it) or force (remove it).
void prepareSharedJob(const EvolutionConfig& config, const EvolutionJobOptions& options,
                      const QString& configPath, int firstRun, int lastRun) {
    if (!QDir().mkpath(options.outDir)) {
        throw InputError(options.outDir, QCoreApplication::translate(
                                             "arbib::EvolutionJob", "cannot create the directory"));
    }
    if (QFileInfo::exists(configPath)) {
        const EvolutionConfig stored = readEvolutionConfigFile(configPath);
        if (stored != config) {
            throw InputError(configPath,
                             QCoreApplication::translate("arbib::EvolutionJob",
                                                         "the shared job has another "
                                                         "configuration (hash %1, now %2)")
                                 .arg(configHashString(stored), configHashString(config)));
        }
    } else {
        writeEvolutionConfigFile(configPath, config);
    }
    for (int r = firstRun; r <= lastRun; ++r) {
        QDir runDir(runDirectory(options.outDir, r));
        if (!runDir.exists() || runDir.isEmpty() || options.resume)
            continue;
        if (!options.force) {
            throw InputError(runDir.path(),
                             QCoreApplication::translate("arbib::EvolutionJob",
                                                         "already exists and is not empty; use "
                                                         "--resume to continue the run or "
                                                         "--force to replace it"));
        }
        if (!runDir.removeRecursively()) {
            throw InputError(runDir.path(),
                             QCoreApplication::translate("arbib::EvolutionJob",
                                                         "cannot remove the earlier run"));
        }
    }
}

}  // namespace

QString statsCsvHeader() {
    return QStringLiteral(
        "generation,evaluations,best,mean,median,min,std,best_so_far,mean_neurons,"
        "mean_synapses,diversity,wall_time_s");
}

QString statsCsvRow(const GenerationStats& s) {
    return QStringList{QString::number(s.generation),
                       QString::number(s.evaluations),
                       num(s.best),
                       num(s.mean),
                       num(s.median),
                       num(s.min),
                       num(s.stddev),
                       num(s.bestSoFar),
                       num(s.meanNeurons),
                       num(s.meanSynapses),
                       num(s.diversity),
                       QString::number(s.wallTimeS, 'f', 3)}
        .join(QLatin1Char(','));
}

QString runDirectory(const QString& outDir, int run) {
    return QDir(outDir).filePath(QStringLiteral("run-%1").arg(run, 2, 10, QLatin1Char('0')));
}

QString bestNetworkPath(const QString& outDir, int run, int generation) {
    return QDir(runDirectory(outDir, run))
        .filePath(QStringLiteral("best-gen-%1.json").arg(generation, 3, 10, QLatin1Char('0')));
}

JobOutcome runEvolutionJob(const EvolutionConfig& config, const World& world,
                           const EvolutionJobOptions& options, const std::atomic<bool>* cancel,
                           const std::function<void(const EvolutionProgress&)>& progress) {
    checkEvolutionConfig(
        config, QCoreApplication::translate("arbib::EvolutionJob", "evolution configuration"));
    const QDir dir(options.outDir);
    const QString configPath = dir.filePath(QStringLiteral("config.json"));
    const int firstRun = options.selects() ? options.firstRun : 0;
    const int lastRun = options.selects() ? options.lastRun : config.runs - 1;
    if (firstRun < 0 || lastRun >= config.runs || firstRun > lastRun) {
        throw InputError(QCoreApplication::translate("arbib::EvolutionJob", "--run"),
                         QCoreApplication::translate("arbib::EvolutionJob",
                                                     "runs %1-%2 are not in the job's 0-%3")
                             .arg(firstRun)
                             .arg(lastRun)
                             .arg(config.runs - 1));
    }
    if (options.selects()) {
        prepareSharedJob(config, options, configPath, firstRun, lastRun);
    } else {
        prepareJob(config, options, configPath);
    }

    for (int r = firstRun; r <= lastRun; ++r) {
        const QString runDir = runDirectory(options.outDir, r);
        if (!QDir().mkpath(runDir)) {
            throw InputError(runDir, QCoreApplication::translate("arbib::EvolutionJob",
                                                                 "cannot create the directory"));
        }
        if (options.resume) {
            // A job killed in the middle of an atomic write leaves its temporary behind.
            removeStaleTemporaries(runDir, {QStringLiteral("stats.csv"),
                                            QStringLiteral("checkpoint.json"),
                                            QStringLiteral("best-gen-*.json")});
        }
        const QString statsPath = QDir(runDir).filePath(QStringLiteral("stats.csv"));
        const QString checkpointPath = QDir(runDir).filePath(QStringLiteral("checkpoint.json"));
        const QString preamble = statsPreamble(config, r);
        std::unique_ptr<EvolutionRun> run;
        // The whole statistics file, rewritten atomically after every generation (an append
        // cut short by a full disk would leave half a row).
        QByteArray stats;
        if (options.resume && QFileInfo::exists(checkpointPath)) {
            const EvolutionCheckpoint cp =
                parseCheckpoint(readWholeFile(checkpointPath, 1ll << 30), checkpointPath);
            if (cp.config != config || cp.run != r) {
                throw InputError(
                    checkpointPath,
                    QCoreApplication::translate("arbib::EvolutionJob",
                                                "belongs to another job or run (run %1, config "
                                                "hash %2)")
                        .arg(cp.run)
                        .arg(configHashString(cp.config)));
            }
            run = std::make_unique<EvolutionRun>(cp, world);
            stats = truncateStats(statsPath, cp.generation, preamble);
        } else {
            run = std::make_unique<EvolutionRun>(config, world, r);
            stats = preamble.toUtf8();
            writeFileAtomically(statsPath, stats);
        }
        run->setThreads(options.threads);
        run->setPopulationEvaluator(options.evaluator);
        run->setCancelFlag(cancel);
        // The files of a generation are written on a background thread while the next one is
        // bred and evaluated (serialising 100 networks and two fsyncs would otherwise leave the
        // evaluation threads idle). One generation's files at a time, in the same order as
        // before; a generation is reported once its files are complete, and a cancellation
        // seen then discards the generation evaluated meanwhile, so the job stops with the
        // files of the generation reported last, as when everything ran in turn.
        std::future<void> writing;
        EvolutionProgress written;
        auto settle = [&]() {
            if (!writing.valid())
                return;
            writing.get();  // rethrows a failed write
            if (progress)
                progress(written);
        };
        while (!run->finished()) {
            if (!run->runGeneration()) {
                settle();
                return JobOutcome::Cancelled;
            }
            settle();
            if (cancel != nullptr && cancel->load())
                return JobOutcome::Cancelled;
            const GenerationStats& s = run->lastStats();
            const QString bestPath = bestNetworkPath(options.outDir, r, s.generation);
            stats += (statsCsvRow(s) + QLatin1Char('\n')).toUtf8();
            writing =
                std::async(std::launch::async, [statsPath, stats, bestPath, best = run->best(),
                                                checkpointPath, cp = run->checkpoint()]() {
                    writeFileAtomically(statsPath, stats);
                    writeNetworkFile(bestPath, best);
                    writeFileAtomically(checkpointPath, checkpointToJson(cp));
                });
            written = {r, config.runs, config.generations, s};
        }
        settle();
    }
    return JobOutcome::Finished;
}

}  // namespace arbib
