#pragma once
// Seeded random numbers for everything stochastic in ARBIB (sensor and motor noise, evolution).
// The engine is xoshiro256** seeded through SplitMix64; the distributions are written here, so a
// seed gives the same sequence on every standard library and platform. There is no global
// generator: every simulation or evolution owns its Rng. Not thread-safe; use one per thread,
// derived with Rng::derive() so results do not depend on how work is split across threads.
#include <cmath>
#include <cstdint>

namespace arbib {

class Rng {
public:
    explicit Rng(std::uint64_t seed = 0) { reseed(seed); }

    /// SplitMix64 step: advances `state` and returns a well-mixed 64-bit value.
    static std::uint64_t splitMix64(std::uint64_t& state) {
        std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }

    /// A seed for an independent stream identified by (seed, a, b, c), e.g. (run seed,
    /// generation, individual).
    static std::uint64_t derive(std::uint64_t seed, std::uint64_t a, std::uint64_t b = 0,
                                std::uint64_t c = 0) {
        std::uint64_t s = seed;
        std::uint64_t h = splitMix64(s);
        s = h ^ a;
        h = splitMix64(s);
        s = h ^ b;
        h = splitMix64(s);
        s = h ^ c;
        return splitMix64(s);
    }

    void reseed(std::uint64_t seed) {
        std::uint64_t sm = seed;
        for (auto& word : s_) word = splitMix64(sm);
    }

    /// Next raw 64-bit value (xoshiro256**).
    std::uint64_t next() {
        const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
        const std::uint64_t t = s_[1] << 17;
        s_[2] ^= s_[0];
        s_[3] ^= s_[1];
        s_[1] ^= s_[2];
        s_[0] ^= s_[3];
        s_[2] ^= t;
        s_[3] = rotl(s_[3], 45);
        return result;
    }

    /// Uniform in [0, 1) with 53 bits of resolution.
    double uniform01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
    /// Uniform in [lo, hi).
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
    /// Uniform integer in [lo, hi] (inclusive), unbiased (Lemire's method with rejection).
    int uniformInt(int lo, int hi) {
        const std::uint64_t range =
            static_cast<std::uint64_t>(static_cast<std::int64_t>(hi) - lo) + 1;
        return lo + static_cast<int>(bounded(range));
    }
    /// Uniform integer in [0, n), n > 0.
    std::uint64_t bounded(std::uint64_t n) {
        const std::uint64_t threshold = (0 - n) % n;
        for (;;) {
            const std::uint64_t r = next();
            if (r >= threshold)
                return r % n;
        }
    }
    /// True with probability p.
    bool bernoulli(double p) { return uniform01() < p; }
    /// Standard normal deviate (Marsaglia polar method), scaled.
    double normal(double mean, double sd) {
        double u, v, s;
        do {
            u = 2.0 * uniform01() - 1.0;
            v = 2.0 * uniform01() - 1.0;
            s = u * u + v * v;
        } while (s >= 1.0 || s == 0.0);
        return mean + sd * u * std::sqrt(-2.0 * std::log(s) / s);
    }

    /// The full generator state, for checkpoints.
    struct State {
        std::uint64_t words[4];
    };
    State state() const { return {{s_[0], s_[1], s_[2], s_[3]}}; }
    void setState(const State& st) {
        for (int i = 0; i < 4; ++i) s_[i] = st.words[i];
    }

private:
    static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
    std::uint64_t s_[4];
};

}  // namespace arbib
