#pragma once
// The reproduction of French & Damper 2001 (sections 3 and 5) as one batch, shared by
// `arbib reproduce` and its tests: evolve R runs (an EvolutionJob under DIR/evolution), then
// for each run's final best network a test run of 10019 control steps (the length of the
// paper's logged run) in the evolution's world from the world's start pose, its behaviour
// class, and the network pruned of redundant components with its neuron counts.
// Layout (docs/reproduction.md):
//   DIR/evolution/...            the evolution job, exactly as `arbib evolve` writes it
//   DIR/runs/run-XX/best.json    the run's final best network (arbib-network)
//   DIR/runs/run-XX/pruned.json  the same, pruned (network/Pruning.h)
//   DIR/runs/run-XX/trace.csv    the test run's trace and spikes (sim/TraceIO.h)
//   DIR/runs/run-XX/spikes.csv
//   DIR/summary.csv, DIR/summary.md
// Figures are rendered by the widgets layer (widgets/figures) into DIR/figures/.
#include <QString>
#include <QStringList>
#include <atomic>
#include <cstdint>
#include <functional>
#include <vector>

#include "evolution/EvolutionConfig.h"
#include "evolution/EvolutionJob.h"
#include "network/Network.h"
#include "network/Pruning.h"
#include "sim/Behaviour.h"
#include "sim/Simulation.h"
#include "world/World.h"

namespace arbib {

/// The two experiments of the paper.
enum class ReproductionPreset {
    /// section 3: obstacle-avoidance fitness in `arena` (the default coefficients), selection
    /// by rank
    Wall,
    Phototaxis,  ///< section 5: the same plus light coefficients rewarding brightness, in `lamps`
    /// The paper's sign pattern only: every IR coefficient <= 0 (obstacle avoidance), light 0,
    /// forward spikes > 0, reverse < 0, no contact term; KSim contacts.
    Paper,
};
QString toString(ReproductionPreset p);  ///< "wall", "phototaxis", "paper"
/// Inverse of toString(); false (and `out` untouched) for an unknown name.
bool reproductionPresetFromString(const QString& name, ReproductionPreset& out);

/// Light coefficient k8..k15 of the phototaxis preset, per raw light unit. Raw light values are
/// LOW when bright (~50 at a lamp, ~500 in the dark), so rewarding brightness needs a negative
/// coefficient: a sensor in the dark costs 500 * 0.01 = 5 per step, one at a lamp 0.5, so a lamp
/// in view of two sensors is worth 9 per step, more than driving along a wall earns (up to 5;
/// docs/reproduction.md).
constexpr double kPhototaxisLightCoefficient = -0.01;

/// The evolution configuration of a preset: the defaults (EvolutionConfig{}) with selection
/// by rank (SelectionScaling::Rank, pressure 2) and redundancyPenalty 0.1 for Wall; the
/// defaults with world "lamps" and
/// k8..k15 = kPhototaxisLightCoefficient for Phototaxis; the defaults with
/// paperCoefficients() and no contact term for Paper. Phototaxis and Paper keep the paper's
/// shift (docs/reproduction.md, "Third round").
EvolutionConfig presetConfig(ReproductionPreset p);

/// The coefficients of the paper preset: IR k0..k7 = kPaperIrCoefficient (obstacle avoidance,
/// "bump sensors have a negative coefficient"), light 0, forward spikes +1, reverse -1.
std::array<double, 20> paperCoefficients();
constexpr double kPaperIrCoefficient = -0.0005;

struct ReproductionOptions {
    QString outDir;
    int threads = 0;        ///< evaluation threads; 0 = all cores
    bool resume = false;    ///< continue the evolution job in outDir/evolution
    bool force = false;     ///< replace what an earlier reproduction wrote in outDir
    int testSteps = 10019;  ///< control steps of each best network's test run
    QString preset;         ///< preset name, recorded in summary.md
    QString commandLine;    ///< recorded in summary.md
    /// Runs firstRun..lastRun only (lastRun < 0, default: all), into outDir shared with other
    /// processes: evolved and tested, but no summary (collectReproduction writes it).
    int firstRun = 0;
    int lastRun = -1;
    bool selects() const { return lastRun >= 0; }
    /// Scores the evolution's generations when set (not owned; EvolutionJobOptions::evaluator).
    PopulationEvaluator* evaluator = nullptr;
};

/// One more test of a run's final best network: from another start pose, or with the real
/// Khepera II's IR calibration (docs/reproduction.md, "Robustness and transfer").
struct RobustnessTrial {
    QString name;  ///< "centre", "lower_left", "upper_left", "upper_right", "khepera2"
    Pose start;
    bool kheperaII = false;
    Behaviour behaviour = Behaviour::Other;
    double collisionFraction = 0.0;
};

/// The fixed list of extra start poses: the centre of the arena facing +x, then the three
/// corner regions other than the built-in worlds' start (15 % of the arena's size from both
/// sides), each facing the centre, i.e. away from its two nearest walls. Names as in
/// RobustnessTrial; the Khepera II trial starts from the world's start pose.
std::vector<RobustnessTrial> robustnessTrials(const World& world);

/// One run's final best network, tested.
struct ReproductionRunResult {
    int run = 0;
    std::uint64_t seed = 0;    ///< the run's seed (runSeed); also seeds the test run's noise
    int generation = 0;        ///< the generation the network is the best of (the last)
    double bestFitness = 0.0;  ///< its a_j in that generation
    double bestSoFar = 0.0;    ///< the run's best a_j over all generations
    Network best;
    PruningResult pruning;
    BehaviourReport report;
    std::vector<StepRecord> trace;  ///< the test run
    std::vector<SpikeEvent> spikes;
    /// The same network from robustnessTrials(), same steps and noise seed.
    std::vector<RobustnessTrial> robustness;
};

/// The behaviour a preset's headline counts: phototaxis in a world with lit lamps, else
/// wall-following.
Behaviour targetBehaviour(const World& world);

/// Best and mean a_j per generation, read from a stats.csv.
struct FitnessHistory {
    std::vector<int> generation;
    std::vector<double> best;
    std::vector<double> mean;
};
/// Reads the generation, best and mean columns of `DIR/evolution/run-XX/stats.csv`; throws
/// InputError naming the file and line.
FitnessHistory readFitnessHistory(const QString& statsPath);

/// The directory of run r's test files: DIR/runs/run-XX.
QString reproductionRunDirectory(const QString& outDir, int run);
/// DIR/evolution.
QString reproductionEvolutionDirectory(const QString& outDir);

/// Tests `best` as run `run` of `config` would: `steps` control steps in `world` from its
/// start pose, noise seeded with runSeed(config, run); classifies and prunes it.
ReproductionRunResult testBestNetwork(const EvolutionConfig& config, const World& world, int run,
                                      const Network& best, int steps);

/// Writes a result's files into reproductionRunDirectory(outDir, run) (atomically).
void writeRunFiles(const QString& outDir, const ReproductionRunResult& r,
                   const QStringList& comments);

/// Number of runs whose test run is classified as `b`.
int countBehaviour(const std::vector<ReproductionRunResult>& results, Behaviour b);

/// The header of summary.csv, comma-separated.
QString summaryCsvHeader();
/// summary.csv and summary.md, both written atomically into outDir.
void writeSummary(const QString& outDir, const EvolutionConfig& config, const World& world,
                  const ReproductionOptions& options,
                  const std::vector<ReproductionRunResult>& results, double wallTimeS);

/// Reported after each generation of the evolution and after each test run.
struct ReproductionProgress {
    enum class Stage { Evolution, Testing } stage = Stage::Evolution;
    EvolutionProgress evolution;  ///< Stage::Evolution
    int testedRun = 0;            ///< Stage::Testing: the run just tested
};

/// The whole batch: checks the output directory (refused when it exists and is not empty
/// unless resume or force: InputError), evolves (or resumes) under DIR/evolution, tests every
/// run's final best, writes the run files and the summary. Returns false when cancelled (the
/// evolution can be resumed); `results` then stays empty.
bool runReproduction(const EvolutionConfig& config, const World& world,
                     const ReproductionOptions& options,
                     std::vector<ReproductionRunResult>& results,
                     const std::atomic<bool>* cancel = nullptr,
                     const std::function<void(const ReproductionProgress&)>& progress = {});

/// The summary of a reproduction whose runs were produced separately (ReproductionOptions's
/// run selection, e.g. one Slurm array task per run; docs/cluster.md): checks that every run
/// of DIR/evolution finished (InputError naming the first that did not), tests every run's
/// final best again (the test is deterministic, so the run files are rewritten with the same
/// bytes) and writes the summary, as runReproduction would have. Returns false when cancelled.
bool collectReproduction(const EvolutionConfig& config, const World& world,
                         const ReproductionOptions& options,
                         std::vector<ReproductionRunResult>& results,
                         const std::atomic<bool>* cancel = nullptr,
                         const std::function<void(const ReproductionProgress&)>& progress = {});

}  // namespace arbib
