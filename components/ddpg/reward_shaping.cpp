#include "components/ddpg/reward_shaping.h"

#include <cmath>

namespace hydestoc {
namespace {

double form(TermForm f, double z) {
  return f == TermForm::kSquare ? z * z : std::abs(z);
}

}  // namespace

double RewardShaping::potential(const NormalisedState& s, bool leg_left, bool leg_right) const {
  const auto& w = weights;
  const auto& f = forms;
  return -200.0 * w[0] * std::sqrt(w[1] * form(f[0], s.dx) + w[2] * form(f[1], s.dy)) -
         100.0 * w[3] * std::sqrt(w[4] * form(f[2], s.vx) + w[5] * form(f[3], s.vy)) -
         1000.0 * w[6] * form(f[4], s.theta) - 30.0 * w[7] * form(f[5], s.omega) +
         20.0 * w[8] * (leg_left ? 1.0 : 0.0) + 20.0 * w[9] * (leg_right ? 1.0 : 0.0) -
         (s.vy > 0.0 ? 1.0 : 0.0);
}

double RewardShaping::step_reward(double before, double after, double throttle, double side_power,
                                  double nozzle_rad) const {
  return (after - before - 0.3 * weights[10] * throttle - 0.3 * weights[11] * side_power -
          100.0 * weights[12] * std::abs(nozzle_rad)) /
         10.0;
}

double RewardShaping::terminal_reward(bool landed, double fitness) const {
  if (!landed)
    return -10.0;
  return landing_bonus == LandingBonus::kFlat ? 10.0 : 2.0 * fitness;
}

double RewardShaping::touchdown_reward(const NormalisedState& s) const {
  return -100.0 * touchdown_impact * std::sqrt(s.vx * s.vx + s.vy * s.vy) / 10.0;
}

std::string_view landing_bonus_name(LandingBonus b) {
  return b == LandingBonus::kFlat ? "flat" : "fitness";
}

RewardShaping parse_reward_shaping(const ConfigNode& root) {
  RewardShaping r;
  r.name = root.name("name");
  const ConfigNode weights = root.child("weights");
  for (std::size_t i = 0; i < r.weights.size(); ++i) {
    r.weights[i] = weights.number(RewardShaping::kWeightNames[i], 0.0, 1e4);
  }
  const ConfigNode forms = root.child("forms");
  for (std::size_t i = 0; i < r.forms.size(); ++i) {
    r.forms[i] = forms.choice(RewardShaping::kFormNames[i], {"square", "abs"}) == "square"
                     ? TermForm::kSquare
                     : TermForm::kAbs;
  }
  if (root.has("landing_bonus") && root.choice("landing_bonus", {"flat", "fitness"}) == "fitness")
    r.landing_bonus = LandingBonus::kFitness;
  if (root.has("touchdown_impact"))
    r.touchdown_impact = root.number("touchdown_impact", 0.0, 100.0);
  root.check_no_unknown_keys();
  return r;
}

RewardShaping load_reward_shaping(const std::filesystem::path& file) {
  return parse_reward_shaping(ConfigNode::load_file(file));
}

}  // namespace hydestoc
