#include "twin/io/output_set.h"

#include <cstdio>
#include <fcntl.h>
#include <stdexcept>
#include <unistd.h>

namespace seedtwin::io {

// The folders from `folder` up to the first that exists, deepest first.
static std::vector<std::filesystem::path> missingFolders(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> missing;
  for (std::filesystem::path path = folder; !path.empty() && !std::filesystem::exists(path);
       path = path.parent_path()) {
    missing.push_back(path);
    if (path == path.parent_path())
      break;
  }
  return missing;
}

// The folder is made when the first file is staged, at the end of a run, so a run that is
// killed (SIGKILL, Ctrl-C) leaves no empty folder; whether it can be made is checked here, so
// a long run does not fail only at its end.
OutputSet::OutputSet(std::filesystem::path folder) : folder_(std::move(folder)) {
  const std::vector<std::filesystem::path> missing = missingFolders(folder_);
  const std::filesystem::path existing = missing.empty() ? folder_ : missing.back().parent_path();
  const std::filesystem::path shown = existing.empty() ? std::filesystem::path(".") : existing;
  if (!std::filesystem::is_directory(shown) || ::access(shown.c_str(), W_OK | X_OK) != 0)
    throw std::invalid_argument("cannot create output folder '" + folder_.string() + "': '" +
                                shown.string() +
                                "' is not a folder this user can write to (choose another --out)");
}

void OutputSet::makeFolder() {
  if (folder_made_)
    return;
  created_output_folders_ = missingFolders(folder_);
  std::error_code error;
  std::filesystem::create_directories(folder_, error);
  if (error)
    throw std::runtime_error("cannot create output folder '" + folder_.string() +
                             "': " + error.message());
  folder_made_ = true;
}

OutputSet::~OutputSet() {
  if (committed_)
    return;
  for (const Staged& file : staged_) {
    std::error_code ignored;
    std::filesystem::remove(file.temporary, ignored);
  }
  // Deepest first, the output folder itself last (a run that stops before its result leaves
  // no empty folder behind); remove() leaves a folder that is not empty.
  for (const auto* folders : {&created_folders_, &created_output_folders_}) {
    for (const std::filesystem::path& folder : *folders) {
      std::error_code ignored;
      std::filesystem::remove(folder, ignored);
    }
  }
}

std::filesystem::path OutputSet::stagePath(const std::string& name) {
  makeFolder();
  const std::filesystem::path final = folder_ / name;
  // A name in a subfolder (vtk/seeds.pvd) is staged beside its final place, so the rename
  // stays within one folder; subfolders this set creates go again when nothing is committed.
  const std::filesystem::path parent = final.parent_path();
  if (!std::filesystem::exists(parent)) {
    const std::vector<std::filesystem::path> missing = missingFolders(parent);
    created_folders_.insert(created_folders_.begin(), missing.begin(), missing.end());
    std::filesystem::create_directories(parent);
  }
  // Built by appending: GCC 12 warns falsely (-Wrestrict) on "." + std::string&&.
  std::string temporary_name = ".";
  temporary_name += final.filename().string();
  temporary_name += ".partial-" + std::to_string(::getpid());
  const std::filesystem::path temporary = parent / temporary_name;
  staged_.push_back({temporary, final});
  return temporary;
}

void OutputSet::stageText(const std::string& name, const std::string& content) {
  const std::filesystem::path temporary = stagePath(name);
  const int descriptor = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (descriptor < 0)
    throw std::runtime_error("cannot write '" + temporary.string() + "'");
  size_t written = 0;
  while (written < content.size()) {
    const ssize_t result = ::write(descriptor, content.data() + written, content.size() - written);
    if (result <= 0) {
      ::close(descriptor);
      throw std::runtime_error("write to '" + temporary.string() + "' failed (disk full?)");
    }
    written += static_cast<size_t>(result);
  }
  ::fsync(descriptor);
  ::close(descriptor);
}

void OutputSet::commit() {
  for (const Staged& file : staged_) {
    std::error_code error;
    std::filesystem::rename(file.temporary, file.final, error);
    if (error)
      throw std::runtime_error("cannot move '" + file.temporary.string() + "' to '" +
                               file.final.string() + "': " + error.message());
  }
  committed_ = true;
}

} // namespace seedtwin::io
