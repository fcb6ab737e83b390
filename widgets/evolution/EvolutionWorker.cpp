#include "evolution/EvolutionWorker.h"

#include <QDir>

#ifdef Q_OS_LINUX
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

#include "network/NetworkJson.h"
#include "util/InputError.h"

namespace arbib {

namespace {
/// Niceness of the evolution thread and of the evaluation threads it starts (Linux threads
/// inherit it): the GUI thread wins the CPU whenever it has work, so the window stays
/// responsive, while evolution still gets every cycle the GUI leaves idle.
constexpr int kEvolutionNiceness = 5;

void lowerThisThreadsPriority() {
#ifdef Q_OS_LINUX
    const auto tid = static_cast<id_t>(syscall(SYS_gettid));
    setpriority(PRIO_PROCESS, tid, kEvolutionNiceness);
#endif
}
}  // namespace

void EvolutionWorker::run(const EvolutionConfig& config, const World& world,
                          const EvolutionJobOptions& options) {
    lowerThisThreadsPriority();
    QString error;
    bool cancelled = false;
    try {
        const JobOutcome outcome = runEvolutionJob(
            config, world, options, cancel_, [&](const EvolutionProgress& p) {
                GenerationReport report;
                report.progress = p;
                report.bestPath = bestNetworkPath(options.outDir, p.run, p.stats.generation);
                try {
                    report.best = readNetworkFile(report.bestPath);
                } catch (const InputError&) {
                    // The statistics still count; the network is missing from this report.
                }
                emit generationDone(report);
            });
        cancelled = outcome == JobOutcome::Cancelled;
    } catch (const InputError& e) {
        error = e.message();
    } catch (const std::exception& e) {
        error = QString::fromLocal8Bit(e.what());
    }
    emit finished(cancelled, error);
}

}  // namespace arbib
