#include "network/ObjectModelEvaluator.h"

#include <algorithm>
#include <limits>
#include <tuple>
#include <vector>

namespace arbib {

namespace {
/// A synaptic event arriving in the current step, with the keys of the canonical summation
/// order: emission step, then presynaptic neuron's position, then the synapse's position.
struct Arrival {
    std::int64_t emittedStep;
    std::size_t preOrder;
    std::size_t synapseOrder;
    double weightMv;
};

int clampedDelay(const Synapse& s) {
    return std::clamp(s.delaySteps, 1, kMaxDelaySteps);
}
}  // namespace

ObjectModelEvaluator::ObjectModelEvaluator(const Network& net, double stepMs)
    : net_(net), stepMs_(stepMs) {
    for (const Neuron& n : net_.neurons()) {
        NeuronState& st = neurons_[n.id];
        st.constants = compileLif(n.params, stepMs_, n.kind == NeuronKind::Sensory);
    }
    reset();
}

void ObjectModelEvaluator::reset() {
    for (auto& [id, st] : neurons_) {
        st.lif = restingState(st.constants);
        st.spiked = false;
    }
    pending_.clear();
    motorSpikes_.fill(0);
    steps_ = 0;
}

bool ObjectModelEvaluator::spiked(int neuronId) const {
    const auto it = neurons_.find(neuronId);
    return it != neurons_.end() && it->second.spiked;
}

double ObjectModelEvaluator::potential(int neuronId) const {
    const auto it = neurons_.find(neuronId);
    return it != neurons_.end() ? it->second.lif.vMv : std::numeric_limits<double>::quiet_NaN();
}

void ObjectModelEvaluator::step(const SensorFrame& sensors) {
    ++steps_;

    std::map<int, std::size_t> neuronOrder;
    for (std::size_t i = 0; i < net_.neurons().size(); ++i) neuronOrder[net_.neurons()[i].id] = i;

    // Collect the events that arrive now, per postsynaptic neuron.
    std::map<int, std::vector<Arrival>> arriving;
    const auto& synapses = net_.synapses();
    for (std::size_t k = 0; k < synapses.size(); ++k) {
        const Synapse& s = synapses[k];
        auto queue = pending_.find(s.id);
        if (queue == pending_.end())
            continue;
        while (!queue->second.empty() && queue->second.front() == steps_) {
            arriving[s.post].push_back(
                {steps_ - clampedDelay(s), neuronOrder.at(s.pre), k, s.weightMv});
            queue->second.pop_front();
        }
    }

    // Integrate every neuron.
    for (const Neuron& n : net_.neurons()) {
        double inputMv = 0.0;
        auto events = arriving.find(n.id);
        if (events != arriving.end()) {
            std::sort(events->second.begin(), events->second.end(),
                      [](const Arrival& a, const Arrival& b) {
                          return std::tie(a.emittedStep, a.preOrder, a.synapseOrder) <
                                 std::tie(b.emittedStep, b.preOrder, b.synapseOrder);
                      });
            for (const Arrival& e : events->second) inputMv += e.weightMv;
        }
        NeuronState& st = neurons_.at(n.id);
        st.spiked = stepLif(st.lif, st.constants, sensoryStimulus(n, sensors), inputMv);
    }

    // Count motor spikes and send the new spikes down their synapses.
    motorSpikes_.fill(0);
    for (const Neuron& n : net_.neurons()) {
        if (n.kind == NeuronKind::Motor && neurons_.at(n.id).spiked) {
            ++motorSpikes_[static_cast<std::size_t>(n.motor)];
        }
    }
    for (const Synapse& s : synapses) {
        if (s.postSynapse || neurons_.count(s.post) == 0)
            continue;
        const auto pre = neurons_.find(s.pre);
        if (pre != neurons_.end() && pre->second.spiked) {
            pending_[s.id].push_back(steps_ + clampedDelay(s));
        }
    }
}

}  // namespace arbib
