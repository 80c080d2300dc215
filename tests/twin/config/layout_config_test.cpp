// Claims: a layout binds to typed SI settings; every class of bad input (unknown key, wrong
// type, out-of-range value, unknown enum value, missing required key, NaN) stops with the
// exact file:line:column, key path and a suggestion; setting an effect's parameter switches
// it on; the resolved YAML reads back to the same settings.

#include "config_test_files.h"
#include "twin/config/layout_schema.h"
#include "twin/config/load_layout.h"
#include "twin/config/schema_text.h"

#include <cmath>
#include <gmock/gmock.h>
#include <numbers>

namespace seedtwin::config {
namespace {

// A valid layout with one line replaced, so each test states only what it breaks.
std::string layoutWith(const std::string& belt_line, const std::string& extra = "") {
  return "version: 1\n"      // 1
         "seeds:\n"          // 2
         "  variety: SN42\n" // 3
         "belt:\n"           // 4
         "  " +
         belt_line + "\n" // 5
         + extra;
}

std::string errorOf(const std::string& path, const std::vector<std::string>& overrides = {}) {
  try {
    loadLayout(path, overrides);
  } catch (const ConfigError& error) {
    return error.what();
  }
  return "no error";
}

TEST(LayoutConfig, ValuesAreConvertedToSI) {
  testing::ConfigFiles files;
  const std::string path = files.write(
      "x.yaml", layoutWith("speed_mps: 1.25", "wheel:\n  radius_mm: 40\n  speed_rpm: 30\n"
                                              "  release_angle_deg: 90\n  rows_y_mm: [-50, 50]\n"));
  const Layout layout = loadLayout(path, {}).bound.settings;
  EXPECT_DOUBLE_EQ(layout.belt.speed, 1.25);
  EXPECT_DOUBLE_EQ(layout.wheel.radius, 0.040);
  EXPECT_DOUBLE_EQ(layout.wheel.speed, 30.0 * 2.0 * std::numbers::pi / 60.0);
  EXPECT_DOUBLE_EQ(layout.wheel.release_angle, std::numbers::pi / 2.0);
  ASSERT_EQ(layout.wheel.rows_y.size(), 2u);
  EXPECT_DOUBLE_EQ(layout.wheel.rows_y[1], 0.050);
  EXPECT_EQ(layout.seeds.variety, "SN42");
}

TEST(LayoutConfig, MisspeltKeyIsNamedWithItsPositionAndASuggestion) {
  testing::ConfigFiles files;
  const std::string path = files.write("x.yaml", layoutWith("belt_sped: 0.5"));
  EXPECT_EQ(errorOf(path),
            path + ":5:3: unknown key 'belt_sped' in 'belt' (did you mean 'speed_mps'?)");
}

TEST(LayoutConfig, MisspeltSectionIsReportedOnceWithASuggestion) {
  testing::ConfigFiles files;
  const std::string path =
      files.write("x.yaml", layoutWith("speed_mps: 0.5", "wheell:\n  cells: 3\n  radius_mm: 30\n"));
  EXPECT_EQ(errorOf(path), path + ":6:1: unknown key 'wheell' (did you mean 'wheel'?)");
}

TEST(LayoutConfig, UnknownKeyWithoutCloseMatchHasNoSuggestion) {
  testing::ConfigFiles files;
  const std::string path = files.write("x.yaml", layoutWith("colour: red"));
  EXPECT_EQ(errorOf(path), path + ":5:3: unknown key 'colour' in 'belt'");
}

TEST(LayoutConfig, WrongTypeNamesTheExpectedUnit) {
  testing::ConfigFiles files;
  const std::string path = files.write("x.yaml", layoutWith("speed_mps: fast"));
  EXPECT_EQ(errorOf(path), path + ":5:14: 'belt.speed_mps' must be a number in m/s, got 'fast'");
}

TEST(LayoutConfig, NotANumberIsRefused) {
  testing::ConfigFiles files;
  const std::string path = files.write("x.yaml", layoutWith("speed_mps: .nan"));
  EXPECT_EQ(errorOf(path), path + ":5:14: 'belt.speed_mps' must be a finite number, got '.nan'");
}

TEST(LayoutConfig, NegativeDensityIsOutOfRange) {
  testing::ConfigFiles files;
  const std::string path = files.write(
      "x.yaml", layoutWith("speed_mps: 1", "soil:\n  material:\n    density_kgpm3: -2600\n"));
  EXPECT_EQ(errorOf(path), path + ":8:20: 'soil.material.density_kgpm3' is -2600 but must be > 0");
}

TEST(LayoutConfig, NegativeLengthIsOutOfRange) {
  testing::ConfigFiles files;
  const std::string path =
      files.write("x.yaml", layoutWith("speed_mps: 1", "tray:\n  length_mm: -500\n"));
  EXPECT_EQ(errorOf(path), path + ":7:14: 'tray.length_mm' is -500 but must be > 0");
}

TEST(LayoutConfig, RestitutionMustLieInZeroOne) {
  testing::ConfigFiles files;
  for (const std::string value : {"0", "1.2"}) {
    const std::string path = files.write("x.yaml", layoutWith("seed_restitution: " + value));
    EXPECT_EQ(errorOf(path),
              path + ":5:21: 'belt.seed_restitution' is " + value + " but must be (0, 1]");
  }
  const std::string valid = files.write("ok.yaml", layoutWith("seed_restitution: 1"));
  EXPECT_DOUBLE_EQ(loadLayout(valid, {}).bound.settings.belt.seed_restitution, 1.0);
}

TEST(LayoutConfig, NegativeFrictionIsRefused) {
  testing::ConfigFiles files;
  const std::string path = files.write("x.yaml", layoutWith("seed_friction: -0.1"));
  EXPECT_EQ(errorOf(path), path + ":5:18: 'belt.seed_friction' is -0.1 but must be >= 0");
}

TEST(LayoutConfig, PlasticityRatioMustLieInZeroOneOpen) {
  testing::ConfigFiles files;
  const std::string path = files.write(
      "x.yaml", layoutWith("speed_mps: 1", "soil:\n  soil_soil:\n    plasticity_ratio: 1\n"));
  EXPECT_EQ(errorOf(path),
            path + ":8:23: 'soil.soil_soil.plasticity_ratio' is 1 but must be [0, 1)");
}

TEST(LayoutConfig, UnknownEnumValueListsTheValidOnes) {
  testing::ConfigFiles files;
  const std::string path = files.write("x.yaml", layoutWith("surface: sand"));
  EXPECT_EQ(errorOf(path), path + ":5:12: 'belt.surface' has unknown value 'sand' (valid: "
                                  "tray_on_belt, bare_belt)");
}

TEST(LayoutConfig, AnOptionalChoiceStaysUnsetTakesAValueAndListsTheValidOnes) {
  testing::ConfigFiles files;
  const std::string path = files.write("x.yaml", layoutWith("speed_mps: 1"));
  EXPECT_FALSE(loadLayout(path, {}).bound.settings.seed_soil.pull_off_rule.has_value());
  const LoadedLayout set = loadLayout(path, {"seed_soil.pull_off_rule=effective_radius"});
  EXPECT_EQ(set.bound.settings.seed_soil.pull_off_rule, soil::PullOffForceRule::EffectiveRadius);
  EXPECT_FALSE(loadLayout(path, {"seed_soil.pull_off_rule=effective_radius",
                                 "seed_soil.pull_off_rule=unset"})
                   .bound.settings.seed_soil.pull_off_rule.has_value());
  EXPECT_EQ(errorOf(path, {"seed_soil.pull_off_rule=jkr"}),
            "--set seed_soil.pull_off_rule=jkr: 'seed_soil.pull_off_rule' has unknown value 'jkr' "
            "(valid: contact_patch, effective_radius, unset)");
  const std::string printed = resolvedYaml(layoutSchema(), set.bound.settings, nullptr);
  EXPECT_NE(printed.find("pull_off_rule: effective_radius"), std::string::npos) << printed;
  const LoadedLayout reread = loadLayout(files.write("resolved.yaml", printed), {});
  EXPECT_EQ(reread.bound.settings.seed_soil.pull_off_rule, soil::PullOffForceRule::EffectiveRadius);
}

TEST(LayoutConfig, MissingRequiredKeyIsNamed) {
  testing::ConfigFiles files;
  const std::string path = files.write("x.yaml", "version: 1\nbelt:\n  speed_mps: 1\n");
  EXPECT_EQ(errorOf(path), path + ":1:1: missing required key 'seeds.variety' (Soybean variety: "
                                  "the name of a file seeds/<variety>.yaml (SN42, JD17, ZD39).)");
}

TEST(LayoutConfig, EveryProblemIsReportedNotJustTheFirst) {
  testing::ConfigFiles files;
  const std::string path =
      files.write("x.yaml", layoutWith("speed_mps: fast", "tray:\n  width_mm: 0\n  hight_mm: 3\n"));
  EXPECT_EQ(errorOf(path), path + ":5:14: 'belt.speed_mps' must be a number in m/s, got 'fast'\n" +
                               path + ":7:13: 'tray.width_mm' is 0 but must be > 0\n" + path +
                               ":8:3: unknown key 'hight_mm' in 'tray'");
}

TEST(LayoutConfig, OverrideErrorsNameTheCommandLine) {
  testing::ConfigFiles files;
  const std::string path = files.write("x.yaml", layoutWith("speed_mps: 1"));
  EXPECT_EQ(errorOf(path, {"belt.speed_mps=-1"}),
            "--set belt.speed_mps=-1: 'belt.speed_mps' is -1 but must be [0, 10]");
  // A belt so fast that the tray would pass under the wheel before any cell releases a seed.
  EXPECT_EQ(errorOf(path, {"belt.speed_mps=1e9"}),
            "--set belt.speed_mps=1e9: 'belt.speed_mps' is 1e9 but must be [0, 10]");
  EXPECT_EQ(errorOf(path, {"belt.sped_mps=1"}),
            "--set belt.sped_mps=1: unknown key 'sped_mps' in 'belt' (did you mean 'speed_mps'?)");
}

TEST(LayoutConfig, CrossFieldRuleNamesTheKey) {
  testing::ConfigFiles files;
  const std::string path =
      files.write("x.yaml", layoutWith("speed_mps: 1", "wheel:\n  centre_height_mm: 20\n"));
  EXPECT_EQ(errorOf(path), path + ":7:21: 'wheel.centre_height_mm' must exceed 'wheel.radius_mm': "
                                  "the wheel would cut into the soil");
}

TEST(LayoutConfig, SettingAnEffectParameterSwitchesTheEffectOn) {
  testing::ConfigFiles files;
  const std::string path = files.write("x.yaml", layoutWith("speed_mps: 1"));
  const Layout plain = loadLayout(path, {}).bound.settings;
  EXPECT_FALSE(plain.effects.tray_cross_slope.enabled);

  const Layout sloped = loadLayout(path, {"effects.tray_cross_slope.angle_deg=2"}).bound.settings;
  EXPECT_TRUE(sloped.effects.tray_cross_slope.enabled);
  EXPECT_DOUBLE_EQ(sloped.effects.tray_cross_slope.angle, 2.0 * std::numbers::pi / 180.0);
  EXPECT_FALSE(sloped.effects.air_drag.enabled);

  const Layout off = loadLayout(path, {"effects.tray_cross_slope.angle_deg=2",
                                       "effects.tray_cross_slope.enabled=false"})
                         .bound.settings;
  EXPECT_FALSE(off.effects.tray_cross_slope.enabled);
}

TEST(LayoutConfig, ResolvedYamlReadsBackToTheSameSettings) {
  testing::ConfigFiles files;
  const std::string path = files.write(
      "x.yaml", layoutWith("speed_mps: 0.8125", "wheel:\n  rows_y_mm: [-12.5, 0, 37]\n"));
  const LoadedLayout first = loadLayout(path, {"effects.soil_roughness.amplitude_mm=0.3"});
  const std::string printed = resolvedYaml(layoutSchema(), first.bound.settings, nullptr);
  const std::string reread_path = files.write("resolved.yaml", printed);
  const LoadedLayout second = loadLayout(reread_path, {});
  EXPECT_EQ(resolvedYaml(layoutSchema(), second.bound.settings, nullptr), printed);
  EXPECT_DOUBLE_EQ(second.bound.settings.belt.speed, 0.8125);
  EXPECT_TRUE(second.bound.settings.effects.soil_roughness.enabled);
  EXPECT_DOUBLE_EQ(second.bound.settings.effects.soil_roughness.amplitude, 0.3e-3);
}

TEST(LayoutConfig, ExplainSaysWhereEachValueCameFrom) {
  testing::ConfigFiles files;
  const std::string path = files.write("x.yaml", layoutWith("speed_mps: 1"));
  const LoadedLayout loaded = loadLayout(path, {"wheel.cells=12"});
  const std::string text =
      resolvedYaml(layoutSchema(), loaded.bound.settings, &loaded.bound.origins);
  EXPECT_THAT(text, ::testing::HasSubstr("speed_mps: 1  # m/s; from " + path + ":5:14\n"));
  EXPECT_THAT(text, ::testing::HasSubstr("cells: 12  # from --set wheel.cells=12\n"));
  EXPECT_THAT(text, ::testing::HasSubstr("depth_mm: 8  # mm; default\n"));
}

TEST(LayoutConfig, BuiltInDefaultLayoutIsThePapersBench) {
  const LoadedLayout loaded = loadLayout("", {});
  const Layout& layout = loaded.bound.settings;
  EXPECT_EQ(layout.seeds.variety, "SN42");
  EXPECT_DOUBLE_EQ(layout.belt.speed, 0.5);
  // 20 r/min at the 33 mm release radius is the paper's 0.07 m/s linear speed (5.4).
  EXPECT_NEAR(layout.wheel.speed * layout.wheel.radius, 0.07, 0.0005);
  EXPECT_EQ(layout.wheel.rows_y.size(), 2u);
  EXPECT_TRUE(loaded.layers.top.built_in);
  EXPECT_EQ(loaded.layers.files_read.size(), 2u) << "the default includes the bench base file";
}

TEST(LayoutConfig, EveryNonSIKeyNamesItsUnit) {
  for (const FieldSpec<Layout>& field : layoutSchema().fields) {
    if (!field.unit.suffix.empty()) {
      EXPECT_TRUE(field.path.ends_with(field.unit.suffix)) << field.path;
    }
  }
}

} // namespace
} // namespace seedtwin::config
