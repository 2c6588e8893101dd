// The reward-shaping function: the reference individual is exactly the
// original reward (docs/learning.md); forms and weights change what they should;
// bad individuals are refused.

#include "components/ddpg/reward_shaping.h"

#include <gtest/gtest.h>

#include <cmath>

#include "components/campaign/campaign.h"
#include "sim/base/input_error.h"
#include "sim/base/rng.h"

namespace hydestoc {
namespace {

RewardShaping shipped(const std::string& name) {
  return load_reward_shaping(shipped_config_dir() / "rsf" / (name + ".yaml"));
}

NormalisedState random_state(Rng& rng) {
  return NormalisedState{rng.uniform(-1, 1), rng.uniform(-1, 1),     rng.uniform(-1, 1),
                         rng.uniform(-1, 1), rng.uniform(-0.5, 0.5), rng.uniform(-1, 1)};
}

/// The original environment's potential, written out.
double reference_potential(const NormalisedState& s, bool l, bool r) {
  return -200.0 * std::sqrt(s.dx * s.dx + s.dy * s.dy) -
         100.0 * std::sqrt(s.vx * s.vx + s.vy * s.vy) - 1000.0 * std::abs(s.theta) -
         30.0 * std::abs(s.omega) + 20.0 * l + 20.0 * r - (s.vy > 0 ? 1.0 : 0.0);
}

TEST(RewardShaping, ReferenceIndividualIsTheOriginalReward) {
  const RewardShaping rsf = shipped("reference");
  Rng rng(1);
  for (int i = 0; i < 200; ++i) {
    const NormalisedState a = random_state(rng), b = random_state(rng);
    const bool l = i % 2 == 0, r = i % 3 == 0;
    EXPECT_NEAR(rsf.potential(a, l, r), reference_potential(a, l, r), 1e-9);
    const double p = rng.uniform(0.3, 0.6), side = rng.uniform(0.5, 1.0);
    const double expected =
        (reference_potential(b, r, l) - reference_potential(a, l, r) - 0.3 * p - 0.3 * side) / 10.0;
    EXPECT_NEAR(rsf.step_reward(rsf.potential(a, l, r), rsf.potential(b, r, l), p, side, 0.2),
                expected, 1e-9);  // the nozzle costs nothing in the original
  }
}

TEST(RewardShaping, FormsAndWeightsChangeTheirOwnTermOnly) {
  RewardShaping rsf = shipped("reference");
  const NormalisedState s{0.0, 0.0, 0.0, 0.0, 0.2, 0.0};
  EXPECT_NEAR(rsf.potential(s, false, false), -1000.0 * 0.2, 1e-12);
  rsf.forms[4] = TermForm::kSquare;
  EXPECT_NEAR(rsf.potential(s, false, false), -1000.0 * 0.04, 1e-12);
  rsf.weights[12] = 1.0;
  EXPECT_NEAR(rsf.step_reward(0.0, 0.0, 0.0, 0.0, 0.1), -100.0 * 0.1 / 10.0, 1e-12);
}

TEST(RewardShaping, AngleAndThrustSeesOnlyTheTilt) {
  const RewardShaping rsf = shipped("angle-and-thrust");
  const NormalisedState tilted{0.5, 0.3, -0.2, -0.4, 0.1, 0.7};
  EXPECT_NEAR(rsf.potential(tilted, true, true), -1000.0 * 0.1, 1e-12);
}

TEST(RewardShaping, TerminalRewardIsTheOriginalsUnlessTheBonusFollowsTheFitness) {
  RewardShaping rsf = shipped("reference");
  EXPECT_EQ(rsf.landing_bonus, LandingBonus::kFlat);
  EXPECT_EQ(rsf.terminal_reward(true, 2.0), 10.0);
  EXPECT_EQ(rsf.terminal_reward(false, 4.0), -10.0);
  rsf.landing_bonus = LandingBonus::kFitness;
  EXPECT_EQ(rsf.terminal_reward(true, 5.0), 10.0);
  EXPECT_EQ(rsf.terminal_reward(true, 3.0), 6.0);  // a landing that misses two terms
  EXPECT_EQ(rsf.terminal_reward(false, 4.0), -10.0);
}

TEST(RewardShaping, TouchdownImpactTakesBackTheLegsBraking) {
  RewardShaping rsf = shipped("reference");
  const NormalisedState falling{0.0, 0.0, 0.3, -0.4, 0.0, 0.0};
  EXPECT_EQ(rsf.touchdown_reward(falling), 0.0);  // the original's
  rsf.touchdown_impact = 1.0;
  // Exactly the potential's velocity credit for stopping from that speed.
  const NormalisedState stopped{0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  const double credit = rsf.step_reward(rsf.potential(falling, false, false),
                                        rsf.potential(stopped, false, false), 0.0, 0.0, 0.0);
  EXPECT_NEAR(rsf.touchdown_reward(falling), -credit, 1e-12);
  EXPECT_NEAR(rsf.touchdown_reward(falling), -100.0 * 0.5 / 10.0, 1e-12);
}

TEST(RewardShaping, LandingTermsIsTheReferenceWithBothLandingTerms) {
  const RewardShaping reference = shipped("reference");
  const RewardShaping terms = shipped("landing-terms");
  EXPECT_EQ(terms.weights, reference.weights);
  EXPECT_EQ(terms.forms, reference.forms);
  EXPECT_EQ(terms.landing_bonus, LandingBonus::kFitness);
  EXPECT_EQ(terms.touchdown_impact, 1.0);
}

TEST(RewardShaping, BadIndividualsAreRefused) {
  const std::string good =
      "name: t\nweights: {pos: 1, x: 1, y: 1, vel: 1, vx: 1, vy: 1, theta: 1, omega: 1, "
      "leg_left: 1, leg_right: 1, main_engine: 1, side_engines: 1, nozzle: 0}\n"
      "forms: {x: square, y: square, vx: square, vy: square, theta: abs, omega: abs}\n";
  EXPECT_NO_THROW(parse_reward_shaping(ConfigNode::load_string(good, "t.yaml")));
  const RewardShaping shaped = parse_reward_shaping(
      ConfigNode::load_string(good + "landing_bonus: fitness\ntouchdown_impact: 0.5\n", "t.yaml"));
  EXPECT_EQ(shaped.landing_bonus, LandingBonus::kFitness);
  EXPECT_EQ(shaped.touchdown_impact, 0.5);
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"theta: 1,", "theta: -1,"},
           {"theta: abs", "theta: cube"},
           {"nozzle: 0", "nozzle: .nan"},
           {"omega: 1, ", ""},
           {"name: t", "name: t\nextra: 1"},
           {"name: t", "name: t\nlanding_bonus: x"},
           {"name: t", "name: t\ntouchdown_impact: -1"},
           {"name: t", "name: \"t,u\""}}) {
    std::string bad = good;
    bad.replace(bad.find(from), from.size(), to);
    EXPECT_THROW(parse_reward_shaping(ConfigNode::load_string(bad, "t.yaml")), InputError) << to;
  }
}

}  // namespace
}  // namespace hydestoc
