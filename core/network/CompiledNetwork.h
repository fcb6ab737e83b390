#pragma once
// A network flattened into plain arrays for fast evaluation: neurons by dense index, synapses in
// CSR order by presynaptic neuron, and a ring buffer of pending input per neuron for delays.
// step() allocates nothing and calls no virtuals. It produces exactly the spikes that
// ObjectModelEvaluator produces for the same network and inputs (tested).
#include <array>
#include <cstdint>
#include <vector>

#include "network/Network.h"
#include "robot/SensorFrame.h"

namespace arbib {

class CompiledNetwork {
public:
    CompiledNetwork() = default;
    /// Compiles `net` for integration step `stepMs` (ms). Synapse-on-synapse connections are
    /// ignored. Precomputes the exponential decay factors and refractory step counts.
    CompiledNetwork(const Network& net, double stepMs);

    /// All potentials at rest, nothing pending, not refractory; step counter 0.
    void reset();
    /// Advances every neuron by one integration step; sensory neurons read `sensors`.
    void step(const SensorFrame& sensors);

    int size() const { return static_cast<int>(ids_.size()); }
    int neuronId(int index) const { return ids_[index]; }
    int indexOf(int neuronId) const;  ///< -1 when absent
    bool spiked(int index) const { return spiked_[index] != 0; }
    double potential(int index) const { return v_[index]; }
    /// Spikes emitted in the last step by motor neurons of each MotorRole (indexed by the enum).
    const std::array<int, 4>& motorSpikes() const { return motorSpikes_; }
    std::int64_t stepCount() const { return steps_; }
    double stepMs() const { return stepMs_; }

private:
    // (implementation members are the implementer's choice)
    std::vector<int> ids_;
    std::vector<double> v_;
    std::vector<std::uint8_t> spiked_;
    std::array<int, 4> motorSpikes_{};
    std::int64_t steps_ = 0;
    double stepMs_ = 1.0;
};

}  // namespace arbib
