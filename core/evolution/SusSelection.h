#pragma once
// Stochastic universal sampling (Baker 1987), the selection operator of French & Damper 2001,
// section 2.3, and the fitness shift that makes it applicable: F_j = a_j + |min a|.
#include <vector>

#include "util/Rng.h"

namespace arbib {

class SusSelection {
public:
    /// F_j = a_j + |min_k a_k| for every j (the paper's shift; the result is non-negative).
    static std::vector<double> shiftedFitness(const std::vector<double>& a);

    /// Baker's algorithm: with total F and step F/count, pointers offset + i * step for
    /// i = 0..count-1, where offset = offset01 * step and offset01 is in [0, 1); one walk over
    /// the cumulative sum. Returns the selected indices in ascending order (individual j
    /// appears floor or ceil of count * F_j / F times). When F is 0 (or not finite) every
    /// individual is equally likely. Negative fitnesses count as 0.
    static std::vector<int> sample(const std::vector<double>& fitness, int count, double offset01);

    /// sample() with offset01 drawn from `rng`, then the mating pool shuffled (Fisher-Yates
    /// with `rng`) so that parents are paired at random.
    static std::vector<int> select(const std::vector<double>& fitness, int count, Rng& rng);

    /// Fisher-Yates shuffle driven by `rng`.
    static void shuffle(std::vector<int>& v, Rng& rng);
};

}  // namespace arbib
