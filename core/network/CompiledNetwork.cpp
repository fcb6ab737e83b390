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
    fired_.assign(n, 0);
    ring_.assign(n * static_cast<std::size_t>(ringSize_), 0.0);
    reset();
}

void CompiledNetwork::reset() {
    for (std::size_t i = 0; i < state_.size(); ++i) state_[i] = restingState(constants_[i]);
    std::fill(stimulus_.begin(), stimulus_.end(), 0.0);
    std::fill(spiked_.begin(), spiked_.end(), std::uint8_t{0});
    firedCount_ = 0;
    std::fill(ring_.begin(), ring_.end(), 0.0);
    motorSpikes_.fill(0);
    steps_ = 0;
    slot_ = 0;
}

int CompiledNetwork::indexOf(int neuronId) const {
    const auto it =
        std::lower_bound(idToIndex_.begin(), idToIndex_.end(), std::make_pair(neuronId, -1));
    return it != idToIndex_.end() && it->first == neuronId ? it->second : -1;
}

void CompiledNetwork::step(const SensorFrame& sensors) {
    ++steps_;
    // slot_ == steps_ % ringSize_, kept by increment instead of a division.
    if (++slot_ == ringSize_)
        slot_ = 0;
    const std::size_t ring = static_cast<std::size_t>(ringSize_);
    const int slot = slot_;

    for (const SensorTap& tap : sensorTaps_) {
        const double raw =
            tap.type == SensorType::Ir ? sensors.ir[tap.position] : sensors.light[tap.position];
        stimulus_[static_cast<std::size_t>(tap.index)] = sensoryStimulus(tap.type, tap.mode, raw);
    }

    // Update and propagation in one pass: a spike of step n lands in slots n + d with
    // 1 <= d < ringSize_, never in the current slot that later neurons of this pass read, and
    // each target slot still receives its weights by presynaptic index, then synapse order.
    // Raw pointers: the byte stores to spiked_ could otherwise alias every member.
    const std::size_t n = state_.size();
    LifState* state = state_.data();
    const LifConstants* constants = constants_.data();
    const double* stimulus = stimulus_.data();
    const std::int8_t* motorRole = motorRole_.data();
    std::uint8_t* spiked = spiked_.data();
    double* pendingRing = ring_.data();
    const int* rowStart = rowStart_.data();
    const int* synPost = synPost_.data();
    const int* synDelay = synDelay_.data();
    const double* synWeight = synWeightMv_.data();
    const int ringSize = ringSize_;
    int motorCount[4] = {0, 0, 0, 0};
    int* firedList = fired_.data();
    int firedCount = 0;
    for (std::size_t i = 0; i < n; ++i) {
        double& pending = pendingRing[i * ring + static_cast<std::size_t>(slot)];
        const bool fired = stepLif(state[i], constants[i], stimulus[i], pending);
        pending = 0.0;
        spiked[i] = fired ? 1 : 0;
        if (!fired)
            continue;
        firedList[firedCount++] = static_cast<int>(i);
        if (motorRole[i] >= 0)
            ++motorCount[motorRole[i]];
        const int end = rowStart[i + 1];
        for (int k = rowStart[i]; k < end; ++k) {
            int arrival = slot + synDelay[k];
            if (arrival >= ringSize)
                arrival -= ringSize;
            pendingRing[static_cast<std::size_t>(synPost[k]) * ring +
                        static_cast<std::size_t>(arrival)] += synWeight[k];
        }
    }
    for (std::size_t r = 0; r < 4; ++r) motorSpikes_[r] = motorCount[r];
    firedCount_ = firedCount;
}

}  // namespace arbib
