#pragma once
// Removal of the redundant components of an evolved nervous system, as French & Damper (2001,
// section 3, Figure 2) do before they count neurons: components that "have no sensory input or
// are disconnected from postsynaptic targets" perform no function and are leftovers of the
// evolutionary process.
//
// A non-motor neuron is kept when it is reachable along synapses from a source (a sensory
// neuron, itself included; or a neuron whose resting potential is at or above its threshold,
// which fires without input) AND a motor neuron is reachable from it. Motor neurons are always
// kept. A synapse between two kept neurons is kept unless its presynaptic neuron is a motor
// neuron that no source reaches (so it lies on a source-to-motor path); every other synapse,
// and every synapse-on-synapse connection onto a removed synapse, goes.
//
// A removed neuron either never fires (no source reaches it: at rest it stays below threshold)
// or can influence no motor neuron, so the pruned network drives the robot exactly as the
// original does (spike for spike on the motor neurons; tested).
#include <vector>

#include "network/Network.h"

namespace arbib {

struct PruningResult {
    Network network;           ///< the pruned network (ids and id counters unchanged)
    std::vector<int> kept;     ///< ids of the kept non-motor neurons, ascending
    std::vector<int> removed;  ///< ids of the removed neurons, ascending
    int removedSynapses = 0;
    int neuronsBefore = 0;  ///< non-motor neurons before pruning
    int neuronsAfter = 0;   ///< non-motor neurons after pruning (the paper's "7 neurons")
    int motorNeurons = 0;   ///< motor neurons (never removed)
};

/// Prunes `net` as described above. Pure; thread-safe.
PruningResult pruneNetwork(const Network& net);

}  // namespace arbib
