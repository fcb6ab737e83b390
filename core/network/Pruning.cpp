#include "network/Pruning.h"

#include <algorithm>
#include <unordered_map>

namespace arbib {

namespace {

bool firesWithoutInput(const Neuron& n) {
    return n.params.restingMv >= n.params.thresholdMv;
}

/// Marks every neuron reachable from a marked one along `edges` (adjacency by index).
void propagate(std::vector<char>& mark, const std::vector<std::vector<int>>& edges) {
    std::vector<int> stack;
    for (int i = 0; i < static_cast<int>(mark.size()); ++i) {
        if (mark[static_cast<std::size_t>(i)])
            stack.push_back(i);
    }
    while (!stack.empty()) {
        const int i = stack.back();
        stack.pop_back();
        for (int j : edges[static_cast<std::size_t>(i)]) {
            if (!mark[static_cast<std::size_t>(j)]) {
                mark[static_cast<std::size_t>(j)] = 1;
                stack.push_back(j);
            }
        }
    }
}

}  // namespace

PruningResult pruneNetwork(const Network& net) {
    const std::vector<Neuron>& neurons = net.neurons();
    const std::size_t n = neurons.size();
    std::unordered_map<int, int> index;
    for (std::size_t i = 0; i < n; ++i) index.emplace(neurons[i].id, static_cast<int>(i));

    std::vector<std::vector<int>> forward(n), backward(n);
    for (const Synapse& s : net.synapses()) {
        if (s.postSynapse)
            continue;
        const auto pre = index.find(s.pre);
        const auto post = index.find(s.post);
        if (pre == index.end() || post == index.end())
            continue;
        forward[static_cast<std::size_t>(pre->second)].push_back(post->second);
        backward[static_cast<std::size_t>(post->second)].push_back(pre->second);
    }

    std::vector<char> fed(n, 0), reachesMotor(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        fed[i] = neurons[i].kind == NeuronKind::Sensory || firesWithoutInput(neurons[i]);
        reachesMotor[i] = neurons[i].kind == NeuronKind::Motor;
    }
    propagate(fed, forward);
    propagate(reachesMotor, backward);
    // A facilitator acts on the motors through the synapse it facilitates (docs/learning.md): a
    // fed neuron with a facilitatory synapse onto a plastic synapse between two kept neurons is
    // kept too, with whatever feeds it. Facilitatory synapses act only in a network that learns.
    if (net.learns()) {
        for (bool changed = true; changed;) {
            changed = false;
            for (const Synapse& s : net.synapses()) {
                if (!s.postSynapse)
                    continue;
                const Synapse* target = net.findSynapse(*s.postSynapse);
                const auto pre = index.find(s.pre);
                if (target == nullptr || !target->plastic || pre == index.end())
                    continue;
                const auto tPre = index.find(target->pre);
                const auto tPost = index.find(target->post);
                if (tPre == index.end() || tPost == index.end())
                    continue;
                const auto kept = [&](int i) {
                    return fed[static_cast<std::size_t>(i)] && reachesMotor[static_cast<std::size_t>(i)];
                };
                const auto f = static_cast<std::size_t>(pre->second);
                if (kept(tPre->second) && kept(tPost->second) && fed[f] && !reachesMotor[f]) {
                    reachesMotor[f] = 1;
                    changed = true;
                }
            }
            if (changed)
                propagate(reachesMotor, backward);
        }
    }

    PruningResult r;
    r.network = net;
    for (std::size_t i = 0; i < n; ++i) {
        const Neuron& nr = neurons[i];
        if (nr.kind == NeuronKind::Motor) {
            ++r.motorNeurons;
            continue;
        }
        ++r.neuronsBefore;
        (fed[i] && reachesMotor[i] ? r.kept : r.removed).push_back(nr.id);
    }
    const std::size_t synapsesBefore = net.synapses().size();
    for (int id : r.removed) r.network.removeNeuron(id);
    // Among the kept neurons, a synapse from a motor neuron that nothing drives is inert too.
    std::vector<int> inert;
    for (const Synapse& s : r.network.synapses()) {
        if (!s.postSynapse && !fed[static_cast<std::size_t>(index.at(s.pre))])
            inert.push_back(s.id);
    }
    for (int id : inert) r.network.removeSynapse(id);
    r.removedSynapses = static_cast<int>(synapsesBefore - r.network.synapses().size());
    r.neuronsAfter = static_cast<int>(r.kept.size());
    std::sort(r.kept.begin(), r.kept.end());
    std::sort(r.removed.begin(), r.removed.end());
    return r;
}

}  // namespace arbib
