// Claims, for `seedtwin sweep` as a user runs it:
// - a sweep killed partway (SIGKILL to its process group) and started again with the same
//   command skips the runs that had finished (their files are not touched) and ends with a
//   sweep.csv and sweep_summary.csv identical, byte for byte, to those of an uninterrupted
//   sweep, leaving no half-written file behind;
// - --zip pairs values, and the same design given as a grid file gives the same sweep.csv;
// - a bad --zip or grid file stops with exit code 2 and a message naming the argument or
//   the file's line and column.

#include "../run_command.h"
#include "tests/twin/test_files.h"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <gmock/gmock.h>
#include <iostream>
#include <map>
#include <sstream>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace seedtwin {
namespace {

using testing::freshFolder;
using ::testing::HasSubstr;
using testing::readText;
using testing::runCommand;
using testing::seedtwinCommand;

std::vector<std::string> splitWords(const std::string& text) {
  std::istringstream stream(text);
  std::vector<std::string> words;
  for (std::string word; stream >> word;)
    words.push_back(word);
  return words;
}

// Starts seedtwin with `arguments` in a process group of its own (output discarded).
pid_t spawnInOwnProcessGroup(const std::string& arguments) {
  std::vector<std::string> words = splitWords(arguments);
  words.insert(words.begin(), SEEDTWIN_EXECUTABLE);
  const pid_t child = fork();
  if (child == 0) {
    setpgid(0, 0);
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    std::vector<char*> argv;
    for (std::string& word : words)
      argv.push_back(word.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  setpgid(child, child); // also here, so the group exists before the parent signals it
  return child;
}

struct ManifestStamp {
  ino_t inode = 0;
  timespec modified{};
};

// Every finished run's manifest (inode and modification time) under out/runs/.
std::map<std::string, ManifestStamp> finishedRuns(const std::filesystem::path& out) {
  std::map<std::string, ManifestStamp> stamps;
  std::error_code error;
  for (const auto& run : std::filesystem::directory_iterator(out / "runs", error)) {
    struct stat status {};
    if (::stat((run.path() / "manifest.json").c_str(), &status) == 0)
      stamps[run.path().filename().string()] = {status.st_ino, status.st_mtim};
  }
  return stamps;
}

// 8 runs of 6 seeds on the bare belt, one at a time: about 0.1 s a run, and as much again
// for syncing its four files to disk.
std::string killableSweep(const std::filesystem::path& out) {
  return "--threads 1 --seed 11 sweep --set belt.surface=bare_belt --set seeds.max_count=6 "
         "--grid belt.speed_mps=0.5,1.5 --replicates 4 --out " +
         out.string();
}
constexpr size_t kKillableRuns = 8;

TEST(SweepCommand, ResumesAfterSigkillToTheSameBytesAsAnUninterruptedSweep) {
  const auto folder = freshFolder();
  // The uninterrupted sweep runs meanwhile, on the other core.
  const pid_t reference = spawnInOwnProcessGroup(killableSweep(folder / "uninterrupted"));
  ASSERT_GT(reference, 0);

  const auto out = folder / "killed";
  const pid_t sweep = spawnInOwnProcessGroup(killableSweep(out));
  ASSERT_GT(sweep, 0);
  bool killed = false;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < give_up) {
    if (finishedRuns(out).size() >= 2) {
      ::kill(-sweep, SIGKILL);
      killed = true;
      break;
    }
    int status = 0;
    if (waitpid(sweep, &status, WNOHANG) == sweep)
      break; // ended before 2 runs were seen: reported below
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_TRUE(killed) << "the sweep ended (or hung) before it could be killed partway";
  int status = 0;
  waitpid(sweep, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  const std::map<std::string, ManifestStamp> before = finishedRuns(out);
  ASSERT_LT(before.size(), kKillableRuns) << "killed partway, not after the last run";
  EXPECT_FALSE(std::filesystem::exists(out / "sweep.csv"));
  std::cout << "killed after " << before.size() << " of " << kKillableRuns << " runs\n";

  int reference_status = -1;
  waitpid(reference, &reference_status, 0);
  ASSERT_TRUE(WIFEXITED(reference_status) && WEXITSTATUS(reference_status) == 0);

  const auto resumed = runCommand(seedtwinCommand(killableSweep(out)));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  size_t reported_earlier = 0;
  for (size_t at = resumed.err.find("finished earlier"); at != std::string::npos;
       at = resumed.err.find("finished earlier", at + 1))
    ++reported_earlier;
  EXPECT_EQ(reported_earlier, before.size());

  const std::map<std::string, ManifestStamp> after = finishedRuns(out);
  EXPECT_EQ(after.size(), kKillableRuns);
  for (const auto& [id, stamp] : before) {
    ASSERT_TRUE(after.contains(id)) << id;
    EXPECT_EQ(after.at(id).inode, stamp.inode) << id << " was rewritten, not skipped";
    EXPECT_EQ(after.at(id).modified.tv_nsec, stamp.modified.tv_nsec) << id;
  }
  for (const auto& entry : std::filesystem::recursive_directory_iterator(out))
    EXPECT_EQ(entry.path().filename().string().find(".partial-"), std::string::npos)
        << "left behind: " << entry.path();

  const std::string csv = readText(out / "sweep.csv");
  EXPECT_EQ(csv, readText(folder / "uninterrupted" / "sweep.csv"));
  EXPECT_EQ(readText(out / "sweep_summary.csv"),
            readText(folder / "uninterrupted" / "sweep_summary.csv"));
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), static_cast<long>(kKillableRuns + 1));
  std::filesystem::remove_all(folder);
}

const std::string kBareBelt = "sweep --set belt.surface=bare_belt --set seeds.max_count=2 ";

TEST(SweepCommand, ZippedAxesPairValuesAndAGridFileOfTheSameDesignAgrees) {
  const auto folder = freshFolder();
  const auto zipped = runCommand(seedtwinCommand(
      "-q " + kBareBelt + "--zip belt.speed_mps=0.5,1.5 --zip seeds.variety=SN42,JD17 " +
      "--replicates 2 --out " + (folder / "zip").string()));
  ASSERT_EQ(zipped.exit_code, 0) << zipped.err;
  const std::string csv = readText(folder / "zip" / "sweep.csv");
  EXPECT_THAT(csv, HasSubstr("run,belt.speed_mps,seeds.variety,replicate,seed,variety,"));
  EXPECT_THAT(csv, HasSubstr("\n0,0.5,SN42,0,"));
  EXPECT_THAT(csv, HasSubstr("\n3,1.5,JD17,1,"));
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5) << "2 pairs x 2 replicates + header";

  const std::string design = (folder / "design.yaml").string();
  std::ofstream(design) << "runs:\n"
                           "  - {belt.speed_mps: 0.5, seeds.variety: SN42}\n"
                           "  - {belt.speed_mps: 1.5, seeds.variety: JD17}\n"
                           "replicates: 2\n";
  const auto from_file = runCommand(seedtwinCommand("-q " + kBareBelt + "--grid-file " + design +
                                                    " --out " + (folder / "file").string()));
  ASSERT_EQ(from_file.exit_code, 0) << from_file.err;
  EXPECT_EQ(readText(folder / "file" / "sweep.csv"), csv);
  std::filesystem::remove_all(folder);
}

TEST(SweepCommand, BadZipOrGridFileExitsTwoNamingWhere) {
  const auto folder = freshFolder();
  const auto unequal = runCommand(
      seedtwinCommand(kBareBelt + "--zip belt.speed_mps=0.5,1.5 --zip seeds.variety=SN42 --out " +
                      (folder / "out").string()));
  EXPECT_EQ(unequal.exit_code, 2);
  EXPECT_THAT(unequal.err, HasSubstr("--zip seeds.variety=SN42: 1 values, but --zip "
                                     "belt.speed_mps=0.5,1.5 has 2"));

  const std::string design = (folder / "design.yaml").string();
  std::ofstream(design) << "runs:\n  - {belt.speed_mps: 0.5}\n  - {belt.speed_mps: fast}\n";
  const auto bad_value = runCommand(
      seedtwinCommand(kBareBelt + "--grid-file " + design + " --out " + (folder / "out").string()));
  EXPECT_EQ(bad_value.exit_code, 2);
  EXPECT_THAT(bad_value.err, HasSubstr(design + ":3:22: "));
  EXPECT_FALSE(std::filesystem::exists(folder / "out" / "runs")) << "nothing runs on bad input";
  std::filesystem::remove_all(folder);
}

} // namespace
} // namespace seedtwin
