#pragma once
// Folders and files the twin tests write and read back.

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <string>

namespace seedtwin::testing {

// An empty folder under the temporary directory, named after the running test, so that tests
// ctest runs at the same time never share one.
inline std::filesystem::path freshFolder() {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto folder = std::filesystem::temp_directory_path() /
                      ("seedtwin-" + std::string(test->test_suite_name()) + "." + test->name());
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

// The whole file, or "" when it does not exist.
inline std::string readText(const std::filesystem::path& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

} // namespace seedtwin::testing
