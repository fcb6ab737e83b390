#pragma once
#include <QMetaType>
#include <QObject>
#include <QString>
#include <atomic>

#include "evolution/EvolutionConfig.h"
#include "evolution/EvolutionJob.h"
#include "network/Network.h"
#include "world/World.h"

namespace arbib {

/// What the worker reports after each generation: the statistics and the generation's best
/// network (as written to best-gen-XXX.json), by value.
struct GenerationReport {
    EvolutionProgress progress;
    Network best;
    QString bestPath;  ///< the best-gen-XXX.json file written by the job
};

/// Runs one evolution job (runEvolutionJob, the engine and files of `arbib evolve`) on the
/// thread it lives on. It only reads `cancel`, which its EvolutionController owns; results
/// leave as queued signals carrying values.
class EvolutionWorker : public QObject {
    Q_OBJECT
public:
    explicit EvolutionWorker(const std::atomic<bool>* cancel) : cancel_(cancel) {}

    /// Runs the job to its end or until cancelled; then emits finished().
    void run(const arbib::EvolutionConfig& config, const arbib::World& world,
             const arbib::EvolutionJobOptions& options);

signals:
    void generationDone(const arbib::GenerationReport& report);
    /// cancelled = stopped or paused before the end; error is empty unless the job failed.
    void finished(bool cancelled, const QString& error);

private:
    const std::atomic<bool>* cancel_;
};

}  // namespace arbib

Q_DECLARE_METATYPE(arbib::GenerationReport)
