// Every file the suite reads is validated: each kind of bad input is
// refused with a message naming the file, the field and what was expected.

#include <gtest/gtest.h>

#include <array>
#include <fstream>
#include <regex>

#include "components/pid/pid.h"
#include "sim/base/config_reader.h"
#include "sim/base/input_error.h"
#include "sim/base/plain_name.h"
#include "sim/scenario.h"
#include "tests/test_support.h"

namespace hydestoc {
namespace {

std::string shipped_text(const std::string& name) {
  std::ifstream in(shipped_config_dir() / name);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The message of the InputError that `load` throws ("" if none).
template <typename Load>
std::string refusal(Load load) {
  try {
    load();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string vehicle_refusal(const std::string& text) {
  return refusal([&] { parse_vehicle_config(ConfigNode::load_string(text, "vehicle.yaml")); });
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

/// The refusal of the shipped scenarios.yaml with `from` replaced by `to`.
std::string scenarios_refusal(const std::string& from, const std::string& to) {
  const std::string text = replaced(shipped_text("scenarios.yaml"), from, to);
  return refusal([&] { parse_scenario_file(ConfigNode::load_string(text, "scenarios.yaml")); });
}

TEST(Config, ShippedFilesLoad) {
  EXPECT_NO_THROW(testing::shipped_vehicle());
  EXPECT_NO_THROW(testing::shipped_scenarios());
  EXPECT_NO_THROW(load_pid_gains(shipped_config_dir() / "pid_gains.yaml"));
}

TEST(Config, MissingFileIsRefusedNamingIt) {
  const std::string m = refusal([] { load_vehicle_config("/no/such/vehicle.yaml"); });
  EXPECT_NE(m.find("/no/such/vehicle.yaml"), std::string::npos) << m;
}

TEST(Config, MalformedYamlIsRefusedWithItsLine) {
  const std::string m = vehicle_refusal("body: [1, 2\n  mass: {");
  EXPECT_NE(m.find("vehicle.yaml: malformed YAML at line"), std::string::npos) << m;
}

TEST(Config, MissingFieldIsRefusedNamingIt) {
  const std::string m =
      vehicle_refusal(replaced(shipped_text("vehicle.yaml"), "  mass_full_kg: 25.222", ""));
  EXPECT_NE(m.find("body.mass_full_kg: expected a number"), std::string::npos) << m;
  EXPECT_NE(m.find("missing"), std::string::npos) << m;
}

TEST(Config, OutOfRangeFieldIsRefusedWithTheRange) {
  const std::string m = vehicle_refusal(
      replaced(shipped_text("vehicle.yaml"), "max_angle_deg: 15.0", "max_angle_deg: 120.0"));
  EXPECT_NE(m.find("nozzle.max_angle_deg: expected a number in [0, 89], got '120.0'"),
            std::string::npos)
      << m;
}

TEST(Config, NanIsRefused) {
  const std::string m = vehicle_refusal(
      replaced(shipped_text("vehicle.yaml"), "gravity_mps2: 9.81", "gravity_mps2: .nan"));
  EXPECT_NE(m.find("gravity_mps2: expected a number"), std::string::npos) << m;
}

TEST(Config, UnknownFieldIsRefused) {
  const std::string m = vehicle_refusal(
      replaced(shipped_text("vehicle.yaml"), "  width_m: 0.667", "  width_m: 0.667\n  widht_m: 1"));
  EXPECT_NE(m.find("body.widht_m: unknown field"), std::string::npos) << m;
}

TEST(Config, WrongTypeIsRefused) {
  const std::string m =
      vehicle_refusal(replaced(shipped_text("vehicle.yaml"), "zero_commands_after_touchdown: true",
                               "zero_commands_after_touchdown: sometimes"));
  EXPECT_NE(m.find("zero_commands_after_touchdown: expected true or false"), std::string::npos)
      << m;
}

TEST(Config, UnknownScenarioSetAndWindAreRefusedListingTheKnown) {
  const ScenarioFile file = testing::shipped_scenarios();
  std::string m = refusal([&] { file.set("windy"); });
  EXPECT_NE(m.find("--scenario: expected one of calm, dispersed, hard_starts, reference, wind50, "
                   "wind50_dir, wind50_ground, got 'windy'"),
            std::string::npos)
      << m;
  m = refusal([&] { file.wind("hurricane"); });
  EXPECT_NE(m.find("got 'hurricane'"), std::string::npos) << m;
}

TEST(Config, UnknownWindDirectionAndNonBooleanOnGroundAreRefusedByName) {
  std::string m = scenarios_refusal("direction: random", "direction: sideways");
  EXPECT_NE(m.find("winds.gusts_eps50_dir.wind.direction"), std::string::npos) << m;
  EXPECT_NE(m.find("sideways"), std::string::npos) << m;
  m = scenarios_refusal("on_ground: true", "on_ground: 3");
  EXPECT_NE(m.find("winds.gusts_eps50_ground.wind.on_ground: expected true or false"),
            std::string::npos)
      << m;
}

TEST(Config, ScenarioNamingAnUnknownWindIsRefused) {
  const std::string m = scenarios_refusal("    wind: gusts_eps50", "    wind: gale");
  EXPECT_NE(m.find("scenarios.yaml: sets.wind50.wind: expected one of"), std::string::npos) << m;
}

TEST(Config, NamesThatWouldBreakACsvRowAreRefused) {
  // Set, wind and sensor names go into episodes.csv's rows.
  for (const auto& [from, to, where] : std::vector<std::array<std::string, 3>>{
           {"  wind50:  ", "  \"wind,50\":  ", "scenarios.yaml: sets: expected a name of"},
           {"  gusts:  ", "  \"gu\\\"sts\":  ", "scenarios.yaml: winds: expected a name of"},
           {"  perfect:", "  \"per fect\":", "scenarios.yaml: sensors: expected a name of"}}) {
    const std::string m = scenarios_refusal(from, to);
    EXPECT_NE(m.find(where), std::string::npos) << m;
  }
  EXPECT_TRUE(is_plain_name("gusts_eps50_dir"));
  EXPECT_TRUE(is_plain_name("ddpg-400.300+td3"));
  EXPECT_FALSE(is_plain_name(""));
  EXPECT_FALSE(is_plain_name(std::string(65, 'a')));
  EXPECT_FALSE(is_plain_name("a\nb"));
}

TEST(Config, AKeyThatIsAMapOrAListIsRefusedNamingWhereItIs) {
  // YAML allows `? {a: 1}` or `? [a]` as a key (found by fuzz-scenarios).
  std::string m = scenarios_refusal("  wind50:  ", "  ? {wind: 50}\n  :  ");
  EXPECT_NE(m.find("scenarios.yaml: sets: expected a name as a key, got a map"), std::string::npos)
      << m;
  m = vehicle_refusal(replaced(shipped_text("vehicle.yaml"), "  width_m: 0.667",
                               "  width_m: 0.667\n  ? [width_m]\n  : 1"));
  EXPECT_NE(m.find("vehicle.yaml: body: expected a name as a key, got a list of 1"),
            std::string::npos)
      << m;
}

TEST(Config, InvertedRangeIsRefused) {
  const std::string m = scenarios_refusal("vy_mps: [-12.0, -5.0]", "vy_mps: [-5.0, -12.0]");
  EXPECT_NE(m.find("sets.dispersed.start.vy_mps: expected [low, high]"), std::string::npos) << m;
}

TEST(Config, GainsFileIsValidatedToo) {
  std::string text = shipped_text("pid_gains.yaml");
  text = replaced(text, "  kd: 6.0", "  kd: six");
  const std::string m =
      refusal([&] { parse_pid_gains(ConfigNode::load_string(text, "gains.yaml")); });
  EXPECT_NE(m.find("gains.yaml: side_thrusters.kd: expected a number"), std::string::npos) << m;
}

}  // namespace
}  // namespace hydestoc
