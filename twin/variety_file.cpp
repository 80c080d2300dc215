#include "twin/variety_file.h"

#include "twin/config/bind.h"
#include "twin/config/variety_schema.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>

namespace seedtwin {

namespace {

using config::ConfigError;
using config::ConfigFileRef;
using config::ConfigIssue;
using config::SourceLocation;

constexpr const char* kBuiltInVarietyFolder = "configs/seeds/";
constexpr const char* kVarietyExtension = ".yaml";
// How far the mean dimensions' sphericity may be from the measured one (the issue's rule).
constexpr double kSphericityToleranceInPoints = 0.2;
// How far 100 x density x ellipsoid volume may be from the stated 100-seed mass: a seed is
// not an exact ellipsoid, but a larger gap means a wrong unit or a typo.
constexpr double kHundredSeedMassTolerance = 0.10;

SourceLocation whereSet(const config::BoundConfig<VarietyFile>& bound,
                        const config::LayeredConfig& layers, const std::string& path) {
  const auto found = bound.origins.find(path);
  if (found != bound.origins.end())
    return found->second;
  const std::string section = path.substr(0, path.find('.'));
  if (const auto where = layers.sections.find(section); where != layers.sections.end())
    return where->second;
  return {layers.top.name, 1, 1, layers.top.built_in};
}

// Rules between keys, which no single key's range can express.
void checkVarietyRules(const config::BoundConfig<VarietyFile>& bound,
                       const config::LayeredConfig& layers) {
  const seeds::Variety& seed = bound.settings.seed;
  std::vector<ConfigIssue> issues;
  if (!(seed.length >= seed.width && seed.width >= seed.thickness))
    issues.push_back(
        {whereSet(bound, layers, "seed.width_mm"),
         fmt::format("the axes must be ordered length_mm >= width_mm >= thickness_mm (L the "
                     "longest, T the shortest), got {:g} >= {:g} >= {:g}",
                     seed.length * 1e3, seed.width * 1e3, seed.thickness * 1e3)});
  const double model_sphericity = 100.0 * seeds::sphericity(seeds::meanAxes(seed));
  if (std::abs(model_sphericity - 100.0 * seed.sphericity) > kSphericityToleranceInPoints)
    issues.push_back(
        {whereSet(bound, layers, "seed.sphericity_percent"),
         fmt::format("the mean length, width and thickness give a sphericity (L W T)^(1/3) / L "
                     "of {:.2f} %, but 'seed.sphericity_percent' is {:.2f} % (more than {} "
                     "points apart): adjust the dimensions",
                     model_sphericity, 100.0 * seed.sphericity, kSphericityToleranceInPoints)});
  const double ellipsoid_mass =
      100.0 * seed.density * seeds::ellipsoidVolume(seeds::meanAxes(seed));
  if (std::abs(seed.hundred_seed_mass / ellipsoid_mass - 1.0) > kHundredSeedMassTolerance)
    issues.push_back(
        {whereSet(bound, layers, "seed.hundred_seed_mass_g"),
         fmt::format("'seed.hundred_seed_mass_g' is {:.2f} g, but 100 x density x pi/6 L W T is "
                     "{:.2f} g (more than {:.0f} % apart): check the units of the density and "
                     "the dimensions",
                     seed.hundred_seed_mass * 1e3, ellipsoid_mass * 1e3,
                     100.0 * kHundredSeedMassTolerance)});
  // The contact parameters have the soil-soil defaults of EepaParameters; a variety that
  // forgot one would silently get the soil's value. The two model choices the paper does not
  // print (rolling model, pull-off rule) keep their documented defaults.
  for (const auto& field : config::varietySchema().fields) {
    const bool contact_key =
        field.path.starts_with("seed_seed.") || field.path.starts_with("seed_soil.");
    const bool model_choice =
        field.path.ends_with(".rolling_model") || field.path.ends_with(".pull_off_rule");
    if (contact_key && !model_choice && !bound.origins.contains(field.path))
      issues.push_back({whereSet(bound, layers, field.path),
                        fmt::format("missing key '{}' ({}): a variety file gives every contact "
                                    "parameter of the paper's Table 1 (seed_seed) and Table 9 "
                                    "(seed_soil)",
                                    field.path, field.doc)});
  }
  if (!issues.empty())
    throw ConfigError(std::move(issues));
}

bool isPlainFileName(const std::string& name) {
  return !name.empty() && name != "." && name != ".." &&
         name.find_first_of("/\\") == std::string::npos;
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names)
    text += (text.empty() ? "" : ", ") + name;
  return text.empty() ? "none" : text;
}

} // namespace

VarietyFile loadVarietyFile(const ConfigFileRef& file) {
  const config::LayeredConfig layers = config::loadLayeredConfig(file);
  config::BoundConfig<VarietyFile> bound = config::bindConfig(config::varietySchema(), layers);
  checkVarietyRules(bound, layers);
  bound.settings.seed.name = std::filesystem::path(file.name).stem().string();
  return bound.settings;
}

ConfigFileRef findVarietyFile(const std::string& name, const ConfigFileRef& layout,
                              const SourceLocation& named_at) {
  if (!isPlainFileName(name))
    throw ConfigError({{named_at, fmt::format("variety name '{}' must be a plain file name such "
                                              "as SN42 (the file seeds/<name>.yaml)",
                                              name)}});
  const ConfigFileRef beside_layout =
      config::resolveInclude(layout, "seeds/" + name + kVarietyExtension);
  if (config::readConfigFile(beside_layout))
    return beside_layout;
  const ConfigFileRef built_in{kBuiltInVarietyFolder + name + kVarietyExtension, true};
  if (config::builtInConfigFiles().contains(built_in.name))
    return built_in;
  const std::vector<std::string> available = availableVarieties(layout);
  std::string message =
      fmt::format("unknown variety '{}': neither {} nor a built-in {} exists; available: {}", name,
                  beside_layout.name, built_in.name, joinNames(available));
  if (auto suggestion = config::suggestKey(name, "", available))
    message += fmt::format(" (did you mean '{}'?)", *suggestion);
  throw ConfigError({{named_at, message}});
}

VarietyFile loadVariety(const std::string& name, const ConfigFileRef& layout,
                        const SourceLocation& named_at) {
  return loadVarietyFile(findVarietyFile(name, layout, named_at));
}

std::vector<std::string> builtInVarieties() {
  std::vector<std::string> names;
  for (const auto& [path, text] : config::builtInConfigFiles())
    if (path.starts_with(kBuiltInVarietyFolder) && path.ends_with(kVarietyExtension) &&
        path.find('/', std::string(kBuiltInVarietyFolder).size()) == std::string::npos)
      names.push_back(std::filesystem::path(path).stem().string());
  return names; // the map is sorted by path
}

std::vector<std::string> availableVarieties(const ConfigFileRef& layout) {
  std::vector<std::string> names = builtInVarieties();
  if (!layout.built_in) {
    const std::filesystem::path folder = std::filesystem::path(layout.name).parent_path() / "seeds";
    std::error_code error;
    for (const auto& entry : std::filesystem::directory_iterator(folder, error))
      if (entry.is_regular_file() && entry.path().extension() == kVarietyExtension)
        names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

} // namespace seedtwin
