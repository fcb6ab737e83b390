#include "sim/SimulationRunner.h"

#include <cmath>

namespace arbib {

namespace {
constexpr qint64 kTickBudgetMs = 10;       // work per timer tick at most
constexpr int kRealTimeIntervalMs = 10;    // tick period when paced to the wall clock
constexpr qint64 kPublishIntervalMs = 33;  // ~30 Hz repaint cap
constexpr int kClockCheckEvery = 16;       // steps between two reads of the clock
constexpr double kTrailSpacingM = 0.002;   // a trail point every 2 mm travelled
constexpr qsizetype kTrailMax = 20000;
constexpr qsizetype kTrailDrop = 5000;  // dropped from the front when kTrailMax is reached
}  // namespace

SimulationRunner::SimulationRunner(const World& world, const Network& network,
                                   const SimulationParams& params, QObject* parent)
    : QObject(parent), sim_(std::make_unique<Simulation>(world, network, params)) {
    timer_.setTimerType(Qt::PreciseTimer);
    timer_.setInterval(kRealTimeIntervalMs);
    connect(&timer_, &QTimer::timeout, this, &SimulationRunner::tick);
    const Pose start = sim_->robot().pose();
    trail_.append(QPointF(start.x, start.y));
    publishClock_.start();
}

SimulationRunner::~SimulationRunner() = default;

ArenaSnapshot SimulationRunner::snapshot() const {
    ArenaSnapshot s;
    s.step = sim_->stepCount();
    s.timeS = sim_->timeS();
    s.pose = sim_->robot().pose();
    if (s.step > 0) {
        const StepRecord& r = sim_->lastRecord();
        s.sensors = r.sensors;
        s.speeds = r.speeds;
        s.contacts = r.collisions;
    } else {
        // Nothing has been read yet: show what the robot would sense at the start pose, using a
        // generator of its own so that the run's generator is left untouched.
        Rng preview(sim_->params().seed);
        s.sensors = sim_->robot().sense(preview);
    }
    s.collisionSteps = sim_->totalCollisionSteps();
    s.trail = trail_;
    return s;
}

void SimulationRunner::setRunning(bool running) {
    if (running == isRunning())
        return;
    if (running) {
        restartClock();
        timer_.start();
    } else {
        timer_.stop();
        publish();
    }
    emit runningChanged(running);
}

void SimulationRunner::setSpeed(double factor) {
    speed_ = factor > 0.0 ? factor : kAsFastAsPossible;
    timer_.setInterval(speed_ > 0.0 ? kRealTimeIntervalMs : 0);
    restartClock();
}

void SimulationRunner::stepOnce() {
    setRunning(false);
    advance();
    publish();
}

void SimulationRunner::reset() {
    sim_->reset();
    trail_.clear();
    const Pose start = sim_->robot().pose();
    trail_.append(QPointF(start.x, start.y));
    restartClock();
    publish();
}

void SimulationRunner::setNetwork(const Network& network) {
    sim_->setNetwork(network);
    restartClock();
    publish();
}

void SimulationRunner::setWorld(const World& world) {
    sim_->setWorld(world);
    emit worldChanged(sim_->world());
    reset();
}

void SimulationRunner::restartClock() {
    wallClock_.start();
    stepsAtStart_ = sim_->stepCount();
}

void SimulationRunner::tick() {
    QElapsedTimer budget;
    budget.start();
    if (speed_ > 0.0) {
        const double period = sim_->params().controlPeriodS;
        const double due = static_cast<double>(wallClock_.elapsed()) / 1000.0 * speed_ / period;
        const std::int64_t target = stepsAtStart_ + static_cast<std::int64_t>(std::floor(due));
        int n = 0;
        while (sim_->stepCount() < target) {
            advance();
            if (++n % kClockCheckEvery == 0 && budget.elapsed() >= kTickBudgetMs) {
                // Too slow for this speed: give up catching up rather than freeze the window.
                restartClock();
                break;
            }
        }
    } else {
        do {
            for (int i = 0; i < kClockCheckEvery; ++i) advance();
        } while (budget.elapsed() < kTickBudgetMs);
    }
    if (publishClock_.elapsed() >= kPublishIntervalMs)
        publish();
}

void SimulationRunner::advance() {
    sim_->step();
    const Pose& pose = sim_->robot().pose();
    const QPointF at(pose.x, pose.y);
    if (trail_.isEmpty() || std::hypot(at.x() - trail_.constLast().x(),
                                       at.y() - trail_.constLast().y()) >= kTrailSpacingM) {
        if (trail_.size() >= kTrailMax)
            trail_.remove(0, kTrailDrop);
        trail_.append(at);
    }
}

void SimulationRunner::publish() {
    publishClock_.restart();
    emit snapshotReady(snapshot());
}

}  // namespace arbib
