#include "seeds/random.h"

#include <cmath>
#include <numbers>

namespace seedtwin::seeds {

std::uint64_t splitmix64(std::uint64_t value) {
  value += 0x9e3779b97f4a7c15ULL;
  value = (value ^ (value >> 30)) * 0xbf58476d1ce4e5b9ULL;
  value = (value ^ (value >> 27)) * 0x94d049bb133111ebULL;
  return value ^ (value >> 31);
}

double uniform01(std::mt19937_64& engine) {
  return static_cast<double>(engine() >> 11) * 0x1.0p-53;
}

double standardNormal(std::mt19937_64& engine) {
  const double radius_uniform = 1.0 - uniform01(engine); // (0, 1], so the log is finite
  const double angle_uniform = uniform01(engine);
  return std::sqrt(-2.0 * std::log(radius_uniform)) *
         std::cos(2.0 * std::numbers::pi * angle_uniform);
}

} // namespace seedtwin::seeds
