// The policy file: a round trip keeps every bit; versions 1 (no state clip),
// 2 (no action repeat), 3 (no engine pulses) and 4 (no first hold) are still
// read; a truncated, corrupted or mismatched file, or an action repeat or
// first hold out of range, is refused with its name and the fault. A held
// policy acts at the multiples of its action repeat (after a shorter first
// hold if trained so), and flies its fe below 0 as the engine's pulses if
// trained so.

#include "components/ddpg/policy.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "components/ddpg/held_policy.h"
#include "sim/actuators.h"
#include "sim/base/fnv.h"
#include "sim/base/input_error.h"
#include "sim/engine_pulses.h"
#include "tests/test_support.h"

namespace hydestoc {
namespace {

Policy random_policy(int inputs = kPolicyStateSize) {
  Rng rng(3);
  Policy p;
  p.actor = Mlp<float>({inputs, 16, 16, kPolicyActionSize},
                       {Activation::kRelu, Activation::kSigmoid, Activation::kTanh}, rng, 0.5);
  for (int i = 0; i < kPolicyStateSize; ++i) {
    p.state_mean[i] = float(rng.uniform(-0.1, 0.1));
    p.state_std[i] = float(rng.uniform(0.5, 2.0));
  }
  p.rsf = "reference";
  p.seed = 42;
  p.trained_by = "test";
  p.state_clip = 2.5f;
  p.config_digest = 0xfedcba9876543210ULL;
  p.build = "g++ test";
  p.action_repeat = 4;
  return p;
}

std::string read(const std::filesystem::path& f) {
  std::ifstream in(f);
  std::stringstream t;
  t << in.rdbuf();
  return t.str();
}

void write(const std::filesystem::path& f, const std::string& text) {
  std::ofstream(f) << text;
}

/// `text` (a policy file) with `edit` applied to its content and the
/// checksum taken again: a well-formed file of other content.
template <typename Edit>
std::string edited(const std::string& text, Edit edit) {
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(text);
  j.erase("checksum_fnv1a64");
  edit(j);
  j["checksum_fnv1a64"] = fmt::format("{:016x}", fnv1a64(j.dump()));
  return j.dump(1);
}

std::string refusal(const std::filesystem::path& f) {
  try {
    load_policy(f);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// The policy file `good` with `key` set to `bad` is refused, saying `why`.
void expect_refused(const std::filesystem::path& dir, const std::string& good,
                    const std::string& key, const nlohmann::ordered_json& bad,
                    const std::string& why) {
  write(dir / "bad.json", edited(good, [&](nlohmann::ordered_json& j) { j[key] = bad; }));
  const std::string m = refusal(dir / "bad.json");
  EXPECT_NE(m.find("bad.json: not a usable policy: " + why), std::string::npos) << m;
}

Measurement random_measurement(Rng& rng) {
  Measurement m;
  m.x_m = rng.uniform(-5, 5);
  m.y_m = rng.uniform(0, 20);
  m.vx_mps = rng.uniform(-3, 3);
  m.vy_mps = rng.uniform(-12, 1);
  m.theta_rad = rng.uniform(-0.3, 0.3);
  m.omega_radps = rng.uniform(-1, 1);
  return m;
}

/// p and q command the same bits on `n` random measurements of `seed`
/// (each within the nozzle's limit).
void expect_same_commands(Policy& p, Policy& q, std::uint64_t seed, int n) {
  Rng rng(seed);
  for (int i = 0; i < n; ++i) {
    const Measurement m = random_measurement(rng);
    const ActuatorCommand a = p.command(m), b = q.command(m);
    EXPECT_EQ(a.fe, b.fe);
    EXPECT_EQ(a.fs, b.fs);
    EXPECT_EQ(a.psi_rad, b.psi_rad);
    EXPECT_LE(std::abs(a.psi_rad), 0.2618);
  }
}

TEST(PolicyFile, RoundTripKeepsEveryBit) {
  const auto dir = testing::temp_dir("policy");
  Policy p = random_policy();
  save_policy(p, dir / "p.json");
  Policy q = load_policy(dir / "p.json");
  EXPECT_EQ(q.rsf, "reference");
  EXPECT_EQ(q.seed, 42u);
  EXPECT_EQ(q.state_clip, 2.5f);
  EXPECT_EQ(q.config_digest, 0xfedcba9876543210ULL);
  EXPECT_EQ(q.build, "g++ test");
  EXPECT_EQ(q.action_repeat, 4);
  EXPECT_FALSE(q.engine_pulses);
  expect_same_commands(p, q, 4, 50);
  p.engine_pulses = true;
  save_policy(p, dir / "pulses.json");
  EXPECT_TRUE(load_policy(dir / "pulses.json").engine_pulses);
  std::filesystem::remove_all(dir);
}

TEST(PolicyFile, StandardisedStateIsClippedToStateClip) {
  Policy p = random_policy();
  Eigen::VectorXf far = Eigen::VectorXf::Constant(kPolicyStateSize, 100.0f);
  far[1] = -100.0f;
  far[2] = p.state_mean[2] + p.state_std[2];  // one standard deviation: inside
  const Eigen::VectorXf z = p.standardised(far);
  EXPECT_EQ(z[0], 2.5f);
  EXPECT_EQ(z[1], -2.5f);
  EXPECT_NEAR(z[2], 1.0f, 1e-6f);
  p.state_clip = 0.0f;  // none
  EXPECT_GT(p.standardised(far)[0], 40.0f);
}

TEST(PolicyFile, VersionOneFileIsReadWithoutAStateClip) {
  // The shipped reference policy was written as version 1.
  const Policy p = load_policy(shipped_config_dir() / "policies" / "ddpg-reference.json");
  EXPECT_EQ(p.state_clip, 0.0f);
  EXPECT_EQ(p.actor.input_size(), kPolicyStateSize);
}

TEST(PolicyFile, VersionTwoFileActsEveryStep) {
  const auto dir = testing::temp_dir("policy-v2");
  save_policy(random_policy(), dir / "p.json");
  write(dir / "v2.json", edited(read(dir / "p.json"), [](nlohmann::ordered_json& j) {
          j["version"] = 2;
          j.erase("action_repeat");
        }));
  EXPECT_EQ(load_policy(dir / "v2.json").action_repeat, 1);
  std::filesystem::remove_all(dir);
}

TEST(PolicyFile, VersionThreeFileFliesTheEngineOffBelowItsMinimum) {
  // The shipped GA policies were written as version 3.
  EXPECT_FALSE(load_policy(shipped_config_dir() / "policies" / "ddpg-ga15.json").engine_pulses);
  const auto dir = testing::temp_dir("policy-v3");
  Policy p = random_policy();
  p.engine_pulses = true;
  save_policy(p, dir / "p.json");
  write(dir / "v3.json", edited(read(dir / "p.json"), [](nlohmann::ordered_json& j) {
          j["version"] = 3;
          j.erase("below_minimum");
        }));
  EXPECT_FALSE(load_policy(dir / "v3.json").engine_pulses);
  for (const nlohmann::ordered_json& bad :
       {nlohmann::ordered_json("on"), nlohmann::ordered_json(1)}) {
    const std::string why = bad.is_string() ? "below_minimum: expected off or pulses, got 'on'"
                                            : "below_minimum must be off or pulses, got 1";
    expect_refused(dir, read(dir / "p.json"), "below_minimum", bad, why);
  }
  std::filesystem::remove_all(dir);
}

TEST(PolicyFile, AnActionRepeatOutOfRangeIsRefused) {
  const auto dir = testing::temp_dir("policy-repeat");
  save_policy(random_policy(), dir / "p.json");
  const std::string good = read(dir / "p.json");
  for (const nlohmann::ordered_json& bad :
       {nlohmann::ordered_json(0), nlohmann::ordered_json(61), nlohmann::ordered_json(2.5)}) {
    const std::string why = bad.is_number_integer()
                                ? "action_repeat: expected 1 to 60, got " + bad.dump()
                                : "action_repeat must be a whole number, got " + bad.dump();
    expect_refused(dir, good, "action_repeat", bad, why);
  }
  std::filesystem::remove_all(dir);
}

TEST(PolicyFile, AFirstHoldIsKeptAndOneOutOfRangeIsRefused) {
  // The shipped policies before it were written as version 4: held alike.
  EXPECT_EQ(load_policy(shipped_config_dir() / "policies" / "ddpg-precise.json").first_hold, 0);
  const auto dir = testing::temp_dir("policy-first-hold");
  Policy p = random_policy();  // action_repeat 4
  p.first_hold = 1;
  save_policy(p, dir / "p.json");
  EXPECT_EQ(load_policy(dir / "p.json").first_hold, 1);
  const std::string good = read(dir / "p.json");
  write(dir / "v4.json", edited(good, [](nlohmann::ordered_json& j) {
          j["version"] = 4;
          j.erase("first_hold");
        }));
  EXPECT_EQ(load_policy(dir / "v4.json").first_hold, 0);
  for (const nlohmann::ordered_json& bad :
       {nlohmann::ordered_json(-1), nlohmann::ordered_json(5), nlohmann::ordered_json(1.5)}) {
    const std::string why =
        bad.is_number_integer()
            ? "first_hold: expected 0 (the action repeat) to 4, got " + bad.dump()
            : "first_hold must be a whole number, got " + bad.dump();
    expect_refused(dir, good, "first_hold", bad, why);
  }
  std::filesystem::remove_all(dir);
}

TEST(ActionSchedule, DecidesAtTheStartThenAfterTheFirstHoldEveryRepeat) {
  const auto decisions = [](ActionSchedule s) {
    std::vector<int> steps;
    for (int k = 0; k < 14; ++k)
      if (s.acts_at(k))
        steps.push_back(k);
    return steps;
  };
  EXPECT_EQ(decisions({4}), (std::vector<int>{0, 4, 8, 12}));
  EXPECT_EQ(decisions({4, 4}), (std::vector<int>{0, 4, 8, 12}));
  EXPECT_EQ(decisions({4, 1}), (std::vector<int>{0, 1, 5, 9, 13}));
  EXPECT_EQ(decisions({1}), (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13}));
  // decisions(n) counts the steps below n that act.
  for (ActionSchedule s : {ActionSchedule{4}, ActionSchedule{4, 1}, ActionSchedule{3, 2}}) {
    for (int n : {1, 2, 5, 13, 14}) {
      int acting = 0;
      for (int k = 0; k < n; ++k)
        acting += s.acts_at(k) ? 1 : 0;
      EXPECT_EQ(s.decisions(n), acting) << s.repeat << " " << s.first_hold << " " << n;
    }
  }
}

TEST(HeldPolicy, ActsAtTheMultiplesOfItsActionRepeatAndHoldsInBetween) {
  Policy p = random_policy();  // action_repeat 4
  HeldPolicy held(p, testing::shipped_vehicle());
  Rng rng(8);
  ActuatorCommand decided{};
  for (std::int64_t step = 0; step < 12; ++step) {
    Measurement m = random_measurement(rng);
    m.step = step;
    const ActuatorCommand c = held.command(m);
    if (step % 4 == 0)
      decided = p.command(m);
    EXPECT_EQ(c.fe, decided.fe) << step;
    EXPECT_EQ(c.fs, decided.fs) << step;
    EXPECT_EQ(c.psi_rad, decided.psi_rad) << step;
  }
  // After a reset nothing is held: a source that starts mid-hold acts at once.
  held.reset();
  Measurement m = random_measurement(rng);
  m.step = 13;
  EXPECT_EQ(held.command(m).fe, p.command(m).fe);
  // Trained with a first hold of 1, it decides again at step 1, then at 5.
  p.first_hold = 1;
  HeldPolicy early(p, testing::shipped_vehicle());
  for (std::int64_t step = 0; step < 9; ++step) {
    m = random_measurement(rng);
    m.step = step;
    const ActuatorCommand c = early.command(m);
    if (step == 0 || step == 1 || step == 5)
      decided = p.command(m);
    EXPECT_EQ(c.fe, decided.fe) << step;
  }
}

// A policy trained with the engine's pulses flies its held fe through the
// pulse train, one decision per control step, from off at fe -1 to the
// minimum at 0: the held action's other commands are unchanged.
TEST(HeldPolicy, FliesItsFeBelowZeroAsTheEnginesPulsesWhenTrainedSo) {
  Policy p = random_policy();  // action_repeat 4
  p.engine_pulses = true;
  p.actor.layers().back().b[0] = -40.0f;  // tanh saturates: fe -1, the engine off
  const VehicleConfig v = testing::shipped_vehicle();
  HeldPolicy held(p, v);
  Rng rng(9);
  Measurement m = random_measurement(rng);
  for (std::int64_t step = 0; step < 8; ++step) {
    m.step = step;
    EXPECT_EQ(main_throttle(v, held.command(m).fe), 0.0) << step;
  }
  p.actor.layers().back().b[0] = -0.3f;  // fe in (-1, 0): pulses
  HeldPolicy pulsed(p, v);
  EnginePulseTrain engine(v);
  ActuatorCommand decided{};
  int on = 0;
  for (std::int64_t step = 0; step < 40; ++step) {
    m = random_measurement(rng);
    m.step = step;
    if (step % 4 == 0)
      decided = p.command(m);
    const ActuatorCommand c = pulsed.command(m);
    EXPECT_EQ(c.fe, engine.extended_command(decided.fe)) << step;
    EXPECT_EQ(c.fs, decided.fs) << step;
    on += main_throttle(v, c.fe) > 0.0 ? 1 : 0;
  }
  EXPECT_GT(on, 0);  // the train fires, and not at every step
  EXPECT_LT(on, 40);
}

// The checksum is over the content (the values as parsed), not the bytes: a
// file re-indented or with a number written another way (a trailing 0)
// reads as the same policy, bit for bit; a changed value is refused (below).
TEST(PolicyFile, TheChecksumCoversTheValuesNotTheLayout) {
  const auto dir = testing::temp_dir("policy-layout");
  Policy p = random_policy();
  save_policy(p, dir / "p.json");
  std::string text = read(dir / "p.json");
  std::string reindented;
  for (const char c : text) {
    reindented += c;
    if (c == '\n')
      reindented += "  ";
  }
  const auto at = reindented.find("\"biases\"");
  const auto digits_end = reindented.find_first_of(",]", reindented.find('.', at));
  reindented.insert(digits_end, "0");
  write(dir / "q.json", reindented);
  ASSERT_NE(reindented, text);
  Policy q = load_policy(dir / "q.json");
  expect_same_commands(p, q, 5, 20);
  std::filesystem::remove_all(dir);
}

TEST(PolicyFile, TruncatedCorruptedAndMismatchedFilesAreRefused) {
  const auto dir = testing::temp_dir("policy-bad");
  save_policy(random_policy(), dir / "good.json");
  const std::string good = read(dir / "good.json");

  write(dir / "truncated.json", good.substr(0, good.size() / 2));
  EXPECT_NE(refusal(dir / "truncated.json").find("truncated.json: not a usable policy: truncated"),
            std::string::npos);

  std::string corrupted = good;
  const auto at = corrupted.find("\"biases\"");
  corrupted[corrupted.find_first_of("123456789", at)] ^= 1;  // one digit changed
  write(dir / "corrupted.json", corrupted);
  EXPECT_NE(refusal(dir / "corrupted.json").find("checksum mismatch"), std::string::npos);

  save_policy(random_policy(7), dir / "mismatched.json");
  EXPECT_NE(refusal(dir / "mismatched.json").find("must map 8 state values to 3 actions"),
            std::string::npos);

  std::string versioned = good;
  versioned.replace(versioned.find("\"version\": 5"), 12, "\"version\": 9");
  write(dir / "versioned.json", versioned);
  EXPECT_NE(refusal(dir / "versioned.json").find("version 9"), std::string::npos);

  EXPECT_NE(refusal(dir / "missing.json").find("cannot open"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hydestoc
