#pragma once
// The schema of a configuration file: every key with its type, unit, range, documentation
// and where it lands in a typed settings struct. Defaults are not repeated here: they are
// the in-class initialisers of the settings structs, read off a default-constructed root.
// One schema drives loading, `seedtwin check` output and docs/configuration.md.

#include "twin/config/units.h"

#include <fmt/format.h>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>
#include <yaml-cpp/yaml.h>

namespace seedtwin::config {

enum class FieldKind { Number, Integer, Flag, Text, Choice, NumberList };

template <class Root>
struct FieldSpec {
  std::string path; // "belt.speed_mps"
  FieldKind kind = FieldKind::Number;
  Unit unit = units::none;
  Interval range;                   // numbers, integers, each element of a list
  std::vector<std::string> choices; // valid names of a Choice
  std::string doc;
  bool required = false;
  // Parses a YAML value into the root (converting to SI); returns a message on bad input.
  std::function<std::optional<std::string>(Root&, const YAML::Node&)> read;
  // The current value as YAML text, in the key's unit.
  std::function<std::string(const Root&)> write;
};

struct SectionSpec {
  std::string path;
  std::string doc;
};

// A section with an `enabled` flag that turns on when any other key in it is set.
template <class Root>
struct SwitchSpec {
  std::string section;
  std::function<bool&(Root&)> enabled;
};

template <class Root>
struct Schema {
  std::string title;
  std::vector<SectionSpec> sections;
  std::vector<FieldSpec<Root>> fields;
  std::vector<SwitchSpec<Root>> switches;

  const FieldSpec<Root>* findField(const std::string& path) const {
    for (const FieldSpec<Root>& field : fields)
      if (field.path == path)
        return &field;
    return nullptr;
  }
  bool isSection(const std::string& path) const {
    for (const SectionSpec& section : sections)
      if (section.path == path)
        return true;
    return false;
  }
};

namespace detail {

std::string formatNumber(double value);
std::string describeNode(const YAML::Node& node);
std::optional<std::string> readFiniteNumber(const YAML::Node& node, const Unit& unit,
                                            const Interval& range, double& value_in_si);
std::optional<std::string> readInteger(const YAML::Node& node, const Interval& range, int& value);
std::optional<std::string> readFlag(const YAML::Node& node, bool& value);
std::optional<std::string> readText(const YAML::Node& node, std::string& value);
std::optional<std::string> readChoiceIndex(const YAML::Node& node,
                                           const std::vector<std::string>& names, int& index);

} // namespace detail

// Adds the fields of one settings struct `Section` reached from `Root` through `access`.
template <class Root, class Section>
class SectionBuilder {
public:
  using Access = std::function<Section&(Root&)>;
  using View = std::function<const Section&(const Root&)>;

  SectionBuilder(Schema<Root>& schema, std::string prefix, Access access, View view)
      : schema_(schema), prefix_(std::move(prefix)), access_(std::move(access)),
        view_(std::move(view)) {}

  template <class Sub>
  SectionBuilder<Root, Sub> section(const std::string& name, Sub Section::*member,
                                    std::string doc) {
    const std::string path = join(name);
    schema_.sections.push_back({path, std::move(doc)});
    Access access = access_;
    View view = view_;
    return SectionBuilder<Root, Sub>(
        schema_, path, [access, member](Root& root) -> Sub& { return access(root).*member; },
        [view, member](const Root& root) -> const Sub& { return view(root).*member; });
  }

  SectionBuilder& number(const std::string& key, double Section::*member, const Unit& unit,
                         const Interval& range, std::string doc) {
    checkSuffix(key, unit);
    FieldSpec<Root>& field = add(key, FieldKind::Number, std::move(doc));
    field.unit = unit;
    field.range = range;
    Access access = access_;
    View view = view_;
    field.read = [access, member, unit,
                  range](Root& root, const YAML::Node& node) -> std::optional<std::string> {
      return detail::readFiniteNumber(node, unit, range, access(root).*member);
    };
    field.write = [view, member, unit](const Root& root) {
      return detail::formatNumber(view(root).*member / unit.to_si);
    };
    return *this;
  }

  // A number that may stay unset (written `unset`, also in the resolved YAML): the core then
  // takes the value from elsewhere, as the key's doc says (a seed-soil override left unset
  // keeps the variety's).
  SectionBuilder& optionalNumber(const std::string& key, std::optional<double> Section::*member,
                                 const Unit& unit, const Interval& range, std::string doc) {
    checkSuffix(key, unit);
    FieldSpec<Root>& field = add(key, FieldKind::Number, std::move(doc));
    field.unit = unit;
    field.range = range;
    Access access = access_;
    View view = view_;
    field.read = [access, member, unit,
                  range](Root& root, const YAML::Node& node) -> std::optional<std::string> {
      if (node.IsScalar() && node.Scalar() == "unset") {
        access(root).*member = std::nullopt;
        return std::nullopt;
      }
      double value = 0.0;
      std::optional<std::string> error = detail::readFiniteNumber(node, unit, range, value);
      if (!error)
        access(root).*member = value;
      return error;
    };
    field.write = [view, member, unit](const Root& root) {
      const std::optional<double>& value = view(root).*member;
      return value ? detail::formatNumber(*value / unit.to_si) : std::string("unset");
    };
    return *this;
  }

  SectionBuilder& integer(const std::string& key, int Section::*member, const Interval& range,
                          std::string doc) {
    FieldSpec<Root>& field = add(key, FieldKind::Integer, std::move(doc));
    field.range = range;
    Access access = access_;
    View view = view_;
    field.read = [access, member, range](Root& root, const YAML::Node& node) {
      return detail::readInteger(node, range, access(root).*member);
    };
    field.write = [view, member](const Root& root) { return std::to_string(view(root).*member); };
    return *this;
  }

  SectionBuilder& flag(const std::string& key, bool Section::*member, std::string doc) {
    FieldSpec<Root>& field = add(key, FieldKind::Flag, std::move(doc));
    Access access = access_;
    View view = view_;
    field.read = [access, member](Root& root, const YAML::Node& node) {
      return detail::readFlag(node, access(root).*member);
    };
    field.write = [view, member](const Root& root) {
      return std::string(view(root).*member ? "true" : "false");
    };
    return *this;
  }

  SectionBuilder& text(const std::string& key, std::string Section::*member, std::string doc) {
    FieldSpec<Root>& field = add(key, FieldKind::Text, std::move(doc));
    Access access = access_;
    View view = view_;
    field.read = [access, member](Root& root, const YAML::Node& node) {
      return detail::readText(node, access(root).*member);
    };
    field.write = [view, member](const Root& root) {
      const std::string& value = view(root).*member;
      return value.empty() ? std::string("\"\"") : value;
    };
    return *this;
  }

  template <class Enum>
  SectionBuilder& choice(const std::string& key, Enum Section::*member,
                         std::vector<std::pair<std::string, Enum>> names, std::string doc) {
    return choiceField(
        key, choiceNames(names), std::move(doc),
        [member, names](Section& section, size_t index) { section.*member = names[index].second; },
        [member, names](const Section& section) {
          return nameOfChoice(names, section.*member).value_or("?");
        });
  }

  // A choice that may stay unset (written `unset`), like optionalNumber.
  template <class Enum>
  SectionBuilder& optionalChoice(const std::string& key, std::optional<Enum> Section::*member,
                                 std::vector<std::pair<std::string, Enum>> names, std::string doc) {
    std::vector<std::string> choices = choiceNames(names);
    choices.push_back("unset");
    return choiceField(
        key, std::move(choices), std::move(doc),
        [member, names](Section& section, size_t index) {
          if (index < names.size())
            section.*member = names[index].second;
          else
            section.*member = std::nullopt;
        },
        [member, names](const Section& section) {
          const std::optional<Enum>& value = section.*member;
          return value ? nameOfChoice(names, *value).value_or("?") : std::string("unset");
        });
  }

  SectionBuilder& numberList(const std::string& key, std::vector<double> Section::*member,
                             const Unit& unit, const Interval& range, std::string doc) {
    checkSuffix(key, unit);
    FieldSpec<Root>& field = add(key, FieldKind::NumberList, std::move(doc));
    field.unit = unit;
    field.range = range;
    Access access = access_;
    View view = view_;
    field.read = [access, member, unit,
                  range](Root& root, const YAML::Node& node) -> std::optional<std::string> {
      if (!node.IsSequence() || node.size() == 0)
        return fmt::format("must be a non-empty list of numbers in {}, got {}", unit.name,
                           detail::describeNode(node));
      std::vector<double> values;
      for (const YAML::Node& element : node) {
        double value = 0.0;
        if (auto problem = detail::readFiniteNumber(element, unit, range, value))
          return "each element " + *problem;
        values.push_back(value);
      }
      access(root).*member = std::move(values);
      return std::nullopt;
    };
    field.write = [view, member, unit](const Root& root) {
      std::string text = "[";
      for (double value : view(root).*member) {
        if (text.size() > 1)
          text += ", ";
        text += detail::formatNumber(value / unit.to_si);
      }
      return text + "]";
    };
    return *this;
  }

  // Marks the last added key as required: it has no default that makes sense.
  SectionBuilder& required() {
    schema_.fields.back().required = true;
    return *this;
  }

  // This section has a flag `enabled` that defaults to false and turns on when any
  // other key of the section is set.
  SectionBuilder& switchable(bool Section::*enabled, std::string doc) {
    flag("enabled", enabled, std::move(doc));
    Access access = access_;
    schema_.switches.push_back(
        {prefix_, [access, enabled](Root& root) -> bool& { return access(root).*enabled; }});
    return *this;
  }

private:
  std::string join(const std::string& key) const {
    return prefix_.empty() ? key : prefix_ + "." + key;
  }

  FieldSpec<Root>& add(const std::string& key, FieldKind kind, std::string doc) {
    FieldSpec<Root> field;
    field.path = join(key);
    field.kind = kind;
    field.doc = std::move(doc);
    schema_.fields.push_back(std::move(field));
    return schema_.fields.back();
  }

  // A key whose unit is not SI must say so in its name (`height_mm`): the schema refuses
  // to be built otherwise, so the rule cannot be broken silently.
  static void checkSuffix(const std::string& key, const Unit& unit) {
    if (!unit.suffix.empty() && !key.ends_with(unit.suffix))
      throw std::logic_error("schema key '" + key + "' must end in '" + unit.suffix + "'");
  }

  template <class Enum>
  static std::vector<std::string>
  choiceNames(const std::vector<std::pair<std::string, Enum>>& names) {
    std::vector<std::string> choices;
    for (const auto& [name, value] : names)
      choices.push_back(name);
    return choices;
  }

  template <class Enum>
  static std::optional<std::string>
  nameOfChoice(const std::vector<std::pair<std::string, Enum>>& names, Enum value) {
    for (const auto& [name, candidate] : names)
      if (candidate == value)
        return name;
    return std::nullopt;
  }

  // A choice key: `store` receives the index of the value read into `choices`, `show` names the
  // section's current value.
  template <class Store, class Show>
  SectionBuilder& choiceField(const std::string& key, std::vector<std::string> choices,
                              std::string doc, Store store, Show show) {
    FieldSpec<Root>& field = add(key, FieldKind::Choice, std::move(doc));
    field.choices = choices;
    Access access = access_;
    View view = view_;
    field.read = [access, store, choices](Root& root,
                                          const YAML::Node& node) -> std::optional<std::string> {
      int index = 0;
      if (auto problem = detail::readChoiceIndex(node, choices, index))
        return problem;
      store(access(root), static_cast<size_t>(index));
      return std::nullopt;
    };
    field.write = [view, show](const Root& root) { return show(view(root)); };
    return *this;
  }

  Schema<Root>& schema_;
  std::string prefix_;
  Access access_;
  View view_;
};

template <class Root>
SectionBuilder<Root, Root> rootBuilder(Schema<Root>& schema) {
  return SectionBuilder<Root, Root>(
      schema, "", [](Root& root) -> Root& { return root; },
      [](const Root& root) -> const Root& { return root; });
}

} // namespace seedtwin::config
