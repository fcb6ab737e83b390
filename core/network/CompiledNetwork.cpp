#include "network/CompiledNetwork.h"

#include <algorithm>
#include <numeric>

namespace arbib {

CompiledNetwork::CompiledNetwork(const Network& net, double stepMs) : stepMs_(stepMs) {
    const auto& neurons = net.neurons();
    const std::size_t n = neurons.size();
    ids_.reserve(n);
    constants_.reserve(n);
    motorRole_.assign(n, -1);
    idToIndex_.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Neuron& neuron = neurons[i];
        const int index = static_cast<int>(i);
        const bool sensory = neuron.kind == NeuronKind::Sensory;
        ids_.push_back(neuron.id);
        constants_.push_back(compileLif(neuron.params, stepMs, sensory));
        idToIndex_.emplace_back(neuron.id, index);
        if (sensory) {
            const auto position =
                static_cast<std::size_t>(std::clamp(neuron.sensorPosition, 0, kSensorCount - 1));
            sensorTaps_.push_back({index, neuron.sensor, neuron.mode, position});
        }
        if (neuron.kind == NeuronKind::Motor) {
            motorRole_[i] = static_cast<std::int8_t>(neuron.motor);
        }
    }
    std::sort(idToIndex_.begin(), idToIndex_.end());

    // Neuron-to-neuron synapses, stably sorted by presynaptic index.
    struct Edge {
        int pre, post, delay;
        double weight;
    };
    std::vector<Edge> edges;
    int maxDelay = 0;
    for (const Synapse& s : net.synapses()) {
        if (s.postSynapse)
            continue;
        const int pre = indexOf(s.pre);
        const int post = indexOf(s.post);
        if (pre < 0 || post < 0)
            continue;
        const int delay = std::clamp(s.delaySteps, 1, kMaxDelaySteps);
        edges.push_back({pre, post, delay, s.weightMv});
        maxDelay = std::max(maxDelay, delay);
    }
    std::stable_sort(edges.begin(), edges.end(),
                     [](const Edge& a, const Edge& b) { return a.pre < b.pre; });
    rowStart_.assign(n + 1, 0);
    synPost_.reserve(edges.size());
    synWeightMv_.reserve(edges.size());
    synDelay_.reserve(edges.size());
    for (const Edge& e : edges) {
        ++rowStart_[static_cast<std::size_t>(e.pre) + 1];
        synPost_.push_back(e.post);
        synWeightMv_.push_back(e.weight);
        synDelay_.push_back(e.delay);
    }
    std::partial_sum(rowStart_.begin(), rowStart_.end(), rowStart_.begin());

    ringSize_ = maxDelay + 1;
    state_.resize(n);
    stimulus_.assign(n, 0.0);
    spiked_.assign(n, 0);
    ring_.assign(n * static_cast<std::size_t>(ringSize_), 0.0);
    reset();
}

void CompiledNetwork::reset() {
    for (std::size_t i = 0; i < state_.size(); ++i) state_[i] = restingState(constants_[i]);
    std::fill(stimulus_.begin(), stimulus_.end(), 0.0);
    std::fill(spiked_.begin(), spiked_.end(), std::uint8_t{0});
    std::fill(ring_.begin(), ring_.end(), 0.0);
    motorSpikes_.fill(0);
    steps_ = 0;
}

int CompiledNetwork::indexOf(int neuronId) const {
    const auto it =
        std::lower_bound(idToIndex_.begin(), idToIndex_.end(), std::make_pair(neuronId, -1));
    return it != idToIndex_.end() && it->first == neuronId ? it->second : -1;
}

void CompiledNetwork::step(const SensorFrame& sensors) {
    ++steps_;
    const std::size_t ring = static_cast<std::size_t>(ringSize_);
    const std::size_t slot = static_cast<std::size_t>(steps_ % ringSize_);

    for (const SensorTap& tap : sensorTaps_) {
        const double raw =
            tap.type == SensorType::Ir ? sensors.ir[tap.position] : sensors.light[tap.position];
        stimulus_[static_cast<std::size_t>(tap.index)] = sensoryStimulus(tap.type, tap.mode, raw);
    }

    const std::size_t n = state_.size();
    for (std::size_t i = 0; i < n; ++i) {
        double& pending = ring_[i * ring + slot];
        spiked_[i] = stepLif(state_[i], constants_[i], stimulus_[i], pending) ? 1 : 0;
        pending = 0.0;
    }

    motorSpikes_.fill(0);
    for (std::size_t i = 0; i < n; ++i) {
        if (spiked_[i] == 0)
            continue;
        if (motorRole_[i] >= 0)
            ++motorSpikes_[static_cast<std::size_t>(motorRole_[i])];
        const int end = rowStart_[i + 1];
        for (int k = rowStart_[i]; k < end; ++k) {
            const auto sk = static_cast<std::size_t>(k);
            const std::size_t arrival =
                static_cast<std::size_t>((steps_ + synDelay_[sk]) % ringSize_);
            ring_[static_cast<std::size_t>(synPost_[sk]) * ring + arrival] += synWeightMv_[sk];
        }
    }
}

}  // namespace arbib
