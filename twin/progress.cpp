#include "twin/progress.h"

#include <chrono>
#include <fmt/format.h>

namespace seedtwin {

double steadySeconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

ProgressReporter::ProgressReporter(std::ostream& out, bool is_terminal,
                                   std::function<double()> wall_clock, double plain_interval_s)
    : out_(out), is_terminal_(is_terminal), wall_clock_(std::move(wall_clock)),
      // A terminal redraws ten times a second; a log gets a line every interval.
      interval_(is_terminal ? 0.1 : plain_interval_s), window_{wall_clock_(), 0, 0.0} {}

std::string ProgressReporter::formatLine(const ProgressSnapshot& snapshot, double steps_per_second,
                                         double eta_s) {
  const std::string eta = eta_s < 0.0 ? std::string("--") : fmt::format("{:.0f} s", eta_s);
  const std::string rate =
      steps_per_second < 0.0 ? std::string("--") : fmt::format("{:.0f}", steps_per_second);
  return fmt::format("t = {:.3f} / {:.3f} s | {} steps/s | {} active particles | ETA {}",
                     snapshot.simulated_time, snapshot.end_time, rate, snapshot.active_particles,
                     eta);
}

void ProgressReporter::update(const ProgressSnapshot& snapshot) {
  const double now = wall_clock_();
  if (now - last_print_ < interval_)
    return;
  print(snapshot, now);
}

void ProgressReporter::finish(const ProgressSnapshot& snapshot) {
  print(snapshot, wall_clock_());
  if (is_terminal_)
    out_ << '\n';
  out_.flush();
}

void ProgressReporter::print(const ProgressSnapshot& snapshot, double now) {
  // Rate and ETA over the window since the previous line, not since the start: a run's phases
  // cost very differently per simulated second (a seed's free flight is skipped ahead, its
  // contact with the soil is not), so a running average first overstates and then keeps
  // misjudging both. A window too short to time (the first call of a run) shows "--".
  const double window = now - window_.wall_time;
  double steps_per_second = -1.0;
  double eta = -1.0;
  if (window >= kShortestWindow) {
    steps_per_second = static_cast<double>(snapshot.steps - window_.steps) / window;
    const double simulated = snapshot.simulated_time - window_.simulated_time;
    if (simulated > 0.0)
      eta = window * (snapshot.end_time - snapshot.simulated_time) / simulated;
  }
  last_print_ = now;
  window_ = {now, snapshot.steps, snapshot.simulated_time};
  const std::string line = formatLine(snapshot, steps_per_second, eta);
  if (is_terminal_)
    out_ << '\r' << line << "\x1b[K";
  else
    out_ << line << '\n';
  out_.flush();
}

} // namespace seedtwin
