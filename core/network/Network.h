#pragma once
// The object model of a spiking nervous system, in the spirit of Hi-NOON (French & Damper 2001):
// neurons and synapses are objects with stable integer ids ("neuron numbers", "synapse
// numbers") that never change while the network is edited or evolved. This is also the genome
// that evolution manipulates. Evaluation happens on a CompiledNetwork built from it.
//
// Units: membrane potentials and weights in millivolts, times in milliseconds, delays in whole
// neuron integration steps (>= 1). The neuron model itself is documented in
// docs/neuron-model.md and implemented in NeuronModel.h.
#include <QString>
#include <optional>
#include <vector>

namespace arbib {

/// Limits that validate() and the network file reader enforce.
constexpr int kMaxNeurons = 100000;
constexpr int kMaxSynapses = 1000000;
constexpr int kMaxId = 2147483646;          ///< largest neuron or synapse number
constexpr int kMaxDelaySteps = 1000;        ///< longest synaptic delay, in neuron steps
constexpr double kMaxPotentialMv = 1000.0;  ///< |E_L|, |V_th|, |V_reset|, |weight|, gain bound
constexpr double kMaxTimeMs = 1.0e6;        ///< upper bound of tau_m, t_ref and the motor trace tau
constexpr double kMaxMotorGain = 1000.0;
constexpr double kMaxLearningTimeMs = 1.0e9;  ///< upper bound of the plasticity time constants
constexpr double kMaxAssociativeGain = 1000.0;

enum class NeuronKind { Sensory, Inter, Reflex, Motor };
/// Bump: the contact state (1 while the body touches an obstacle, else 0; see SensorFrame::bump).
enum class SensorType { Ir, Light, Bump };
/// Direct: depolarised in proportion to the stimulus (IR: nearness; light: brightness).
/// Inverse: depolarised in proportion to its absence (fires when nothing is sensed).
enum class SensorMode { Direct, Inverse };
enum class MotorRole { LeftForward, LeftReverse, RightForward, RightReverse };

/// Leaky integrate-and-fire parameters of one neuron (see docs/neuron-model.md).
struct NeuronParams {
    double restingMv = -70.0;    ///< E_L, the potential the membrane decays to
    double thresholdMv = -55.0;  ///< V_th, a spike when V >= V_th
    double resetMv = -70.0;      ///< V_reset, potential after a spike
    double tauMs = 20.0;         ///< tau_m, membrane time constant
    /// t_ref; after a spike the neuron is held and its inputs discarded for round(t_ref / h) steps
    double refractoryMs = 10.0;
    double sensorGainMv = 60.0;  ///< sensory neurons only: V_inf - E_L at full stimulus
    bool operator==(const NeuronParams& o) const {
        return restingMv == o.restingMv && thresholdMv == o.thresholdMv && resetMv == o.resetMv &&
               tauMs == o.tauMs && refractoryMs == o.refractoryMs && sensorGainMv == o.sensorGainMv;
    }
};

struct Neuron {
    int id = 0;  ///< neuron number, > 0, unique in the network
    NeuronKind kind = NeuronKind::Inter;
    // Sensory neurons only:
    SensorType sensor = SensorType::Ir;
    int sensorPosition = 0;  ///< 0..7 in the robot's read-out order
    SensorMode mode = SensorMode::Direct;
    // Motor neurons only:
    MotorRole motor = MotorRole::LeftForward;
    NeuronParams params;
    /// Where the diagram drew it, in diagram units; absent = automatic layout.
    std::optional<double> diagramX, diagramY;
    QString label;  ///< free text shown in the diagram, may be empty
};

/// Equality of everything that matters for the neuron's kind: sensor fields are compared only
/// for sensory neurons and the motor role only for motor neurons (the network file stores
/// exactly these fields, so equal neurons are written identically).
bool operator==(const Neuron& a, const Neuron& b);
inline bool operator!=(const Neuron& a, const Neuron& b) {
    return !(a == b);
}

/// Plasticity of a neuron-to-neuron synapse (docs/learning.md has the equations, the update
/// order and where each mechanism comes from). The synapse's weightMv is the baseline w0 of its
/// efficacy; the efficacy e = clamp(w_s + a, minMv, maxMv) is what a spike transmits, with
///  - w_s, the short-term efficacy: each transmitted spike moves it the fraction `habituation`
///    of the way down to minMv (homosynaptic depression); each facilitatory spike adds the
///    facilitatory synapse's weight (presynaptic facilitation, up to maxMv); between events it
///    relaxes to w0 with time constant recoveryMs;
///  - a >= 0, the associative (long-term) part: a facilitatory spike that arrives within
///    pairingWindowMs after a spike of this synapse's presynaptic neuron also adds
///    associativeGain times the facilitatory weight to a (activity-dependent facilitation:
///    classical conditioning); a decays to 0 with time constant associativeTauMs.
struct PlasticParams {
    double habituation = 0.1;            ///< fraction of (w_s - minMv) lost per spike, [0, 1]
    double recoveryMs = 10000.0;         ///< tau of w_s back to w0, ms (> 0)
    double pairingWindowMs = 500.0;      ///< CS-before-US window, ms (>= 0)
    double associativeGain = 1.0;        ///< k_a, dimensionless (>= 0)
    double associativeTauMs = 600000.0;  ///< tau of a back to 0, ms (> 0)
    double minMv = 0.0;                  ///< lower efficacy bound, mV (<= w0)
    double maxMv = 30.0;                 ///< upper efficacy bound, mV (>= w0)
    bool operator==(const PlasticParams& o) const {
        return habituation == o.habituation && recoveryMs == o.recoveryMs &&
               pairingWindowMs == o.pairingWindowMs && associativeGain == o.associativeGain &&
               associativeTauMs == o.associativeTauMs && minMv == o.minMv && maxMv == o.maxMv;
    }
};

/// A connection. Usually pre -> post neuron, optionally plastic. When `postSynapse` is set the
/// synapse is a *facilitatory* synapse (synapse-on-synapse, as in Hi-NOON): it runs from a
/// facilitator neuron onto another synapse instead of a neuron, `post` is 0, and each spike of
/// `pre` raises the target's efficacy by weightMv after delaySteps. It acts only on a plastic
/// target; in a network without plastic synapses (every version-1 file) it has no effect.
/// Evolution does not build either kind yet.
struct Synapse {
    int id = 0;                      ///< synapse number, > 0, unique in the network
    int pre = 0;                     ///< presynaptic neuron id
    int post = 0;                    ///< postsynaptic neuron id (0 for synapse-on-synapse)
    std::optional<int> postSynapse;  ///< target synapse id for synapse-on-synapse connections
    double weightMv = 0.0;  ///< jump of the postsynaptic potential; sign = excitatory/inhibitory
    int delaySteps = 1;  ///< whole neuron steps between the presynaptic spike and its effect, >= 1
    /// Set: a plastic synapse, weightMv is its baseline (neuron-to-neuron synapses only).
    std::optional<PlasticParams> plastic;
};

bool operator==(const Synapse& a, const Synapse& b);
inline bool operator!=(const Synapse& a, const Synapse& b) {
    return !(a == b);
}

/// How motor-neuron spikes become wheel commands (see MotorDecoder.h and docs/neuron-model.md).
struct MotorParams {
    double tauMs = 100.0;  ///< time constant of each motor neuron's activity trace
    double gain = 1.0;     ///< command = clamp(gain * (forward trace - reverse trace), -1, 1)
    bool operator==(const MotorParams& o) const { return tauMs == o.tauMs && gain == o.gain; }
};

/// A network: an ordered set of neurons and synapses with id counters. Editing keeps it valid:
/// removing a neuron removes every synapse attached to it.
class Network {
public:
    const std::vector<Neuron>& neurons() const { return neurons_; }
    const std::vector<Synapse>& synapses() const { return synapses_; }

    /// Adds a neuron. If n.id == 0 a fresh id is assigned; otherwise the id must be unused.
    /// Returns the id. Throws std::invalid_argument on a duplicate id.
    int addNeuron(Neuron n);
    /// Removes neuron `id` and all synapses from, to or onto them (and, transitively, the
    /// synapse-on-synapse connections onto those). Returns false if absent.
    bool removeNeuron(int id);
    /// Adds a synapse (fresh id when s.id == 0). Throws std::invalid_argument when pre/post do
    /// not exist, the id is taken, or delaySteps < 1. A synapse-on-synapse needs post == 0 and
    /// an existing target synapse, which therefore always precedes it in synapses().
    int addSynapse(Synapse s);
    /// Removes synapse `id` and the synapse-on-synapse connections onto it (transitively).
    /// Returns false if absent.
    bool removeSynapse(int id);

    const Neuron* findNeuron(int id) const;
    Neuron* findNeuron(int id);
    const Synapse* findSynapse(int id) const;
    Synapse* findSynapse(int id);

    const MotorParams& motorParams() const { return motor_; }
    void setMotorParams(const MotorParams& p) { motor_ = p; }

    /// Ids that the next addNeuron/addSynapse with id 0 would use (kept in files and
    /// checkpoints so that numbering is reproducible).
    int nextNeuronId() const { return nextNeuronId_; }
    int nextSynapseId() const { return nextSynapseId_; }
    /// Sets the id counters; validate() reports counters not above the largest id in use.
    void setNextIds(int neuron, int synapse);

    /// Human-readable problems (dangling ids, bad ranges, NaN); empty when valid. In a network
    /// that learns (any plastic synapse) every facilitatory synapse must target a plastic one.
    std::vector<QString> validate() const;
    /// Whether any synapse is plastic (the network learns; its file is version 2).
    bool learns() const;
    /// Neurons that are not motor neurons (the size the paper and docs/evolution.md count).
    int nonMotorNeuronCount() const;

    bool operator==(const Network& other) const;
    bool operator!=(const Network& other) const { return !(*this == other); }

private:
    std::vector<Neuron> neurons_;
    std::vector<Synapse> synapses_;
    MotorParams motor_;
    int nextNeuronId_ = 1;
    int nextSynapseId_ = 1;
};

QString toString(NeuronKind k);
QString toString(SensorType t);
QString toString(SensorMode m);
QString toString(MotorRole r);

}  // namespace arbib
