#pragma once
// What every subcommand is handed: the logger, thread count and random seed from the
// global options. No globals: a command gets everything it uses from here.

#include <cstdint>
#include <memory>
#include <spdlog/logger.h>

namespace seedtwin::cli {

// Exit codes, documented in `seedtwin --help`.
inline constexpr int kExitSuccess = 0;
inline constexpr int kExitInternalError = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitInterrupted = 130; // 128 + SIGINT, as a shell reports Ctrl-C

struct CommandContext {
  std::shared_ptr<spdlog::logger> logger;
  int threads = 1;
  std::uint64_t seed = 1;
  bool quiet = false; // no progress line
};

} // namespace seedtwin::cli
