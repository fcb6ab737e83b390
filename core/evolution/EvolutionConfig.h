#pragma once
// Every parameter of an evolutionary run (French & Damper 2001, section 2), as one value type
// with documented defaults, and its versioned JSON file ("format": "arbib-evolution-config",
// "version": 1). docs/evolution.md explains each choice. Execution settings that do not change
// the result (thread count, output directory) are deliberately not part of it.
#include <QByteArray>
#include <QJsonObject>
#include <QString>
#include <array>
#include <cstdint>
#include <vector>

#include "robot/Khepera.h"

namespace arbib {

/// The nine constructive functions of section 2.1, in the order of OperatorWeights.
enum class GenomeOperator {
    AddNeuron,
    DeleteNeuron,
    AddSynapse,
    DeleteSynapse,
    AddSensorTo,
    AddTurn,
    AddReflex,
    AddInterneuron,
    AddForward,
};
constexpr int kGenomeOperatorCount = 9;
/// "add_neuron", "add_sensor_to", ... as in the paper and the configuration file.
QString toString(GenomeOperator op);

/// Parameters of the constructive functions (section 2.1) and of mutation (section 2.2).
struct OperatorParams {
    /// Probability that an application of a constructive function obeys the type constraints
    /// (e.g. a sensory neuron onto a motor or interneuron); otherwise any neuron is a target.
    double constraintProbability = 0.7;
    /// New synapses: |weight| uniform in [weightMinMv, weightMaxMv) mV, excitatory with
    /// probability excitatoryProbability, else inhibitory (negative).
    double weightMinMv = 8.0;
    double weightMaxMv = 30.0;
    double excitatoryProbability = 0.75;
    /// New synapses: delay uniform in [delayMinSteps, delayMaxSteps] neuron steps.
    int delayMinSteps = 1;
    int delayMaxSteps = 3;
    /// Safety caps on genome size; a constructive function that would exceed them does nothing.
    int maxNeurons = 40;
    int maxSynapses = 120;
    /// Relative probabilities with which mutation and initialisation pick each function,
    /// indexed by GenomeOperator. delete_neuron 9 outweighs the 6.5 of the neuron-creating
    /// functions, so that genome size is bounded by selection, not by maxNeurons
    /// (docs/evolution.md, "Genome size").
    std::array<double, kGenomeOperatorCount> weights{0.5, 9.0, 1.0, 2.0, 2.0, 1.0, 1.0, 1.0, 1.0};
    /// A deletion (delete_neuron, delete_synapse) also removes the non-motor neurons it leaves
    /// without any synapse (docs/evolution.md, "Genome size"). Off by default and written only
    /// when on, so earlier files keep their hash.
    bool removeOrphans = false;

    bool operator==(const OperatorParams& o) const;
};

enum class StartPoses {
    WorldDefault,  ///< every trial starts at the world's robotStart pose
    Random,        ///< per generation, one random clear pose per trial from the run's Rng
    /// The world's start position, heading away from the nearest arena side (the paper's real
    /// test: "facing away from the nearest wall").
    AwayFromWall,
};
/// "world", "random", "away".
QString toString(StartPoses s);

/// Ontogenetic learning during evaluation (docs/baldwin.md).
enum class LearningMode {
    Off,         ///< plastic synapses frozen at their baselines (the paper's condition)
    Baldwinian,  ///< plastic synapses learn; every trial starts from the genome's baselines
    /// As Baldwinian, and the efficacies learned in the last trial are written back into the
    /// genome's baselines before breeding (Lamarckian inheritance).
    Lamarckian,
};
/// "off", "baldwinian", "lamarckian".
QString toString(LearningMode m);

/// The constructive functions of plastic genomes (docs/baldwin.md), used only when the
/// evaluation's learning mode is not Off, so that runs without learning draw exactly the random
/// numbers they always drew.
struct LearningOperatorParams {
    /// Each child gets EvolutionConfig::mutationAttempts chances, each taken with this
    /// probability, to undergo one learning function drawn by the weights below.
    double mutationProbability = 0.3;
    double makePlasticWeight = 1.0;     ///< make_plastic: a static synapse becomes plastic
    double addFacilitatorWeight = 1.0;  ///< add_facilitator: a facilitatory synapse onto one
    double perturbWeight = 1.0;         ///< perturb_plasticity: one parameter of one synapse
    double facilitationMaxMv = 3.0;     ///< facilitation of new facilitatory synapses, U[0, max]
    bool operator==(const LearningOperatorParams& o) const;
};

/// Which control steps the contact term k_c counts (docs/evolution.md, `contact_count`).
enum class ContactCount {
    Bump,  ///< steps whose move hit an obstacle (the trace's collision column > 0)
    /// Those, and the steps in which any IR sensor the network saw read its maximum 1023: the
    /// bump as a real Khepera, which has no bump switch, can detect it (Michel's model
    /// saturates a side sensor for a wall within about 21 mm of the body, a front one 24 mm).
    SaturatedIr,
    /// The steps that bumped, as Bump, and such a step also earns nothing else: its IR, light
    /// and motor values are left out of the accumulators (T still counts it), as if the move
    /// KSim cancels had not been made. A robot pressed against a wall then scores about 0
    /// instead of far below 0, which keeps the population's min a_j, and so the paper's shift
    /// F = a + |min a|, from flattening selection (docs/reproduction.md).
    Forfeit,
    /// The steps that bumped, as Bump, and a step in which any IR sensor the network saw read
    /// 1023 earns no drive: its motor spikes are left out of M (its IR and light values count).
    /// Driving pays only at a distance from obstacles at which no sensor saturates.
    SaturatedNoDrive,
};
/// "bump", "saturated_ir", "forfeit", "saturated_no_drive".
QString toString(ContactCount c);

/// Default k_c: the cost of one control step in contact with an obstacle (docs/evolution.md).
constexpr double kDefaultContactCoefficient = -5.0;

/// The evaluation of section 2.3.
struct EvaluationParams {
    /// T, control steps per trial (30 ms each: 60 s, long enough to meet two corners of
    /// `arena` from its start pose, so that a network must handle walls, not only one wall).
    int steps = 2000;
    int trials = 1;  ///< a_j is the mean of a over the trials
    /// From the world's start pose, as the paper's runs start (Figure 7: lower right, facing up).
    StartPoses startPoses = StartPoses::WorldDefault;
    /// k0..k7 on the IR sums R_i, k8..k15 on the light sums L_i, k16..k19 on the motor
    /// spike counts M_lf, M_lr, M_rf, M_rr. Defaults: obstacleAvoidanceCoefficients().
    std::array<double, 20> k{};
    /// Simulation settings for the evaluation (see SimulationParams).
    double controlPeriodS = 0.030;
    int neuronSubsteps = 3;
    double maxWheelSpeed = 0.08;
    bool sensorNoise = true;
    bool motorNoise = true;
    /// How contacts are resolved (docs/robot-model.md): KSim's rule by default, as in the
    /// paper's simulator.
    ContactModel contact = ContactModel::KSim;
    /// k_c, added to a_j for every control step in which the robot bumped (the trace's
    /// collision column > 0), divided by T like the other terms. 0 in the paper's fitness;
    /// negative in the default (-5, docs/evolution.md) so that following a wall in contact does
    /// not pay.
    double contactCoefficient = kDefaultContactCoefficient;
    /// What C counts; written to the file only when not Bump (hashes of earlier files hold).
    ContactCount contactCount = ContactCount::Bump;
    /// KSim's IR noise order (KheperaParams::ksimSaturation).
    bool ksimSaturation = false;
    LearningMode learning = LearningMode::Off;
    /// IR model of each trial, trial t using trialIrModels[t % size]; empty = Michel 1996 for
    /// every trial. A way to vary the body between lifetimes (docs/baldwin.md).
    std::vector<IrModel> trialIrModels;
    /// The body evaluated (`robot`: "khepera", "epuck"; docs/robot-model.md, "The e-puck"):
    /// its radius, wheel base and sensors (KheperaParams::body, setBody()). Written to the file
    /// only when not the Khepera (hashes of earlier files hold).
    RobotKind robot = RobotKind::Khepera;

    EvaluationParams();
    bool operator==(const EvaluationParams& o) const;
};

/// The default coefficients (obstacle avoidance with a wall alongside rewarded;
/// docs/evolution.md). IR per raw unit and sensor position: the side sensors 0 and 5
/// +0.002 (a wall alongside a moving robot earns up to 2 per step, less than driving
/// earns), the front sensors 2, 3 and the back sensors 6, 7 -0.002 and the diagonals 1, 4
/// -0.001 (so a robot pressed or backed into a corner loses more than its sides earn).
/// Light 0. Forward motor spikes +1, reverse -1 (M_l and M_r measure net drive, so spinning on
/// the spot earns nothing).
std::array<double, 20> obstacleAvoidanceCoefficients();

/// How a_j becomes the F_j that SUS samples by (docs/evolution.md, `selection`).
enum class SelectionScaling {
    Shift,  ///< F = a + |min a|, the paper's (section 2.3)
    Rank,   ///< linear ranking, best expects `selection_pressure` offspring
    Sigma,  ///< sigma truncation, F = max(0, a - (mean - 2 sd))
};
/// "shift", "rank", "sigma".
QString toString(SelectionScaling s);

struct EvolutionConfig {
    int populationSize = 100;  ///< P (paper: 100)
    int generations = 100;     ///< generations per run, including the initial one (paper: 100)
    int runs = 10;             ///< independent runs (paper: 10)
    std::uint64_t seed = 1;    ///< master seed; run r uses Rng::derive(seed, r). At most 2^53.
    QString world = QStringLiteral("arena");  ///< built-in world name or world file

    int eliteCount = 2;                 ///< best individuals copied unchanged (elitism)
    /// The fitness SUS samples by; written to the file only when not Shift, and
    /// selectionPressure only with Rank (hashes of earlier files hold).
    SelectionScaling selection = SelectionScaling::Shift;
    double selectionPressure = 2.0;  ///< Rank: expected offspring of the best, in [1, 2]
    /// Parsimony pressure: selection (not elitism, not the reported a_j) ranks or scales
    /// a_j - sizePenalty * (non-motor neurons). Fitness units per neuron; written only when
    /// not 0 (hashes of earlier files hold).
    double sizePenalty = 0.0;
    /// The same, per redundant neuron only (one that pruning removes, network/Pruning.h:
    /// reached by no source or reaching no motor neuron), so that the neurons the behaviour
    /// uses cost nothing. Written only when not 0.
    double redundancyPenalty = 0.0;
    double crossoverProbability = 0.7;  ///< per pair of SUS-selected parents
    /// Each child gets mutationAttempts chances, each taken with mutationProbability, to
    /// undergo one constructive function drawn by OperatorParams::weights.
    double mutationProbability = 0.5;
    int mutationAttempts = 2;
    /// Optional perturbation (off by default): each synapse weight, with this probability,
    /// gets a normal deviate of sd weightPerturbationSdMv added (clamped to +-weightMaxMv).
    double weightPerturbationProbability = 0.0;
    double weightPerturbationSdMv = 3.0;
    /// Initial individuals: the four motor neurons plus a number of constructive functions
    /// (uniform in [initialOperatorsMin, initialOperatorsMax]) drawn by the weights, with
    /// deletions excluded.
    int initialOperatorsMin = 3;
    int initialOperatorsMax = 8;

    OperatorParams operators;
    LearningOperatorParams learningOperators;
    EvaluationParams evaluation;

    bool operator==(const EvolutionConfig& o) const;
    bool operator!=(const EvolutionConfig& o) const { return !(*this == o); }
};

/// The configuration as a JSON object, with "format" and "version" members.
QJsonObject evolutionConfigToJson(const EvolutionConfig& config);
/// Strict reading: unknown members are refused, missing members take the defaults, every
/// number is range-checked. Throws InputError naming `source` and the key.
EvolutionConfig evolutionConfigFromJson(const QJsonObject& root, const QString& source);
EvolutionConfig parseEvolutionConfig(const QByteArray& data, const QString& source);
EvolutionConfig readEvolutionConfigFile(const QString& path);
void writeEvolutionConfigFile(const QString& path, const EvolutionConfig& config);
/// The file's bytes (sorted keys, indented, trailing newline).
QByteArray evolutionConfigBytes(const EvolutionConfig& config);

/// Throws InputError(source, ...) when values are inconsistent (e.g. elites >= population).
void checkEvolutionConfig(const EvolutionConfig& config, const QString& source);

/// FNV-1a 64 of the compact canonical JSON of the configuration: equal for equal configs.
std::uint64_t configHash(const EvolutionConfig& config);
/// The hash as 16 lower-case hex digits.
QString configHashString(const EvolutionConfig& config);

}  // namespace arbib
