#include "network/MotorDecoder.h"

#include <algorithm>
#include <cmath>

namespace arbib {

namespace {
double sideCommand(double gain, double forward, double reverse) {
    return std::clamp(gain * (forward - reverse), -1.0, 1.0);
}
}  // namespace

MotorDecoder::MotorDecoder(const MotorParams& params, double stepMs)
    : params_(params), decay_(std::exp(-stepMs / params.tauMs)) {}

void MotorDecoder::reset() {
    traces_.fill(0.0);
}

void MotorDecoder::update(const std::array<int, 4>& motorSpikes) {
    for (std::size_t r = 0; r < traces_.size(); ++r) {
        traces_[r] = traces_[r] * decay_ + (1.0 - decay_) * motorSpikes[r];
    }
}

double MotorDecoder::leftCommand() const {
    return sideCommand(params_.gain, traces_[static_cast<std::size_t>(MotorRole::LeftForward)],
                       traces_[static_cast<std::size_t>(MotorRole::LeftReverse)]);
}

double MotorDecoder::rightCommand() const {
    return sideCommand(params_.gain, traces_[static_cast<std::size_t>(MotorRole::RightForward)],
                       traces_[static_cast<std::size_t>(MotorRole::RightReverse)]);
}

}  // namespace arbib
