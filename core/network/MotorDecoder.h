#pragma once
// Turns motor-neuron spikes into wheel commands. Each of the four motor roles has an activity
// trace a (dimensionless, 0..1): per neuron step h, a <- a * exp(-h / tau) + (1 - exp(-h / tau))
// * spikes, so a neuron firing at every step drives its trace to 1. The command of a side is
// clamp(gain * (a_forward - a_reverse), -1, 1); the simulation scales it by the maximum wheel
// speed. See docs/neuron-model.md.
#include <array>

#include "network/Network.h"

namespace arbib {

class MotorDecoder {
public:
    MotorDecoder() = default;
    MotorDecoder(const MotorParams& params, double stepMs);
    void reset();
    /// One neuron step's motor spikes, indexed by MotorRole.
    void update(const std::array<int, 4>& motorSpikes);
    double leftCommand() const;   ///< -1..1
    double rightCommand() const;  ///< -1..1
    const std::array<double, 4>& traces() const { return traces_; }

private:
    MotorParams params_;
    double decay_ = 0.0;
    std::array<double, 4> traces_{};
};

}  // namespace arbib
