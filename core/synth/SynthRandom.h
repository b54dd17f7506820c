#pragma once
// Platform-independent random numbers for the synthetic actor. std::mt19937_64 is fully specified by the
// standard, but the distributions (uniform_real, normal) are not, so frames would differ between standard
// libraries; these helpers derive everything from the raw 64-bit output instead.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace coart::synthrandom {

/// Uniform in [0, 1) from the top 53 bits.
inline double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

inline double uniform(std::mt19937_64& rng, double lo, double hi) { return lo + (hi - lo) * uniform(rng); }

/// Standard normal by Box–Muller (one value per call; simple and deterministic).
inline double normal(std::mt19937_64& rng)
{
    const double u1 = 1.0 - uniform(rng); // (0, 1]
    const double u2 = uniform(rng);
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

/// A seed stream for a named purpose, so adding a draw in one place does not shift every other sequence.
inline std::uint64_t mix(std::uint64_t a, std::uint64_t b)
{
    std::uint64_t z = a * 0x9E3779B97F4A7C15ull + b + 0x632BE59BD9B4E019ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

} // namespace coart::synthrandom
