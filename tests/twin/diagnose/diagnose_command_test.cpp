// Claims of `seedtwin diagnose` as a user meets it: bad measured data stops with exit code 2,
// naming file, line and column, before anything is simulated, and leaves no output folder;
// piling data is refused with the reason; a bad option exits 2.

#include "../run_command.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

namespace seedtwin::testing {
namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto folder = std::filesystem::temp_directory_path() /
                      ("seedtwin-diagnose-test-" + std::to_string(getpid())) / name;
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder.parent_path());
  return folder;
}

TEST(DiagnoseCommand, BadMeasuredDataExitsTwoNamingLineAndColumnAndWritesNothing) {
  const auto folder = scratch("bad");
  const auto csv = folder.parent_path() / "bad.csv";
  std::ofstream(csv) << "variety,belt_speed_mps,replicate,seed_id,x_mm,y_mm\n"
                     << "SN42,0.5,0,0,120.0,1.5\n"
                     << "SN42,0.5,0,1,abc,0.2\n";
  const CommandResult result = runCommand(
      seedtwinCommand("diagnose --measured " + csv.string() + " --out " + folder.string()));
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_NE(result.err.find("bad.csv:3:x_mm"), std::string::npos) << result.err;
  EXPECT_FALSE(std::filesystem::exists(folder));
}

TEST(DiagnoseCommand, PilingDataIsRefusedWithTheReason) {
  const auto folder = scratch("piling");
  const CommandResult result =
      runCommand(seedtwinCommand("diagnose --measured " + std::string(SEEDTWIN_SOURCE_DIR) +
                                 "/configs/measured/piling_paper.csv --out " + folder.string()));
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_NE(result.err.find("piling"), std::string::npos) << result.err;
  EXPECT_FALSE(std::filesystem::exists(folder));
}

TEST(DiagnoseCommand, UnknownFidelityExitsTwo) {
  const auto folder = scratch("fidelity");
  const CommandResult result = runCommand(
      seedtwinCommand("diagnose --fidelity fast --measured " + std::string(SEEDTWIN_SOURCE_DIR) +
                      "/configs/measured/strip_example.csv --out " + folder.string()));
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_FALSE(std::filesystem::exists(folder));
}

} // namespace
} // namespace seedtwin::testing
