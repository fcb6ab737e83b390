#pragma once
#include <QObject>
#include <QThread>
#include <atomic>

#include "evolution/EvolutionWorker.h"

namespace arbib {

/// Owns the evolution worker and its thread (GUI side). Start runs a job in outDir; Pause
/// stops it after the evaluation in progress (the interrupted generation is discarded, the
/// checkpoint of the last completed one stays) and Resume continues it from the checkpoints,
/// so a paused job gives the same files as an uninterrupted one; Stop ends it (it can still be
/// resumed later with resumeJob()). Destruction cancels and joins the thread.
class EvolutionController : public QObject {
    Q_OBJECT
public:
    enum class State { Idle, Running, Pausing, Paused, Stopping };
    Q_ENUM(State)

    explicit EvolutionController(QObject* parent = nullptr);
    ~EvolutionController() override;

    State state() const { return state_; }
    const EvolutionConfig& config() const { return config_; }
    QString outDir() const { return options_.outDir; }

    /// Starts a new job (force: replace an existing job in outDir). False when busy.
    bool start(const EvolutionConfig& config, const World& world, const QString& outDir,
               int threads, bool force);
    /// Continues the job in outDir with its own config.json; false with `error` set when the
    /// directory holds no job.
    bool resumeJob(const QString& outDir, int threads, QString* error);

public slots:
    void pause();
    void resume();
    void stop();

signals:
    void stateChanged(arbib::EvolutionController::State state);
    void generationDone(const arbib::GenerationReport& report);
    /// The job ended (finished = all generations done) or failed (error not empty).
    void jobEnded(bool finished, const QString& error);

private:
    void launch(bool resume);
    void workerFinished(bool cancelled, const QString& error);
    void setState(State s);

    QThread thread_;
    EvolutionWorker* worker_ = nullptr;
    std::atomic<bool> cancel_{false};
    State state_ = State::Idle;
    EvolutionConfig config_;
    World world_;
    EvolutionJobOptions options_;
};

}  // namespace arbib
