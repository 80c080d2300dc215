#include "twin/config/yaml_document.h"

#include "twin/config/config_error.h"

namespace seedtwin::config {

void failAtMark(const std::string& file, const YAML::Mark& mark, const std::string& message) {
  // Built field by field: GCC 12 warns (-Wmaybe-uninitialized) on a braced issue list.
  ConfigIssue issue;
  issue.where = {file, mark.is_null() ? 1 : mark.line + 1, mark.is_null() ? 1 : mark.column + 1,
                 false};
  issue.message = message;
  throw ConfigError(std::vector<ConfigIssue>{issue});
}

YAML::Node loadYamlDocument(const std::string& text, const std::string& file) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& error) {
    failAtMark(file, error.mark, "YAML syntax error: " + error.msg);
  }
}

} // namespace seedtwin::config
