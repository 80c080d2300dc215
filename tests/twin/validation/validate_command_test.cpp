// Claims: `seedtwin validate --quick --out DIR` runs every experiment on the twin (rigid soil)
// and writes validation.md, validation.json and the trend charts, exiting 0 whatever the twin
// agrees with; validation.json has an entry for every number of the reference file, with
// the twin's value, its spread, the paper's value and the difference, and states the
// fidelity and replicates it ran; a bad option or a bad --out exits 2 and writes nothing.
// This runs the twin end to end (about 20 s): label slow.

#include "../run_command.h"

#include <filesystem>
#include <fstream>
#include <gmock/gmock.h>
#include <yaml-cpp/yaml.h>

namespace seedtwin {
namespace {

using ::testing::HasSubstr;
using testing::runCommand;
using testing::seedtwinCommand;

std::filesystem::path scratch(const std::string& name) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("seedtwin-validate-test-" + std::to_string(getpid())) / name;
  std::filesystem::remove_all(path);
  std::filesystem::create_directories(path.parent_path());
  return path;
}

// The ids and printed numbers of the reference file, read independently of the program.
YAML::Node referenceValues() {
  return YAML::LoadFile(SEEDTWIN_SOURCE_DIR "/configs/paper/paper_values.yaml")["values"];
}

TEST(ValidateCommand, QuickWritesTheReportWithEveryPaperNumber) {
  const std::filesystem::path out = scratch("quick");
  const auto result =
      runCommand(seedtwinCommand("--threads 2 validate --quick --out " + out.string()));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_THAT(result.out, HasSubstr("paper numbers agree"));
  EXPECT_THAT(result.err, HasSubstr("validate: total"));
  for (const char* file :
       {"validation.md", "validation.json", "trend-strip_width_grows.SN42.png",
        "trend-strip_width_grows.SN42.svg", "trend-roll_grows_with_inclination.png"})
    EXPECT_TRUE(std::filesystem::is_regular_file(out / file)) << file;

  const YAML::Node json = YAML::LoadFile((out / "validation.json").string());
  EXPECT_EQ(json["fidelity"].as<std::string>(), "rigid");
  EXPECT_TRUE(json["quick"].as<bool>());
  // The rigid soil affords the paper's drops and strip runs; heaps are cut to two.
  EXPECT_EQ(json["replicates"]["throwing"].as<int>(), 5);
  EXPECT_EQ(json["replicates"]["strip"].as<int>(), 3);
  EXPECT_EQ(json["replicates"]["piling"].as<int>(), 2);
  EXPECT_EQ(json["piling_seed_count"].as<std::string>(), "20");
  const YAML::Node reference = referenceValues();
  ASSERT_EQ(json["values"].size(), reference.size());
  for (size_t i = 0; i < reference.size(); ++i) {
    const YAML::Node value = json["values"][i];
    const std::string id = reference[i]["id"].as<std::string>();
    EXPECT_EQ(value["id"].as<std::string>(), id);
    if (!reference[i]["paper"])
      continue;
    const double paper = reference[i]["paper"].as<double>();
    EXPECT_DOUBLE_EQ(value["paper"].as<double>(), paper) << id;
    if (value["verdict"].as<std::string>() == "not run") {
      // --quick heaps SN42 only; everything else runs.
      EXPECT_THAT(id, HasSubstr("angle_of_repose.")) << id;
      EXPECT_NE(id, "angle_of_repose.SN42");
      continue;
    }
    ASSERT_TRUE(value["twin"].IsScalar()) << id;
    const double twin = value["twin"].as<double>();
    EXPECT_TRUE(std::isfinite(twin)) << id;
    EXPECT_GE(value["spread"].as<double>(), 0.0) << id;
    EXPECT_NEAR(value["difference"].as<double>(), twin - paper, 1e-5 * (1.0 + std::abs(paper)))
        << id;
    EXPECT_THAT(value["verdict"].as<std::string>(), ::testing::AnyOf("agrees", "disagrees")) << id;
  }
  for (const YAML::Node& trend : json["trends"])
    EXPECT_TRUE(trend["reproduced"].IsScalar() || trend["reproduced"].IsNull())
        << trend["id"].as<std::string>();
  std::ifstream md(out / "validation.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_THAT(text, HasSubstr("Fidelity: **rigid**"));
  EXPECT_THAT(text, HasSubstr("| roll_at_15deg.SN42 |"));
}

TEST(ValidateCommand, BadOptionsExitTwoAndWriteNothing) {
  const std::filesystem::path out = scratch("bad");
  auto result =
      runCommand(seedtwinCommand("validate --quick --fidelity foam --out " + out.string()));
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, HasSubstr("--fidelity"));
  EXPECT_FALSE(std::filesystem::exists(out));

  result = runCommand(seedtwinCommand("validate --quick"));
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, HasSubstr("--out"));

  // --out naming a file: refused before anything runs, the file untouched.
  {
    std::ofstream file(out);
    file << "keep me\n";
  }
  result = runCommand(seedtwinCommand("validate --quick --out " + out.string()));
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, HasSubstr("is a file, not a folder"));
  std::ifstream kept(out);
  std::string line;
  std::getline(kept, line);
  EXPECT_EQ(line, "keep me");
  std::filesystem::remove(out);

  result = runCommand(seedtwinCommand("validate --quick --out " + out.string() + "/no/such/dir"));
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_THAT(result.err, HasSubstr("does not exist"));
  EXPECT_FALSE(std::filesystem::exists(out));
}

} // namespace
} // namespace seedtwin
