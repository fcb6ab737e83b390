#include "evolution/SusSelection.h"

#include <algorithm>
#include <cmath>

namespace arbib {

std::vector<double> SusSelection::shiftedFitness(const std::vector<double>& a) {
    if (a.empty())
        return {};
    const double shift = std::abs(*std::min_element(a.begin(), a.end()));
    std::vector<double> f(a.size());
    for (std::size_t j = 0; j < a.size(); ++j) f[j] = a[j] + shift;
    return f;
}

std::vector<int> SusSelection::sample(const std::vector<double>& fitness, int count,
                                      double offset01) {
    std::vector<int> chosen;
    const int n = static_cast<int>(fitness.size());
    if (n == 0 || count <= 0)
        return chosen;
    chosen.reserve(static_cast<std::size_t>(count));
    double total = 0.0;
    for (double f : fitness) total += std::max(f, 0.0);
    const bool uniform = !(total > 0.0) || !std::isfinite(total);
    if (uniform)
        total = n;
    offset01 = std::clamp(offset01, 0.0, std::nextafter(1.0, 0.0));
    // Pointers and boundaries in units of the step (total / count): pointer i is i + offset01
    // and individual j ends at cumulative_j * count / total. "pointer >= boundary" is tested
    // as offset01 >= boundary - i, which is exact near the boundary (Sterbenz), so integer
    // shares give exact copy counts for every offset in [0, 1).
    auto weight = [&](int j) {
        return uniform ? 1.0 : std::max(fitness[static_cast<std::size_t>(j)], 0.0);
    };
    int j = 0;
    double cumulative = weight(0);
    double boundary = cumulative * count / total;
    for (int i = 0; i < count; ++i) {
        while (j < n - 1 && offset01 >= boundary - i) {  // clamped against rounding at the end
            ++j;
            cumulative += weight(j);
            boundary = cumulative * count / total;
        }
        chosen.push_back(j);
    }
    return chosen;
}

std::vector<int> SusSelection::select(const std::vector<double>& fitness, int count, Rng& rng) {
    std::vector<int> pool = sample(fitness, count, rng.uniform01());
    shuffle(pool, rng);
    return pool;
}

void SusSelection::shuffle(std::vector<int>& v, Rng& rng) {
    for (std::size_t i = v.size(); i > 1; --i) {
        const std::size_t k = static_cast<std::size_t>(rng.bounded(i));
        std::swap(v[i - 1], v[k]);
    }
}

}  // namespace arbib
