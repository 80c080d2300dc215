#include "machines/guard_edge_roll.h"

#include <cmath>
#include <stdexcept>

namespace seedtwin::machines {

EdgeRollOff rollOffEdge(double approach_speed, double radius, double normal_gravity) {
  if (!(approach_speed > 0.0) || !(radius > 0.0) || !(normal_gravity > 0.0))
    throw std::invalid_argument("rollOffEdge needs approach speed, radius and gravity > 0");
  const double speed_ratio = approach_speed * approach_speed / (normal_gravity * radius);
  EdgeRollOff roll;
  const double cos_departure = std::min((10.0 + 7.0 * speed_ratio) / 17.0, 1.0);
  roll.departure_angle = std::acos(cos_departure);
  const auto speedAt = [&](double angle) {
    return std::sqrt(approach_speed * approach_speed +
                     (10.0 / 7.0) * normal_gravity * radius * (1.0 - std::cos(angle)));
  };
  roll.speed = speedAt(roll.departure_angle);
  // Time over the edge: the centre turns at v(theta) / r, so t = integral of r / v(theta)
  // d theta from 0 to theta_d (Simpson's rule; the integrand is smooth since v >= v0 > 0).
  constexpr int kIntervals = 64; // even
  const double h = roll.departure_angle / kIntervals;
  double sum = 0.0;
  for (int i = 0; i <= kIntervals; ++i) {
    const double weight = (i == 0 || i == kIntervals) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
    sum += weight * radius / speedAt(i * h);
  }
  roll.time = sum * h / 3.0;
  return roll;
}

} // namespace seedtwin::machines
