#pragma once
// All-or-nothing output: files of one result are staged under temporary names in the output
// folder and renamed into place only by commit(). A crash, an exception or Ctrl-C before
// commit() leaves no file of the result under its real name (rename is atomic on POSIX
// within one file system), and the destructor removes what was staged and the folders the
// set created (the output folder too, if it did not exist and nothing else was put there).
// The output folder is made only when the first file is staged, so a run killed before its
// result (SIGKILL) leaves no empty folder either.

#include <filesystem>
#include <string>
#include <vector>

namespace seedtwin::io {

class OutputSet {
public:
  // Throws std::invalid_argument (bad input: exit code 2) when `folder` cannot be made.
  explicit OutputSet(std::filesystem::path folder);
  ~OutputSet();
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  // Writes `content` to the staged copy of `name` (flushed and synced). A name may contain
  // subfolders ("vtk/seeds_000000.vtp"); files are moved into place in the order staged.
  void stageText(const std::string& name, const std::string& content);
  // A temporary path for a file some library writes itself (cairo); staged under `name`.
  std::filesystem::path stagePath(const std::string& name);
  // Renames every staged file into place.
  void commit();

  const std::filesystem::path& folder() const { return folder_; }

private:
  struct Staged {
    std::filesystem::path temporary;
    std::filesystem::path final;
  };
  void makeFolder(); // on the first file staged

  std::filesystem::path folder_;
  std::vector<Staged> staged_;
  bool folder_made_ = false;
  std::vector<std::filesystem::path> created_folders_;        // subfolders, deepest first
  std::vector<std::filesystem::path> created_output_folders_; // folder_ and its new parents
  bool committed_ = false;
};

} // namespace seedtwin::io
