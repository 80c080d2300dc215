#pragma once

namespace seedtwin::machines {

// Standard gravity, m/s^2: the bench's gravity, pointing down (-z) in the world frame. The soil
// bed keeps its own default (soil/ knows nothing of machines/).
inline constexpr double kStandardGravity = 9.81;

} // namespace seedtwin::machines
