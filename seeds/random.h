#pragma once
// Random variates drawn from a caller's engine (there is no global generator). They are built
// on the raw 64-bit output of std::mt19937_64, whose sequence the C++ standard fixes, and not
// on std::uniform_real_distribution or std::normal_distribution, whose algorithms differ
// between standard libraries: the same seed gives the same variates with every compiler.

#include <cstdint>
#include <random>

namespace seedtwin::seeds {

// Uniform on [0, 1): the top 53 bits of one engine output, times 2^-53.
double uniform01(std::mt19937_64& engine);

// Standard normal, by the Box-Muller transform (Box and Muller 1958) of two uniforms:
// sqrt(-2 ln u1) cos(2 pi u2), u1 in (0, 1]. Uses two engine outputs per variate (the sine
// partner is not kept, so a draw depends on no hidden state).
double standardNormal(std::mt19937_64& engine);

// SplitMix64 (Steele, Lea and Flood 2014): a bijective 64-bit mix of value + the golden-ratio
// increment. Seeds of independent streams: splitmix64(seed + 0x9e3779b97f4a7c15 * k) for the
// k-th stream of a run seed.
std::uint64_t splitmix64(std::uint64_t value);

} // namespace seedtwin::seeds
