// Claims: nothing of a result appears under its real name before commit(); an abandoned
// result (exception before commit) leaves no file and no folder the set created, and keeps
// what was there before; commit replaces old results whole.

#include "twin/io/output_set.h"

#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

namespace seedtwin::io {
namespace {

std::filesystem::path freshFolder(const std::string& name) {
  const auto folder = std::filesystem::temp_directory_path() / "seedtwin-output-tests" / name;
  std::filesystem::remove_all(folder);
  return folder;
}

std::string readAll(const std::filesystem::path& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

TEST(OutputSet, FilesAppearOnlyOnCommit) {
  const auto folder = freshFolder("commit");
  OutputSet output(folder);
  output.stageText("summary.json", "{}\n");
  output.stageText("seeds.csv", "seed_id\n");
  EXPECT_FALSE(std::filesystem::exists(folder / "summary.json"));
  output.commit();
  EXPECT_EQ(readAll(folder / "summary.json"), "{}\n");
  EXPECT_EQ(readAll(folder / "seeds.csv"), "seed_id\n");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(folder), {}), 2);
}

TEST(OutputSet, AbandonedResultLeavesNothing) {
  const auto folder = freshFolder("abandon");
  try {
    OutputSet output(folder);
    output.stageText("summary.json", "{\"partial\": true}\n");
    throw std::runtime_error("simulated crash in the run");
  } catch (const std::runtime_error&) {
  }
  // The set created the folder, so it takes it away again: no empty result folder.
  EXPECT_FALSE(std::filesystem::exists(folder));
}

TEST(OutputSet, AbandonedResultKeepsAFolderThatWasThereAndItsFiles) {
  const auto folder = freshFolder("abandon-existing");
  std::filesystem::create_directories(folder);
  std::ofstream(folder / "notes.txt") << "mine\n";
  {
    OutputSet output(folder);
    output.stageText("vtk/seeds.pvd", "<partial/>\n");
    output.stageText("vtk/soil/soil_000000.vtp", "<partial/>\n"); // a deeper folder later
  }
  EXPECT_EQ(readAll(folder / "notes.txt"), "mine\n");
  EXPECT_FALSE(std::filesystem::exists(folder / "vtk"));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(folder), {}), 1);
}

TEST(OutputSet, AbandonedResultInANewNestedFolderRemovesEveryFolderItMade) {
  const auto root = freshFolder("abandon-nested");
  std::filesystem::create_directories(root);
  {
    OutputSet output(root / "sweep" / "run-3");
    output.stageText("summary.json", "{}\n");
  }
  EXPECT_TRUE(std::filesystem::exists(root));
  EXPECT_FALSE(std::filesystem::exists(root / "sweep"));
}

TEST(OutputSet, TheFolderIsMadeOnlyWhenTheFirstFileIsStaged) {
  const auto folder = freshFolder("lazy");
  OutputSet output(folder); // a run that is killed now leaves nothing
  EXPECT_FALSE(std::filesystem::exists(folder));
  output.stageText("summary.json", "{}\n");
  EXPECT_TRUE(std::filesystem::is_directory(folder));
  output.commit();
  EXPECT_EQ(readAll(folder / "summary.json"), "{}\n");
}

TEST(OutputSet, AFolderThatCannotBeMadeIsReportedAtOnce) {
  const auto root = freshFolder("not-a-folder");
  std::filesystem::create_directories(root);
  std::ofstream(root / "plain.txt") << "a file, not a folder\n";
  try {
    OutputSet output(root / "plain.txt" / "out");
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& error) { // bad input: exit code 2
    EXPECT_NE(std::string(error.what()).find("plain.txt' is not a folder"), std::string::npos)
        << error.what();
  }
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(root), {}), 1);
}

TEST(OutputSet, CommitReplacesAnOldResult) {
  const auto folder = freshFolder("replace");
  {
    OutputSet first(folder);
    first.stageText("summary.json", "old\n");
    first.commit();
  }
  {
    OutputSet second(folder);
    second.stageText("summary.json", "new\n");
    EXPECT_EQ(readAll(folder / "summary.json"), "old\n");
    second.commit();
  }
  EXPECT_EQ(readAll(folder / "summary.json"), "new\n");
}

} // namespace
} // namespace seedtwin::io
