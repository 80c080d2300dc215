#pragma once
// A progress line for long runs: simulated time, steps per second, active particles and
// the estimated time left, both taken over the time since the previous line. On a terminal
// it redraws in place; otherwise (a log file, CI) it prints a plain line every few seconds so
// logs stay readable.

#include <cstdint>
#include <functional>
#include <ostream>
#include <string>

namespace seedtwin {

struct ProgressSnapshot {
  double simulated_time = 0.0; // s
  double end_time = 0.0;       // s, when the run is expected to end (at most its time limit)
  std::int64_t steps = 0;
  std::int64_t active_particles = 0;
};

class ProgressReporter {
public:
  // `wall_clock` returns seconds since an arbitrary start (injected for tests).
  ProgressReporter(std::ostream& out, bool is_terminal, std::function<double()> wall_clock,
                   double plain_interval_s = 5.0);

  void update(const ProgressSnapshot& snapshot);
  void finish(const ProgressSnapshot& snapshot);

  static std::string formatLine(const ProgressSnapshot& snapshot, double steps_per_second,
                                double eta_s);

private:
  void print(const ProgressSnapshot& snapshot, double now);

  std::ostream& out_;
  bool is_terminal_;
  std::function<double()> wall_clock_;
  double interval_;
  // Where the previous line (or the start) stood: the window the next line's rates cover.
  struct Mark {
    double wall_time = 0.0; // s
    std::int64_t steps = 0;
    double simulated_time = 0.0; // s
  };
  Mark window_;
  double last_print_ = -1.0e300;
  static constexpr double kShortestWindow = 0.05; // s of wall clock
};

// Seconds from a steady clock.
double steadySeconds();

} // namespace seedtwin
