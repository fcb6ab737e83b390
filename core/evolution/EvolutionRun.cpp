#include "evolution/EvolutionRun.h"

#include <QCoreApplication>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <thread>

#include "evolution/Fitness.h"
#include "evolution/GenomeOperators.h"
#include "evolution/PopulationEvaluator.h"
#include "evolution/SusSelection.h"
#include "network/Pruning.h"

#ifndef ARBIB_EVOLUTION_VERSION
#define ARBIB_EVOLUTION_VERSION "unknown"
#endif

namespace arbib {

namespace {

/// The sorted set of structure tokens of a network (see GenerationStats::diversity).
std::vector<std::uint64_t> structureTokens(const Network& net) {
    std::vector<std::uint64_t> t;
    t.reserve(net.neurons().size() + net.synapses().size());
    for (const Neuron& n : net.neurons()) {
        t.push_back((static_cast<std::uint64_t>(n.id) << 2) |
                    static_cast<std::uint64_t>(static_cast<int>(n.kind)));
    }
    for (const Synapse& s : net.synapses()) {
        t.push_back((1ull << 63) | (static_cast<std::uint64_t>(s.pre) << 31) |
                    static_cast<std::uint64_t>(s.post));
    }
    std::sort(t.begin(), t.end());
    t.erase(std::unique(t.begin(), t.end()), t.end());
    return t;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

bool GenerationStats::operator==(const GenerationStats& o) const {
    return generation == o.generation && evaluations == o.evaluations && best == o.best &&
           mean == o.mean && median == o.median && min == o.min && stddev == o.stddev &&
           bestSoFar == o.bestSoFar && meanNeurons == o.meanNeurons &&
           meanSynapses == o.meanSynapses && diversity == o.diversity;
}

std::uint64_t runSeed(const EvolutionConfig& config, int run) {
    return Rng::derive(config.seed, static_cast<std::uint64_t>(run));
}

QString evolutionProgramVersion() {
    return QStringLiteral(ARBIB_EVOLUTION_VERSION);
}

double structuralDiversity(const std::vector<Network>& population) {
    const std::size_t n = population.size();
    if (n < 2)
        return 0.0;
    // Each structure as a bit set over the population's distinct tokens: |A and B| is then a
    // popcount instead of a merge, with exactly the counts (and so the sum) of the merge.
    std::vector<std::vector<std::uint64_t>> tokens;
    tokens.reserve(n);
    std::vector<std::uint64_t> all;
    for (const Network& net : population) {
        tokens.push_back(structureTokens(net));
        all.insert(all.end(), tokens.back().begin(), tokens.back().end());
    }
    std::sort(all.begin(), all.end());
    all.erase(std::unique(all.begin(), all.end()), all.end());
    const std::size_t words = (all.size() + 63) / 64;
    std::vector<std::uint64_t> bits(n * words, 0);
    for (std::size_t i = 0; i < n; ++i) {
        std::uint64_t* row = &bits[i * words];
        for (std::uint64_t t : tokens[i]) {
            const auto k =
                static_cast<std::size_t>(std::lower_bound(all.begin(), all.end(), t) - all.begin());
            row[k / 64] |= std::uint64_t{1} << (k % 64);
        }
    }
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint64_t* a = &bits[i * words];
        for (std::size_t j = i + 1; j < n; ++j) {
            const std::uint64_t* b = &bits[j * words];
            std::size_t common = 0;
            for (std::size_t w = 0; w < words; ++w)
                common += static_cast<std::size_t>(__builtin_popcountll(a[w] & b[w]));
            const std::size_t united = tokens[i].size() + tokens[j].size() - common;
            if (united > 0)
                sum += 1.0 - static_cast<double>(common) / static_cast<double>(united);
        }
    }
    return sum / (0.5 * static_cast<double>(n) * static_cast<double>(n - 1));
}

EvolutionRun::EvolutionRun(const EvolutionConfig& config, const World& world, int run)
    : config_(config),
      operators_(config_.operators),
      learningOperators_(config_.learningOperators, config_.operators),
      world_(world),
      run_(run),
      seed_(runSeed(config, run)),
      rng_(seed_) {
    checkEvolutionConfig(
        config_, QCoreApplication::translate("arbib::EvolutionJob", "evolution configuration"));
}

EvolutionRun::EvolutionRun(const EvolutionCheckpoint& cp, const World& world)
    : EvolutionRun(cp.config, world, cp.run) {
    rng_.setState(cp.rng);
    generation_ = cp.generation;
    evaluations_ = cp.evaluations;
    bestSoFar_ = cp.bestSoFar;
    population_ = cp.population;
    scores_ = cp.scores;
}

int EvolutionRun::threads() const {
    if (threads_ > 0)
        return threads_;
    return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

int EvolutionRun::bestIndex() const {
    if (scores_.empty())
        return 0;
    return static_cast<int>(std::max_element(scores_.begin(), scores_.end()) - scores_.begin());
}

std::vector<Network> EvolutionRun::initialPopulation() {
    std::vector<Network> pop;
    pop.reserve(static_cast<std::size_t>(config_.populationSize));
    for (int i = 0; i < config_.populationSize; ++i) {
        Network net = motorOnlyNetwork();
        const int n = rng_.uniformInt(config_.initialOperatorsMin, config_.initialOperatorsMax);
        for (int k = 0; k < n; ++k) operators_.applyRandom(net, rng_, true);
        if (learns()) {
            // Plastic genomes: one learning function each, after the constructive ones.
            learningOperators_.applyRandom(net, rng_);
        }
        pop.push_back(std::move(net));
    }
    return pop;
}

void EvolutionRun::mutate(Network& child) {
    for (int k = 0; k < config_.mutationAttempts; ++k) {
        if (rng_.bernoulli(config_.mutationProbability))
            operators_.applyRandom(child, rng_);
    }
    operators_.perturbWeights(child, rng_, config_.weightPerturbationProbability,
                              config_.weightPerturbationSdMv,
                              config_.learningOperators.facilitationMaxMv);
    if (learns()) {
        for (int k = 0; k < config_.mutationAttempts; ++k) {
            if (rng_.bernoulli(config_.learningOperators.mutationProbability))
                learningOperators_.applyRandom(child, rng_);
        }
    }
}

std::vector<double> EvolutionRun::selectionFitness() const {
    std::vector<double> a = scores_;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (config_.sizePenalty != 0.0)
            a[i] -= config_.sizePenalty * population_[i].nonMotorNeuronCount();
        if (config_.redundancyPenalty != 0.0) {
            a[i] -= config_.redundancyPenalty *
                    static_cast<double>(pruneNetwork(population_[i]).removed.size());
        }
    }
    switch (config_.selection) {
        case SelectionScaling::Rank:
            return SusSelection::rankedFitness(a, config_.selectionPressure);
        case SelectionScaling::Sigma:
            return SusSelection::sigmaFitness(a);
        case SelectionScaling::Shift:
            break;
    }
    return SusSelection::shiftedFitness(a);
}

std::vector<Network> EvolutionRun::nextPopulation() {
    const std::size_t p = static_cast<std::size_t>(config_.populationSize);
    std::vector<int> order(population_.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [this](int a, int b) {
        return scores_[static_cast<std::size_t>(a)] > scores_[static_cast<std::size_t>(b)];
    });
    std::vector<Network> next;
    next.reserve(p);
    const std::size_t elites = std::min(static_cast<std::size_t>(config_.eliteCount), order.size());
    for (std::size_t e = 0; e < elites; ++e) {
        next.push_back(population_[static_cast<std::size_t>(order[e])]);
    }

    const std::vector<int> pool = SusSelection::select(
        selectionFitness(), static_cast<int>(p - next.size()), rng_);
    auto parent = [this, &pool](std::size_t i) -> const Network& {
        return population_[static_cast<std::size_t>(pool[i])];
    };
    for (std::size_t i = 0; i < pool.size() && next.size() < p; i += 2) {
        if (i + 1 >= pool.size()) {
            Network child = parent(i);
            mutate(child);
            next.push_back(std::move(child));
            break;
        }
        std::pair<Network, Network> children =
            rng_.bernoulli(config_.crossoverProbability)
                ? crossover(parent(i), parent(i + 1), rng_, config_.operators)
                : std::pair<Network, Network>(parent(i), parent(i + 1));
        mutate(children.first);
        next.push_back(std::move(children.first));
        if (next.size() < p) {
            mutate(children.second);
            next.push_back(std::move(children.second));
        }
    }
    return next;
}

bool EvolutionRun::evaluate(std::vector<Network>& pop, int generation,
                            std::vector<double>& scores) {
    GenerationRequest request;
    request.config = &config_;
    request.world = &world_;
    request.runSeed = seed_;
    request.generation = generation;
    request.starts = startPosesFor(world_, config_.evaluation, rng_);
    scores.assign(pop.size(), 0.0);
    const bool lamarckian = config_.evaluation.learning == LearningMode::Lamarckian;
    std::vector<Network> learned(lamarckian ? pop.size() : 0);
    bool done = false;
    if (populationEvaluator_ != nullptr) {
        done = populationEvaluator_->evaluate(request, pop, scores, lamarckian ? &learned : nullptr,
                                              cancel_);
    } else {
        if (!evaluator_)  // the world is compiled once per run, not per generation
            evaluator_ = std::make_shared<const NetworkEvaluator>(world_, config_.evaluation);
        std::atomic<std::size_t> next{0};
        done = evaluateIndividuals(*evaluator_, request, pop, 0, next, scores,
                                   lamarckian ? &learned : nullptr, threads(), cancel_);
    }
    if (lamarckian && done)
        pop = std::move(learned);  // the learned efficacies become the genomes' baselines
    return done;
}

bool EvolutionRun::runGeneration() {
    if (finished())
        return false;
    const auto t0 = std::chrono::steady_clock::now();
    const Rng::State before = rng_.state();
    const int g = generation_ + 1;
    std::vector<Network> pop = g == 0 ? initialPopulation() : nextPopulation();
    std::vector<double> scores;
    if (!evaluate(pop, g, scores)) {
        rng_.setState(before);
        return false;
    }
    population_ = std::move(pop);
    scores_ = std::move(scores);
    generation_ = g;
    evaluations_ += static_cast<std::int64_t>(population_.size());

    GenerationStats s;
    s.generation = g;
    s.evaluations = evaluations_;
    const double n = static_cast<double>(scores_.size());
    s.best = *std::max_element(scores_.begin(), scores_.end());
    s.min = *std::min_element(scores_.begin(), scores_.end());
    s.mean = std::accumulate(scores_.begin(), scores_.end(), 0.0) / n;
    double sq = 0.0;
    for (double a : scores_) sq += (a - s.mean) * (a - s.mean);
    s.stddev = std::sqrt(sq / n);
    s.median = median(scores_);
    bestSoFar_ = g == 0 ? s.best : std::max(bestSoFar_, s.best);
    s.bestSoFar = bestSoFar_;
    double neurons = 0.0, synapses = 0.0;
    for (const Network& net : population_) {
        neurons += static_cast<double>(net.neurons().size());
        synapses += static_cast<double>(net.synapses().size());
    }
    s.meanNeurons = neurons / n;
    s.meanSynapses = synapses / n;
    s.diversity = structuralDiversity(population_);
    s.wallTimeS = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    stats_ = s;
    return true;
}

EvolutionCheckpoint EvolutionRun::checkpoint() const {
    EvolutionCheckpoint cp;
    cp.programVersion = evolutionProgramVersion();
    cp.config = config_;
    cp.run = run_;
    cp.generation = generation_;
    cp.evaluations = evaluations_;
    cp.bestSoFar = bestSoFar_;
    cp.rng = rng_.state();
    cp.population = population_;
    cp.scores = scores_;
    return cp;
}

}  // namespace arbib
