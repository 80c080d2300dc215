// Claims: a strip run stopped by Ctrl-C (SIGINT) or SIGTERM exits with code 130, says so, and
// leaves nothing behind: no output folder it created, no staged snapshot, and in a folder that
// was there before only what was there before (twin/cli/interrupt.h, io::OutputSet).

#include "run_command.h"

#include <filesystem>
#include <fstream>
#include <gmock/gmock.h>
#include <sstream>
#include <string>

namespace seedtwin {
namespace {

using ::testing::HasSubstr;

struct StoppedRun {
  int exit_code = -1;
  std::string err;
};

// One SN42 seed on the DEM tray with ParaView snapshots every 1 ms (so files are staged while
// it runs), sent `signal` once its first progress line appears (step 2000, t = 0.2 s: some
// 200 snapshots are staged by then).
StoppedRun runAndStop(const std::string& signal, const std::filesystem::path& out) {
  const std::filesystem::path err =
      std::filesystem::temp_directory_path() / ("seedtwin-interrupt-" + signal + ".err");
  const std::string script =
      std::string(SEEDTWIN_EXECUTABLE) + " run --set seeds.max_count=1 --vtk-every-ms 1 --cache " +
      SEEDTWIN_BINARY_DIR "/test-soil-cache --out " + out.string() + " 2>" + err.string() +
      " & pid=$!; for i in $(seq 1 3000); do grep -q 'active particles' " + err.string() +
      " && break; sleep 0.2; done; kill -" + signal + " $pid; wait $pid; echo $?";
  const testing::CommandResult result = testing::runCommand(script);
  std::ifstream err_file(err);
  std::stringstream err_text;
  err_text << err_file.rdbuf();
  std::filesystem::remove(err);
  return {std::stoi(result.out), err_text.str()};
}

TEST(Interrupt, CtrlCStopsTheRunAndLeavesNoFolder) {
  const auto out = std::filesystem::temp_directory_path() / "seedtwin-interrupt-int";
  std::filesystem::remove_all(out);
  const StoppedRun run = runAndStop("INT", out);
  EXPECT_EQ(run.exit_code, 130) << run.err;
  EXPECT_THAT(run.err, HasSubstr("interrupted by Ctrl-C (SIGINT): the run stopped; nothing was "
                                 "written"));
  EXPECT_FALSE(std::filesystem::exists(out)) << "the run had staged snapshots in " << out;
}

TEST(Interrupt, SigtermKeepsAFolderThatWasThereWithOnlyItsOwnFiles) {
  const auto out = std::filesystem::temp_directory_path() / "seedtwin-interrupt-term";
  std::filesystem::remove_all(out);
  std::filesystem::create_directories(out);
  std::ofstream(out / "notes.txt") << "kept\n";
  const StoppedRun run = runAndStop("TERM", out);
  EXPECT_EQ(run.exit_code, 130) << run.err;
  EXPECT_THAT(run.err, HasSubstr("interrupted by SIGTERM"));
  ASSERT_TRUE(std::filesystem::exists(out / "notes.txt"));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(out), {}), 1)
      << "only notes.txt stays";
}

} // namespace
} // namespace seedtwin
