// Claims: off a terminal the progress line is plain and printed at most once per interval;
// on a terminal it redraws in place; steps per second and ETA follow from the clock over the
// window since the previous line, so a cheap first phase does not skew them.

#include "twin/progress.h"

#include <gtest/gtest.h>
#include <sstream>

namespace seedtwin {
namespace {

TEST(Progress, PlainLinesAreThrottledToTheInterval) {
  std::ostringstream out;
  double now = 100.0;
  ProgressReporter reporter(
      out, false, [&] { return now; }, 5.0);
  for (int second = 1; second <= 12; ++second) {
    now = 100.0 + second;
    reporter.update({.simulated_time = 0.1 * second,
                     .end_time = 2.0,
                     .steps = 1000 * second,
                     .active_particles = 42});
  }
  // Printed at t = 1 s (first), 6 s and 11 s.
  const std::string text = out.str();
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 3);
  EXPECT_EQ(text.find('\r'), std::string::npos);
  EXPECT_NE(text.find("t = 0.100 / 2.000 s | 1000 steps/s | 42 active particles | ETA 19 s\n"),
            std::string::npos)
      << text;
}

TEST(Progress, TerminalOutputRedrawsInPlace) {
  std::ostringstream out;
  double now = 0.0;
  ProgressReporter reporter(out, true, [&] { return now; });
  now = 1.0;
  reporter.update({.simulated_time = 0.5, .end_time = 1.0, .steps = 10, .active_particles = 1});
  reporter.finish({.simulated_time = 1.0, .end_time = 1.0, .steps = 20, .active_particles = 1});
  const std::string text = out.str();
  EXPECT_EQ(text.front(), '\r');
  EXPECT_EQ(text.back(), '\n');
  EXPECT_NE(text.find("ETA 1 s"), std::string::npos) << text;
}

TEST(Progress, RatesFollowTheLatestWindowNotTheRunningAverage) {
  std::ostringstream out;
  double now = 0.0;
  ProgressReporter reporter(
      out, false, [&] { return now; }, 5.0);
  // The first call comes at once (a free flight skipped ahead): too short a window to time.
  now = 1.0e-6;
  reporter.update({.simulated_time = 0.1, .end_time = 1.0, .steps = 1000, .active_particles = 0});
  // Then 10 s of wall clock for 0.1 s of contact: 100 steps/s, 0.8 s left at 100 s each.
  now = 10.0;
  reporter.update({.simulated_time = 0.2, .end_time = 1.0, .steps = 2000, .active_particles = 7});
  const std::string text = out.str();
  EXPECT_NE(text.find("t = 0.100 / 1.000 s | -- steps/s | 0 active particles | ETA --\n"),
            std::string::npos)
      << text;
  // The running average would say 200 steps/s and 40 s.
  EXPECT_NE(text.find("t = 0.200 / 1.000 s | 100 steps/s | 7 active particles | ETA 80 s\n"),
            std::string::npos)
      << text;
}

} // namespace
} // namespace seedtwin
