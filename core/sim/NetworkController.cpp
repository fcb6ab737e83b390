#include "sim/NetworkController.h"

#include <algorithm>

namespace arbib {

NetworkController::NetworkController(const Network& network, double stepMs, int substeps)
    : compiled_(network, stepMs),
      decoder_(network.motorParams(), stepMs),
      stepMs_(stepMs),
      substeps_(substeps) {
    spikes_.reserve(static_cast<std::size_t>(std::max(1, compiled_.size())) *
                    static_cast<std::size_t>(substeps_));
}

void NetworkController::reset() {
    compiled_.reset();
    decoder_.reset();
    spikes_.clear();
    motorSpikes_ = {};
}

void NetworkController::step(const SensorFrame& sensors, double t0Ms) {
    spikes_.clear();
    motorSpikes_ = {};
    for (int sub = 0; sub < substeps_; ++sub) {
        compiled_.step(sensors);
        const double tMs = t0Ms + (sub + 1) * stepMs_;
        for (int k = 0, n = compiled_.spikedCount(); k < n; ++k)
            spikes_.push_back({tMs, compiled_.neuronId(compiled_.spikedIndex(k))});
        const auto& m = compiled_.motorSpikes();
        for (int r = 0; r < 4; ++r) motorSpikes_[r] += m[r];
        decoder_.update(m);
    }
}

}  // namespace arbib
