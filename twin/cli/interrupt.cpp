#include "twin/cli/interrupt.h"

#include <unistd.h>

namespace seedtwin::cli {
namespace {

// The one global of the program: a signal handler can reach nothing else (and may only write
// a sig_atomic_t and call async-signal-safe functions such as write).
volatile std::sig_atomic_t g_received_signal = 0;

extern "C" void recordSignal(int signal) {
  g_received_signal = signal;
  constexpr char kNotice[] =
      "\nstopping at the next progress report; nothing will be written (again to stop now)\n";
  [[maybe_unused]] const ssize_t written = ::write(STDERR_FILENO, kNotice, sizeof kNotice - 1);
}

} // namespace

InterruptScope::InterruptScope() {
  g_received_signal = 0;
  struct sigaction action {};
  action.sa_handler = recordSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND; // a second signal takes the default action: the program ends
  sigaction(SIGINT, &action, &previous_interrupt_);
  sigaction(SIGTERM, &action, &previous_terminate_);
}

InterruptScope::~InterruptScope() {
  sigaction(SIGINT, &previous_interrupt_, nullptr);
  sigaction(SIGTERM, &previous_terminate_, nullptr);
  g_received_signal = 0;
}

void throwIfInterrupted() {
  const int signal = g_received_signal;
  if (signal != 0)
    throw RunInterrupted(signal == SIGINT ? "Ctrl-C (SIGINT)" : "SIGTERM");
}

} // namespace seedtwin::cli
