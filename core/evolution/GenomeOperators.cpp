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

namespace {
/// With OperatorParams::removeOrphans: removes the non-motor neurons that were an end of a
/// synapse in `before` and are an end of none in `net` (left unconnected by a deletion).
void removeOrphans(Network& net, const std::vector<Synapse>& before) {
    std::vector<int> ends;
    for (const Synapse& s : before) {
        if (net.findSynapse(s.id) != nullptr)
            continue;
        ends.push_back(s.pre);
        if (s.post != 0)
            ends.push_back(s.post);
    }
    for (const int id : ends) {
        const Neuron* n = net.findNeuron(id);
        if (n == nullptr || n->kind == NeuronKind::Motor)
            continue;
        const bool connected =
            std::any_of(net.synapses().begin(), net.synapses().end(),
                        [id](const Synapse& s) { return s.pre == id || s.post == id; });
        if (!connected)
            net.removeNeuron(id);
    }
}
}  // namespace

bool GenomeOperators::deleteNeuron(Network& net, Rng& rng) const {
    const auto ids = neuronIds(net, [](const Neuron& n) { return n.kind != NeuronKind::Motor; });
    if (ids.empty())
        return false;
    const std::vector<Synapse> before = p_.removeOrphans ? net.synapses() : std::vector<Synapse>{};
    const bool removed = net.removeNeuron(pick(ids, rng));
    if (p_.removeOrphans)
        removeOrphans(net, before);
    return removed;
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
    const std::vector<Synapse> before = p_.removeOrphans ? net.synapses() : std::vector<Synapse>{};
    const bool removed = net.removeSynapse(net.synapses()[i].id);
    if (p_.removeOrphans)
        removeOrphans(net, before);
    return removed;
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

int GenomeOperators::perturbWeights(Network& net, Rng& rng, double probability, double sdMv,
                                    double facilitationMaxMv) const {
    if (probability <= 0.0)
        return 0;
    int changed = 0;
    for (std::size_t i = 0; i < net.synapses().size(); ++i) {
        if (!rng.bernoulli(probability))
            continue;
        Synapse* s = net.findSynapse(net.synapses()[i].id);
        double lo = -p_.weightMaxMv, hi = p_.weightMaxMv;
        if (s->plastic) {  // a plastic synapse's baseline stays within its efficacy bounds
            lo = std::max(lo, s->plastic->minMv);
            hi = std::min(hi, s->plastic->maxMv);
        } else if (s->postSynapse) {  // a facilitation is never negative
            lo = 0.0;
            hi = std::min(hi, std::max(facilitationMaxMv, 1e-3));
        }
        s->weightMv = std::clamp(s->weightMv + rng.normal(0.0, sdMv), std::min(lo, hi), hi);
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
    // Each parent's synapse id -> its id in the child, for the facilitatory pass.
    std::vector<std::pair<int, int>> lowIds, highIds;
    auto take = [&child](const Synapse& s, std::vector<std::pair<int, int>>& ids) {
        if (s.postSynapse || child.findNeuron(s.post) == nullptr)
            return;  // pruned
        Synapse copy = s;
        if (child.findSynapse(copy.id) != nullptr)
            copy.id = 0;  // renumbered from the counter
        ids.emplace_back(s.id, child.addSynapse(copy));
    };
    for (const Synapse& s : low.synapses()) {
        if (s.pre <= point)
            take(s, lowIds);
    }
    for (const Synapse& s : high.synapses()) {
        if (s.pre > point)
            take(s, highIds);
    }
    // A facilitatory synapse comes with its source neuron's part (as every synapse does) and is
    // kept when its target synapse came into the child from the same parent; else it is pruned.
    auto takeFacilitatory = [&child](const Network& parent, bool lowPart, int cut,
                                     const std::vector<std::pair<int, int>>& ids) {
        for (const Synapse& s : parent.synapses()) {
            if (!s.postSynapse || (lowPart ? s.pre > cut : s.pre <= cut))
                continue;
            int target = 0;
            for (const auto& [from, to] : ids) {
                if (from == *s.postSynapse)
                    target = to;
            }
            const Synapse* t = target != 0 ? child.findSynapse(target) : nullptr;
            if (t == nullptr || !t->plastic || child.findNeuron(s.pre) == nullptr)
                continue;
            Synapse copy = s;
            copy.postSynapse = target;
            if (child.findSynapse(copy.id) != nullptr)
                copy.id = 0;
            child.addSynapse(copy);
        }
    };
    takeFacilitatory(low, true, point, lowIds);
    takeFacilitatory(high, false, point, highIds);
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

namespace {

PlasticParams randomPlastic(Rng& rng, double weightMv) {
    PlasticParams p;
    p.habituation = rng.uniform(0.0, 0.2);
    p.associativeGain = rng.uniform(0.0, 2.0);
    p.minMv = std::min(p.minMv, weightMv);
    p.maxMv = std::max(p.maxMv, weightMv);
    return p;
}

/// x * exp(N(0, 0.5)), clamped to [lo, hi] (x = 0 starts from 1 % of hi).
double perturbed(double x, double lo, double hi, Rng& rng) {
    const double base = x > 0.0 ? x : 0.01 * hi;
    return std::clamp(base * std::exp(rng.normal(0.0, 0.5)), lo, hi);
}

}  // namespace

bool LearningOperators::makePlastic(Network& net, Rng& rng) const {
    std::vector<int> candidates;
    for (const Synapse& s : net.synapses()) {
        if (!s.postSynapse && !s.plastic)
            candidates.push_back(s.id);
    }
    if (candidates.empty())
        return false;
    Synapse& s = *net.findSynapse(pick(candidates, rng));
    s.plastic = randomPlastic(rng, s.weightMv);
    return true;
}

bool LearningOperators::addFacilitator(Network& net, Rng& rng) const {
    std::vector<int> targets;
    for (const Synapse& s : net.synapses()) {
        if (s.plastic)
            targets.push_back(s.id);
    }
    if (targets.empty() || static_cast<int>(net.synapses().size()) + 1 > caps_.maxSynapses)
        return false;
    const int target = pick(targets, rng);
    std::vector<int> existing;
    for (const Neuron& n : net.neurons()) {
        if (n.kind != NeuronKind::Motor)
            existing.push_back(n.id);
    }
    int source = 0;
    if (!existing.empty() && rng.bernoulli(0.5)) {
        source = pick(existing, rng);
    } else {
        if (static_cast<int>(net.neurons().size()) + 1 > caps_.maxNeurons)
            return false;
        Neuron n;
        n.kind = NeuronKind::Sensory;
        n.sensor = static_cast<SensorType>(rng.uniformInt(0, 2));
        n.sensorPosition = n.sensor == SensorType::Bump ? 0 : rng.uniformInt(0, kSensorCount - 1);
        n.mode = rng.bernoulli(0.5) ? SensorMode::Direct : SensorMode::Inverse;
        source = net.addNeuron(n);
    }
    Synapse f;
    f.pre = source;
    f.postSynapse = target;
    f.weightMv = rng.uniform(0.0, p_.facilitationMaxMv);
    f.delaySteps = rng.uniformInt(1, 3);
    net.addSynapse(f);
    return true;
}

bool LearningOperators::perturbPlasticity(Network& net, Rng& rng) const {
    std::vector<int> plastic, facilitatory;
    for (const Synapse& s : net.synapses()) {
        if (s.plastic)
            plastic.push_back(s.id);
        if (s.postSynapse)
            facilitatory.push_back(s.id);
    }
    if (plastic.empty())
        return false;
    const int which = rng.uniformInt(0, facilitatory.empty() ? 3 : 4);
    if (which == 4) {
        Synapse& f = *net.findSynapse(pick(facilitatory, rng));
        f.weightMv = perturbed(f.weightMv, 0.0, std::max(p_.facilitationMaxMv, 1e-3), rng);
        return true;
    }
    PlasticParams& p = *net.findSynapse(pick(plastic, rng))->plastic;
    switch (which) {
        case 0:
            p.habituation = perturbed(p.habituation, 0.0, 1.0, rng);
            break;
        case 1:
            p.associativeGain = perturbed(p.associativeGain, 0.0, 10.0, rng);
            break;
        case 2:
            p.pairingWindowMs = perturbed(p.pairingWindowMs, 0.0, 5000.0, rng);
            break;
        default:
            p.recoveryMs = perturbed(p.recoveryMs, 100.0, 600000.0, rng);
            break;
    }
    return true;
}

bool LearningOperators::applyRandom(Network& net, Rng& rng) const {
    const double w[3] = {p_.makePlasticWeight, p_.addFacilitatorWeight, p_.perturbWeight};
    const double total = w[0] + w[1] + w[2];
    if (!(total > 0.0))
        return false;
    double x = rng.uniform01() * total;
    int chosen = 2;
    for (int i = 0; i < 3; ++i) {
        if (w[i] > 0.0 && x < w[i]) {
            chosen = i;
            break;
        }
        x -= w[i];
    }
    switch (chosen) {
        case 0:
            return makePlastic(net, rng);
        case 1:
            return addFacilitator(net, rng);
        default:
            return perturbPlasticity(net, rng);
    }
}

}  // namespace arbib
