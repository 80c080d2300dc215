#pragma once
// Small helpers shared by the sources of SoilBed's implementation (soil_bed.cpp,
// bed_rebuild.cpp, pair_forces.cpp, external_forces.cpp, integration.cpp). Internal to
// soil/bed/.

#include "soil/bed/bed_state.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace seedtwin::soil {

// slot_of_id's mark for an id that holds no body.
inline constexpr std::uint32_t kNoSlot = std::numeric_limits<std::uint32_t>::max();

using Clock = std::chrono::steady_clock;
inline double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// A length for a message, in mm, 4 significant digits.
inline std::string millimetres(double metres) {
  std::ostringstream text;
  text.precision(4);
  text << metres * 1e3 << " mm";
  return text.str();
}

// The key of a sphere-wall contact history (sphere id, wall index).
inline std::uint64_t wallKey(std::uint32_t sphere_id, int wall) {
  return (static_cast<std::uint64_t>(sphere_id) << 8) | static_cast<std::uint64_t>(wall);
}

inline void sortByKey(std::vector<KeyedHistory>& histories) {
  std::sort(histories.begin(), histories.end(),
            [](const KeyedHistory& a, const KeyedHistory& b) { return a.key < b.key; });
}

} // namespace seedtwin::soil
