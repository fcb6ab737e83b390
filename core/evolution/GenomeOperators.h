#pragma once
// The genetic operators of French & Damper 2001, section 2.1-2.2, acting directly on the
// network object model (the genome is the Network; there is no separate encoding).
//
// Numbering. Every genome contains the four motor neurons with the fixed neuron numbers
// motorNeuronId(role) = 1..4 (left forward, left reverse, right forward, right reverse); they
// are never deleted. Every individual numbers the neurons it creates from its own counter
// (Network::nextNeuronId(), 5 in a fresh genome), which children inherit (the larger of the
// parents'). All individuals therefore draw from the same sequence 5, 6, 7, ..., so neuron
// numbers coincide across the population and crossover at a common number splits the two
// parents at a comparable point of their construction history.
//
// Plastic genomes (runs with learning, docs/baldwin.md) also carry plastic synapses and
// facilitatory synapses; crossover keeps a facilitatory synapse when its source neuron and its
// target synapse both survive in the child.
//
// Type constraints. Each application of a constructive function obeys the type constraints
// with probability OperatorParams::constraintProbability; otherwise any neuron is an
// admissible postsynaptic target. No synapse connects a neuron to itself and none targets a
// synapse (synapse-on-synapse learning is disabled in evolution, as in the paper).
#include <array>
#include <utility>

#include "evolution/EvolutionConfig.h"
#include "network/Network.h"
#include "util/Rng.h"

namespace arbib {

/// Neuron number of the motor neuron of `role`: 1..4 in MotorRole order.
constexpr int motorNeuronId(MotorRole role) {
    return static_cast<int>(role) + 1;
}
constexpr int kFirstFreeNeuronId = 5;

/// The smallest genome: the four motor neurons, no synapses, counters at 5 and 1.
Network motorOnlyNetwork();

/// The constructive functions of section 2.1. Each returns true when it changed the network
/// and false (network unchanged) when it could not apply: no candidate neuron or synapse, or
/// the safety cap (OperatorParams::maxNeurons/maxSynapses) would be exceeded. Stateless apart
/// from the parameters; all randomness comes from the Rng passed in. Thread-safe for
/// distinct networks and Rngs.
class GenomeOperators {
public:
    explicit GenomeOperators(const OperatorParams& params = {}) : p_(params) {}
    const OperatorParams& params() const { return p_; }

    /// A new neuron without synapses: an interneuron, or (half the time) a sensory neuron
    /// with random position, type and mode.
    bool addNeuron(Network& net, Rng& rng) const;
    /// Removes a random neuron other than the motor neurons, with its synapses.
    bool deleteNeuron(Network& net, Rng& rng) const;
    /// A synapse between two random distinct neurons. Constrained: the presynaptic neuron is
    /// not a motor neuron and the postsynaptic one is a motor, inter- or reflex interneuron.
    bool addSynapse(Network& net, Rng& rng) const;
    bool deleteSynapse(Network& net, Rng& rng) const;
    /// A sensory neuron (position 0-7, IR or light, direct or inverse, all uniform) onto one
    /// random motor or interneuron (reflex interneurons included); unconstrained: onto any
    /// existing neuron.
    bool addSensorTo(Network& net, Rng& rng) const;
    /// A reflex-tagged interneuron (NeuronKind::Reflex) onto the drive motor neurons of one
    /// turn, chosen at random: left forward + right reverse (turn right) or right forward +
    /// left reverse (turn left); unconstrained: onto two random existing neurons.
    bool addTurn(Network& net, Rng& rng) const;
    /// An interneuron onto a random reflex interneuron (fails when there is none);
    /// unconstrained: onto any existing neuron.
    bool addReflex(Network& net, Rng& rng) const;
    /// An interneuron onto a random motor, inter- or reflex interneuron; unconstrained: any.
    bool addInterneuron(Network& net, Rng& rng) const;
    /// An interneuron onto both forward motor neurons; unconstrained: two random neurons.
    bool addForward(Network& net, Rng& rng) const;

    bool apply(GenomeOperator op, Network& net, Rng& rng) const;
    /// Draws a function by OperatorParams::weights (deletions skipped when
    /// `constructiveOnly`) and applies it. Returns the function drawn.
    GenomeOperator applyRandom(Network& net, Rng& rng, bool constructiveOnly = false) const;

    /// The optional weight perturbation: each synapse, with probability `probability`, gets
    /// N(0, sdMv) added, clamped to +-weightMaxMv; a plastic synapse's to its efficacy bounds,
    /// a facilitatory synapse's to [0, facilitationMaxMv] (the learning operators' bound, so
    /// that the two operators agree). Returns the number of synapses changed.
    int perturbWeights(Network& net, Rng& rng, double probability, double sdMv,
                       double facilitationMaxMv) const;

    /// A random synapse weight and delay from the documented ranges.
    double randomWeight(Rng& rng) const;
    int randomDelay(Rng& rng) const;

private:
    bool constrained(Rng& rng) const { return rng.bernoulli(p_.constraintProbability); }
    bool roomFor(const Network& net, int neurons, int synapses) const;
    /// Adds `n` with a fresh number and synapses from it onto each of `targets`.
    int addWithTargets(Network& net, Neuron n, const int* targets, int count, Rng& rng) const;

    OperatorParams p_;
};

/// The functions of plastic genomes (docs/baldwin.md), applied only in runs with learning.
/// Each returns true when it changed the network. Networks stay valid (Network::validate()).
class LearningOperators {
public:
    LearningOperators(const LearningOperatorParams& params, const OperatorParams& caps)
        : p_(params), caps_(caps) {}

    /// A random static neuron-to-neuron synapse becomes plastic with random parameters:
    /// habituation U[0, 0.2], associative gain U[0, 2], the other parameters at their defaults,
    /// bounds widened to hold the weight.
    bool makePlastic(Network& net, Rng& rng) const;
    /// A facilitatory synapse (facilitation U[0, facilitationMaxMv], delay 1-3) onto a random
    /// plastic synapse, from a new sensory neuron (IR, light or bump, random position and mode)
    /// or, half the time, from an existing non-motor neuron. Fails without a plastic synapse.
    bool addFacilitator(Network& net, Rng& rng) const;
    /// One parameter of one random plastic synapse (habituation, associative gain, pairing
    /// window, recovery) multiplied by exp(N(0, 0.5)) and clamped to its documented range, or
    /// the facilitation of one facilitatory synapse likewise.
    bool perturbPlasticity(Network& net, Rng& rng) const;
    /// Draws one of the three by their weights and applies it.
    bool applyRandom(Network& net, Rng& rng) const;

private:
    LearningOperatorParams p_;
    OperatorParams caps_;
};

/// Neuron numbers present in both parents, ascending.
std::vector<int> commonNeuronIds(const Network& a, const Network& b);

/// Single-point crossover at neuron number `point` (section 2.2). Child 1 has parent A's
/// neurons numbered <= point and parent B's numbered > point, with each parent's synapses
/// whose presynaptic neuron it took; child 2 the converse. Synapses whose postsynaptic
/// neuron is not in the child are pruned, never reassigned. Synapse numbers are kept, except
/// that one already used in the child is renumbered from the child's counter. Each child's
/// counters are the larger of the parents', and it takes the motor parameters of the parent
/// that gave its low-numbered part.
std::pair<Network, Network> crossoverAt(const Network& a, const Network& b, int point);

/// Crossover at a random common neuron number, preferring numbers other than the motor
/// neurons' when the parents share any. A child that exceeds the safety caps is replaced by
/// a copy of the corresponding parent.
std::pair<Network, Network> crossover(const Network& a, const Network& b, Rng& rng,
                                      const OperatorParams& caps);

}  // namespace arbib
