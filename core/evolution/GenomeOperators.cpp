#include "evolution/GenomeOperators.h"

#include <algorithm>
#include <set>
#include <vector>

namespace arbib {

namespace {

constexpr std::array<MotorRole, 4> kRoles{MotorRole::LeftForward, MotorRole::LeftReverse,
                                          MotorRole::RightForward, MotorRole::RightReverse};

template <typename T>
const T& pick(const std::vector<T>& v, Rng& rng) {
    return v[static_cast<std::size_t>(rng.bounded(v.size()))];
}

/// Ids of the neurons for which `keep(neuron)` holds.
template <typename Pred>
std::vector<int> neuronIds(const Network& net, Pred keep) {
    std::vector<int> ids;
    ids.reserve(net.neurons().size());
    for (const Neuron& n : net.neurons()) {
        if (keep(n))
            ids.push_back(n.id);
    }
    return ids;
}

bool isTargetOfConstrainedSynapse(const Neuron& n) {
    return n.kind == NeuronKind::Motor || n.kind == NeuronKind::Inter ||
           n.kind == NeuronKind::Reflex;
}

Neuron interneuron(NeuronKind kind = NeuronKind::Inter) {
    Neuron n;
    n.kind = kind;
    return n;
}

Neuron randomSensoryNeuron(Rng& rng) {
    Neuron n;
    n.kind = NeuronKind::Sensory;
    n.sensorPosition = rng.uniformInt(0, 7);
    n.sensor = rng.bernoulli(0.5) ? SensorType::Ir : SensorType::Light;
    n.mode = rng.bernoulli(0.5) ? SensorMode::Direct : SensorMode::Inverse;
    return n;
}

}  // namespace

Network motorOnlyNetwork() {
    Network net;
    for (MotorRole role : kRoles) {
        Neuron n;
        n.id = motorNeuronId(role);
        n.kind = NeuronKind::Motor;
        n.motor = role;
        net.addNeuron(n);
    }
    net.setNextIds(kFirstFreeNeuronId, 1);
    return net;
}

bool GenomeOperators::roomFor(const Network& net, int neurons, int synapses) const {
    return static_cast<int>(net.neurons().size()) + neurons <= p_.maxNeurons &&
           static_cast<int>(net.synapses().size()) + synapses <= p_.maxSynapses;
}

double GenomeOperators::randomWeight(Rng& rng) const {
    const double magnitude = rng.uniform(p_.weightMinMv, p_.weightMaxMv);
    return rng.bernoulli(p_.excitatoryProbability) ? magnitude : -magnitude;
}

int GenomeOperators::randomDelay(Rng& rng) const {
    return rng.uniformInt(p_.delayMinSteps, p_.delayMaxSteps);
}

int GenomeOperators::addWithTargets(Network& net, Neuron n, const int* targets, int count,
                                    Rng& rng) const {
    n.id = 0;
    const int id = net.addNeuron(std::move(n));
    for (int i = 0; i < count; ++i) {
        Synapse s;
        s.pre = id;
        s.post = targets[i];
        s.weightMv = randomWeight(rng);
        s.delaySteps = randomDelay(rng);
        net.addSynapse(s);
    }
    return id;
}

bool GenomeOperators::addNeuron(Network& net, Rng& rng) const {
    if (!roomFor(net, 1, 0))
        return false;
    Neuron n = rng.bernoulli(0.5) ? randomSensoryNeuron(rng) : interneuron();
    addWithTargets(net, std::move(n), nullptr, 0, rng);
    return true;
}

bool GenomeOperators::deleteNeuron(Network& net, Rng& rng) const {
    const auto ids = neuronIds(net, [](const Neuron& n) { return n.kind != NeuronKind::Motor; });
    if (ids.empty())
        return false;
    return net.removeNeuron(pick(ids, rng));
}

bool GenomeOperators::addSynapse(Network& net, Rng& rng) const {
    if (!roomFor(net, 0, 1))
        return false;
    const bool c = constrained(rng);
    const auto pres =
        neuronIds(net, [c](const Neuron& n) { return !c || n.kind != NeuronKind::Motor; });
    if (pres.empty())
        return false;
    const int pre = pick(pres, rng);
    const auto posts = neuronIds(net, [c, pre](const Neuron& n) {
        return n.id != pre && (!c || isTargetOfConstrainedSynapse(n));
    });
    if (posts.empty())
        return false;
    Synapse s;
    s.pre = pre;
    s.post = pick(posts, rng);
    s.weightMv = randomWeight(rng);
    s.delaySteps = randomDelay(rng);
    net.addSynapse(s);
    return true;
}

bool GenomeOperators::deleteSynapse(Network& net, Rng& rng) const {
    if (net.synapses().empty())
        return false;
    const std::size_t i = static_cast<std::size_t>(rng.bounded(net.synapses().size()));
    return net.removeSynapse(net.synapses()[i].id);
}

bool GenomeOperators::addSensorTo(Network& net, Rng& rng) const {
    if (!roomFor(net, 1, 1))
        return false;
    const bool c = constrained(rng);
    const auto targets =
        neuronIds(net, [c](const Neuron& n) { return !c || isTargetOfConstrainedSynapse(n); });
    const int target = pick(targets, rng);  // never empty: the motor neurons qualify
    addWithTargets(net, randomSensoryNeuron(rng), &target, 1, rng);
    return true;
}

bool GenomeOperators::addTurn(Network& net, Rng& rng) const {
    if (!roomFor(net, 1, 2))
        return false;
    std::array<int, 2> targets{};
    if (constrained(rng)) {
        const bool right = rng.bernoulli(0.5);
        targets = right ? std::array<int, 2>{motorNeuronId(MotorRole::LeftForward),
                                             motorNeuronId(MotorRole::RightReverse)}
                        : std::array<int, 2>{motorNeuronId(MotorRole::RightForward),
                                             motorNeuronId(MotorRole::LeftReverse)};
    } else {
        const auto all = neuronIds(net, [](const Neuron&) { return true; });
        targets = {pick(all, rng), pick(all, rng)};
    }
    addWithTargets(net, interneuron(NeuronKind::Reflex), targets.data(), 2, rng);
    return true;
}

bool GenomeOperators::addReflex(Network& net, Rng& rng) const {
    if (!roomFor(net, 1, 1))
        return false;
    const bool c = constrained(rng);
    const auto targets =
        neuronIds(net, [c](const Neuron& n) { return !c || n.kind == NeuronKind::Reflex; });
    if (targets.empty())
        return false;
    const int target = pick(targets, rng);
    addWithTargets(net, interneuron(), &target, 1, rng);
    return true;
}

bool GenomeOperators::addInterneuron(Network& net, Rng& rng) const {
    if (!roomFor(net, 1, 1))
        return false;
    const bool c = constrained(rng);
    const auto targets =
        neuronIds(net, [c](const Neuron& n) { return !c || isTargetOfConstrainedSynapse(n); });
    const int target = pick(targets, rng);
    addWithTargets(net, interneuron(), &target, 1, rng);
    return true;
}

bool GenomeOperators::addForward(Network& net, Rng& rng) const {
    if (!roomFor(net, 1, 2))
        return false;
    std::array<int, 2> targets{motorNeuronId(MotorRole::LeftForward),
                               motorNeuronId(MotorRole::RightForward)};
    if (!constrained(rng)) {
        const auto all = neuronIds(net, [](const Neuron&) { return true; });
        targets = {pick(all, rng), pick(all, rng)};
    }
    addWithTargets(net, interneuron(), targets.data(), 2, rng);
    return true;
}

bool GenomeOperators::apply(GenomeOperator op, Network& net, Rng& rng) const {
    switch (op) {
        case GenomeOperator::AddNeuron:
            return addNeuron(net, rng);
        case GenomeOperator::DeleteNeuron:
            return deleteNeuron(net, rng);
        case GenomeOperator::AddSynapse:
            return addSynapse(net, rng);
        case GenomeOperator::DeleteSynapse:
            return deleteSynapse(net, rng);
        case GenomeOperator::AddSensorTo:
            return addSensorTo(net, rng);
        case GenomeOperator::AddTurn:
            return addTurn(net, rng);
        case GenomeOperator::AddReflex:
            return addReflex(net, rng);
        case GenomeOperator::AddInterneuron:
            return addInterneuron(net, rng);
        case GenomeOperator::AddForward:
            return addForward(net, rng);
    }
    return false;
}

GenomeOperator GenomeOperators::applyRandom(Network& net, Rng& rng, bool constructiveOnly) const {
    auto usable = [constructiveOnly](int i) {
        const auto op = static_cast<GenomeOperator>(i);
        return !constructiveOnly ||
               (op != GenomeOperator::DeleteNeuron && op != GenomeOperator::DeleteSynapse);
    };
    double total = 0.0;
    for (int i = 0; i < kGenomeOperatorCount; ++i) {
        if (usable(i))
            total += p_.weights[static_cast<std::size_t>(i)];
    }
    double x = rng.uniform01() * total;
    int chosen = -1;
    for (int i = 0; i < kGenomeOperatorCount; ++i) {
        const double w = usable(i) ? p_.weights[static_cast<std::size_t>(i)] : 0.0;
        if (w <= 0.0)
            continue;
        chosen = i;  // the last positive weight absorbs rounding at the top end
        if (x < w)
            break;
        x -= w;
    }
    const auto op = chosen < 0 ? GenomeOperator::AddSensorTo : static_cast<GenomeOperator>(chosen);
    apply(op, net, rng);
    return op;
}

int GenomeOperators::perturbWeights(Network& net, Rng& rng, double probability, double sdMv) const {
    if (probability <= 0.0)
        return 0;
    int changed = 0;
    for (std::size_t i = 0; i < net.synapses().size(); ++i) {
        if (!rng.bernoulli(probability))
            continue;
        Synapse* s = net.findSynapse(net.synapses()[i].id);
        s->weightMv =
            std::clamp(s->weightMv + rng.normal(0.0, sdMv), -p_.weightMaxMv, p_.weightMaxMv);
        ++changed;
    }
    return changed;
}

std::vector<int> commonNeuronIds(const Network& a, const Network& b) {
    std::vector<int> ia, ib, common;
    for (const Neuron& n : a.neurons()) ia.push_back(n.id);
    for (const Neuron& n : b.neurons()) ib.push_back(n.id);
    std::sort(ia.begin(), ia.end());
    std::sort(ib.begin(), ib.end());
    std::set_intersection(ia.begin(), ia.end(), ib.begin(), ib.end(), std::back_inserter(common));
    return common;
}

namespace {

/// Child with `low`'s part numbered <= point and `high`'s part numbered > point.
Network splice(const Network& low, const Network& high, int point) {
    Network child;
    child.setMotorParams(low.motorParams());
    for (const Neuron& n : low.neurons()) {
        if (n.id <= point)
            child.addNeuron(n);
    }
    for (const Neuron& n : high.neurons()) {
        if (n.id > point)
            child.addNeuron(n);
    }
    const int nextNeuron = std::max(low.nextNeuronId(), high.nextNeuronId());
    const int nextSynapse = std::max(low.nextSynapseId(), high.nextSynapseId());
    child.setNextIds(nextNeuron, nextSynapse);
    auto take = [&child](const Synapse& s) {
        if (s.postSynapse || child.findNeuron(s.post) == nullptr)
            return;  // pruned
        Synapse copy = s;
        if (child.findSynapse(copy.id) != nullptr)
            copy.id = 0;  // renumbered from the counter
        child.addSynapse(copy);
    };
    for (const Synapse& s : low.synapses()) {
        if (s.pre <= point)
            take(s);
    }
    for (const Synapse& s : high.synapses()) {
        if (s.pre > point)
            take(s);
    }
    return child;
}

bool withinCaps(const Network& net, const OperatorParams& caps) {
    return static_cast<int>(net.neurons().size()) <= caps.maxNeurons &&
           static_cast<int>(net.synapses().size()) <= caps.maxSynapses;
}

}  // namespace

std::pair<Network, Network> crossoverAt(const Network& a, const Network& b, int point) {
    return {splice(a, b, point), splice(b, a, point)};
}

std::pair<Network, Network> crossover(const Network& a, const Network& b, Rng& rng,
                                      const OperatorParams& caps) {
    std::vector<int> common = commonNeuronIds(a, b);
    std::vector<int> free;
    std::copy_if(common.begin(), common.end(), std::back_inserter(free),
                 [](int id) { return id >= kFirstFreeNeuronId; });
    const std::vector<int>& points = free.empty() ? common : free;
    if (points.empty())
        return {a, b};
    auto children = crossoverAt(a, b, pick(points, rng));
    if (!withinCaps(children.first, caps))
        children.first = a;
    if (!withinCaps(children.second, caps))
        children.second = b;
    return children;
}

}  // namespace arbib
