#pragma once
// Reading a YAML document that is not a layout (grid files, the paper's reference values)
// with errors that point into it: yaml-cpp's 0-based marks as the 1-based file:line:column
// editors show.

#include <string>
#include <yaml-cpp/yaml.h>

namespace seedtwin::config {

// Throws ConfigError at `mark` in `file`; a null mark points at the file's start.
[[noreturn]] void failAtMark(const std::string& file, const YAML::Mark& mark,
                             const std::string& message);

// The parsed text; a syntax error is a ConfigError at its position.
YAML::Node loadYamlDocument(const std::string& text, const std::string& file);

} // namespace seedtwin::config
