#pragma once
// Ctrl-C (SIGINT) or SIGTERM during `seedtwin run`: the handler only records the signal; the
// run checks it at each progress report (every 2000 steps) and unwinds with RunInterrupted, so
// every staged output is removed (io::OutputSet) and the program exits with kExitInterrupted.
// A second signal ends the program at once (the handlers reset themselves). Only a command
// whose runs report progress installs the handlers (InterruptScope); elsewhere a signal ends
// the program as usual (a sweep resumes from its finished runs).

#include <csignal>
#include <stdexcept>

namespace seedtwin::cli {

struct RunInterrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Installs the handlers for its lifetime; restores the previous ones after.
class InterruptScope {
public:
  InterruptScope();
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

private:
  struct sigaction previous_interrupt_ {};
  struct sigaction previous_terminate_ {};
};

// Throws RunInterrupted (naming the signal) when one arrived inside an InterruptScope.
void throwIfInterrupted();

} // namespace seedtwin::cli
