#pragma once
// One evolutionary run of French & Damper 2001 (section 2), generation by generation.
//
// Generation 0 is built with the constructive functions; every later generation from the one
// before: the eliteCount best individuals (by a_j) are copied unchanged, the rest come from a
// mating pool drawn by stochastic universal sampling on F_j = a_j + |min a| and shuffled;
// consecutive parents are crossed over with crossoverProbability (else copied) and every
// child is then mutated. Each generation draws its trials' start poses from the run's Rng,
// then evaluates all individuals in parallel; individual i of generation g is evaluated with
// noise seeded by Rng::derive(runSeed, g, i), so results do not depend on the thread count.
//
// All randomness of breeding comes from one Rng seeded with runSeed(config, run); its state
// after a generation is part of the checkpoint (evolution/EvolutionCheckpoint.h), so a resumed
// run continues bit-identically.
#include <QString>
#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "evolution/EvolutionCheckpoint.h"
#include "evolution/EvolutionConfig.h"
#include "evolution/GenomeOperators.h"
#include "network/Network.h"
#include "util/Rng.h"
#include "world/World.h"

namespace arbib {

class NetworkEvaluator;
class PopulationEvaluator;

/// The statistics of one evaluated generation (one row of stats.csv). Fitness figures are
/// of the scaled accumulator values a_j (section 2.3), not of the shifted F_j.
struct GenerationStats {
    int generation = 0;
    std::int64_t evaluations = 0;  ///< individual evaluations so far in the run, cumulative
    double best = 0.0;
    double mean = 0.0;
    double median = 0.0;
    double min = 0.0;
    double stddev = 0.0;     ///< population standard deviation
    double bestSoFar = 0.0;  ///< largest best over generations 0..generation
    double meanNeurons = 0.0;
    double meanSynapses = 0.0;
    /// Mean pairwise Jaccard distance (0 = all identical, 1 = nothing shared) between the
    /// individuals' structures, each the set of its neurons (number and kind) and its
    /// synapses' (presynaptic, postsynaptic) number pairs.
    double diversity = 0.0;
    double wallTimeS = 0.0;  ///< wall-clock time of this generation (not reproducible)
    bool operator==(const GenerationStats& o) const;
};

/// The seed of run r: Rng::derive(config.seed, r).
std::uint64_t runSeed(const EvolutionConfig& config, int run);

/// The program version written into checkpoints and CSV headers.
QString evolutionProgramVersion();

/// Mean pairwise Jaccard distance of the structures (see GenerationStats::diversity).
double structuralDiversity(const std::vector<Network>& population);

/// One run. Not thread-safe itself; it runs its evaluations on `threads` worker threads.
class EvolutionRun {
public:
    EvolutionRun(const EvolutionConfig& config, const World& world, int run);
    /// Continues from `cp` (its config is used; `world` must be the one it names).
    EvolutionRun(const EvolutionCheckpoint& cp, const World& world);

    /// Worker threads for evaluation; 0 (default) = all cores.
    void setThreads(int threads) { threads_ = threads; }
    int threads() const;

    /// Cooperative cancellation, checked between evaluations: a cancelled generation is
    /// discarded (runGeneration returns false) and the run stays at its last completed one.
    void setCancelFlag(const std::atomic<bool>* cancel) { cancel_ = cancel; }

    /// Scores the generations with `evaluator` (not owned; null, the default: on this run's own
    /// threads). The results are the same either way (evolution/PopulationEvaluator.h).
    void setPopulationEvaluator(PopulationEvaluator* evaluator) {
        populationEvaluator_ = evaluator;
    }

    const EvolutionConfig& config() const { return config_; }
    int run() const { return run_; }
    std::uint64_t seed() const { return seed_; }
    /// Last completed generation, -1 before the first.
    int generation() const { return generation_; }
    bool finished() const { return generation_ + 1 >= config_.generations; }

    /// Breeds (or, first, initialises) and evaluates the next generation. Returns false when
    /// cancelled; then nothing changed.
    bool runGeneration();

    /// Available after a completed generation.
    const GenerationStats& lastStats() const { return stats_; }
    const std::vector<Network>& population() const { return population_; }
    const std::vector<double>& scores() const { return scores_; }
    int bestIndex() const;
    const Network& best() const { return population_[static_cast<std::size_t>(bestIndex())]; }

    EvolutionCheckpoint checkpoint() const;

private:
    /// Runs with learning breed plastic genomes (docs/baldwin.md).
    bool learns() const { return config_.evaluation.learning != LearningMode::Off; }
    std::vector<Network> initialPopulation();
    std::vector<Network> nextPopulation();
    /// F_j for SUS from the population's a_j (less config_.sizePenalty per non-motor neuron
    /// and config_.redundancyPenalty per redundant one) by config_.selection.
    std::vector<double> selectionFitness() const;
    void mutate(Network& child);
    /// Scores `pop`; under Lamarckian learning also writes the learned efficacies back into it.
    bool evaluate(std::vector<Network>& pop, int generation, std::vector<double>& scores);

    EvolutionConfig config_;
    /// The constructive and learning functions of config_, built once for the run.
    GenomeOperators operators_;
    LearningOperators learningOperators_;
    World world_;
    /// The world compiled once for the whole run (built by the first evaluation).
    std::shared_ptr<const NetworkEvaluator> evaluator_;
    int run_ = 0;
    std::uint64_t seed_ = 0;
    Rng rng_;
    int threads_ = 0;
    const std::atomic<bool>* cancel_ = nullptr;
    PopulationEvaluator* populationEvaluator_ = nullptr;
    int generation_ = -1;
    std::int64_t evaluations_ = 0;
    double bestSoFar_ = 0.0;
    std::vector<Network> population_;
    std::vector<double> scores_;
    GenerationStats stats_;
};

}  // namespace arbib
