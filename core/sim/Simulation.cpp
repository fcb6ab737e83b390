#include "sim/Simulation.h"

#include <algorithm>

namespace arbib {

Simulation::Simulation(const World& world, const Network& network, const SimulationParams& params)
    : world_(world),
      network_(network),
      params_(params),
      robot_(world, params.robot),
      compiled_(network, params.stepMs()),
      decoder_(network.motorParams(), params.stepMs()),
      rng_(params.seed) {
    spikes_.reserve(static_cast<std::size_t>(std::max(1, compiled_.size())) *
                    static_cast<std::size_t>(params_.neuronSubsteps));
    reset();
}

void Simulation::reset() {
    robot_.setPose(world_.robotStart);
    compiled_.reset();
    decoder_.reset();
    rng_.reseed(params_.seed);
    last_ = StepRecord{};
    last_.pose = robot_.pose();
    spikes_.clear();
    motorSpikes_ = {};
    steps_ = 0;
    collisionSteps_ = 0;
}

void Simulation::step() {
    StepRecord rec;
    rec.step = steps_;
    rec.timeS = timeS();
    rec.pose = robot_.pose();
    rec.sensors = robot_.sense(rng_);

    spikes_.clear();
    motorSpikes_ = {};
    const double h = params_.stepMs();
    const double t0Ms = rec.timeS * 1000.0;
    for (int sub = 0; sub < params_.neuronSubsteps; ++sub) {
        compiled_.step(rec.sensors);
        const double tMs = t0Ms + (sub + 1) * h;
        for (int i = 0, n = compiled_.size(); i < n; ++i) {
            if (compiled_.spiked(i)) spikes_.push_back({tMs, compiled_.neuronId(i)});
        }
        const auto& m = compiled_.motorSpikes();
        for (int r = 0; r < 4; ++r) motorSpikes_[r] += m[r];
        decoder_.update(m);
    }

    rec.speeds.left = decoder_.leftCommand() * params_.maxWheelSpeed;
    rec.speeds.right = decoder_.rightCommand() * params_.maxWheelSpeed;
    rec.collisions = robot_.move(rec.speeds, params_.controlPeriodS, rng_);
    if (rec.collisions > 0) ++collisionSteps_;
    last_ = rec;
    ++steps_;
}

void Simulation::setNetwork(const Network& network) {
    network_ = network;
    compiled_ = CompiledNetwork(network_, params_.stepMs());
    decoder_ = MotorDecoder(network_.motorParams(), params_.stepMs());
    spikes_.reserve(static_cast<std::size_t>(std::max(1, compiled_.size())) *
                    static_cast<std::size_t>(params_.neuronSubsteps));
}

void Simulation::setWorld(const World& world) {
    world_ = world;
    robot_.setWorld(world_);
}

void Simulation::setPose(const Pose& pose) {
    robot_.setPose(pose);
    last_.pose = robot_.pose();
}

}  // namespace arbib
