#include "evolution/EvolutionController.h"

#include <QDir>
#include <QFileInfo>

#include "util/InputError.h"
#include "world/BuiltinWorlds.h"

namespace arbib {

EvolutionController::EvolutionController(QObject* parent)
    : QObject(parent), worker_(new EvolutionWorker(&cancel_)) {
    qRegisterMetaType<GenerationReport>();
    thread_.setObjectName(QStringLiteral("evolution"));
    worker_->moveToThread(&thread_);
    connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
    connect(worker_, &EvolutionWorker::generationDone, this,
            &EvolutionController::generationDone);
    connect(worker_, &EvolutionWorker::finished, this, &EvolutionController::workerFinished);
    thread_.start();
}

EvolutionController::~EvolutionController() {
    cancel_ = true;
    thread_.quit();
    thread_.wait();
}

bool EvolutionController::start(const EvolutionConfig& config, const World& world,
                                const QString& outDir, int threads, bool force) {
    if (state_ != State::Idle)
        return false;
    config_ = config;
    world_ = world;
    options_ = EvolutionJobOptions{};
    options_.outDir = outDir;
    options_.threads = threads;
    options_.force = force;
    launch(false);
    return true;
}

bool EvolutionController::resumeJob(const QString& outDir, int threads, QString* error) {
    if (state_ != State::Idle)
        return false;
    try {
        const QString configPath = QDir(outDir).filePath(QStringLiteral("config.json"));
        if (!QFileInfo::exists(configPath))
            throw InputError(outDir, tr("has no config.json, so it holds no evolution job"));
        config_ = readEvolutionConfigFile(configPath);
        world_ = loadWorld(config_.world);
    } catch (const InputError& e) {
        if (error)
            *error = e.message();
        return false;
    }
    options_ = EvolutionJobOptions{};
    options_.outDir = outDir;
    options_.threads = threads;
    launch(true);
    return true;
}

void EvolutionController::launch(bool resume) {
    cancel_ = false;
    options_.resume = resume;
    options_.force = resume ? false : options_.force;
    setState(State::Running);
    QMetaObject::invokeMethod(
        worker_,
        [w = worker_, config = config_, world = world_, options = options_] {
            w->run(config, world, options);
        },
        Qt::QueuedConnection);
}

void EvolutionController::pause() {
    if (state_ != State::Running)
        return;
    cancel_ = true;
    setState(State::Pausing);
}

void EvolutionController::resume() {
    if (state_ != State::Paused)
        return;
    launch(true);
}

void EvolutionController::stop() {
    if (state_ == State::Paused) {
        setState(State::Idle);
        emit jobEnded(false, QString());
        return;
    }
    if (state_ != State::Running && state_ != State::Pausing)
        return;
    cancel_ = true;
    setState(State::Stopping);
}

void EvolutionController::workerFinished(bool cancelled, const QString& error) {
    if (!error.isEmpty()) {
        setState(State::Idle);
        emit jobEnded(false, error);
        return;
    }
    if (cancelled && state_ == State::Pausing) {
        setState(State::Paused);
        return;
    }
    setState(State::Idle);
    emit jobEnded(!cancelled, QString());
}

void EvolutionController::setState(State s) {
    if (s == state_)
        return;
    state_ = s;
    emit stateChanged(s);
}

}  // namespace arbib
