// The PID fit: on a tiny ensemble Ceres lowers the cost, the written gains
// load unchanged, the residuals are finite even for gains that crash, and
// the thread count does not change them; bounds given in place of the
// defaults hold.

#include "tuning/pidfit/pid_fit.h"

#include <gtest/gtest.h>

#include <cmath>

#include "components/campaign/campaign.h"
#include "sim/base/input_error.h"

namespace hydestoc {
namespace {

RigSetup shipped_setup() {
  CampaignOptions o;
  o.out = "unused";
  return make_rig_setup(o);
}

PidFitOptions tiny_fit() {
  PidFitOptions o;
  o.ensemble = parse_ensemble("reference:2", "--ensemble");
  o.seed = 4;
  o.max_iterations = 2;
  return o;
}

TEST(PidFit, LowersTheCostAndWritesGainsThatLoad) {
  const RigSetup setup = shipped_setup();
  const PidFitResult r = fit_pid_gains(setup, tiny_fit());
  EXPECT_LT(r.final_cost, r.initial_cost);
  const PidGains back =
      parse_pid_gains(ConfigNode::load_string(pid_gains_yaml(r.gains, "test"), "fitted gains"));
  EXPECT_EQ(back.side.kp, r.gains.side.kp);
  EXPECT_EQ(back.nozzle.kd, r.gains.nozzle.kd);
  // The loaded gains give the fit's final cost again.
  double cost = 0.0;
  for (double v : pid_fit_residuals(setup, tiny_fit(), back))
    cost += 0.5 * v * v;
  EXPECT_DOUBLE_EQ(cost, r.final_cost);
}

TEST(PidFit, ResidualsAreFiniteForCrashingGainsAndTheSameForAnyJobs) {
  const RigSetup setup = shipped_setup();
  PidGains wild = setup.gains;
  wild.main.kp = -40.0;  // engine off: a free fall, a crash
  PidFitOptions one = tiny_fit(), two = tiny_fit();
  two.jobs = 2;
  const std::vector<double> a = pid_fit_residuals(setup, one, wild);
  for (double v : a)
    EXPECT_TRUE(std::isfinite(v));
  EXPECT_EQ(a, pid_fit_residuals(setup, two, wild));
  EXPECT_EQ(pid_fit_residuals(setup, one, setup.gains), pid_fit_residuals(setup, two, setup.gains));
}

TEST(PidFit, FliesTheSetupsGuidanceAndWeighsByItsScales) {
  // With HYDESTOC the PID flies only below h_switch: other states, other
  // residuals; without a DDPG source the residuals are PID's alone.
  const RigSetup pid = shipped_setup();
  CampaignOptions o;
  o.out = "unused";
  o.rule = "hydestoc";
  o.settings_files[kDdpgSource] = shipped_config_dir() / "policies" / "ddpg-reference.json";
  const RigSetup hydestoc = make_rig_setup(o);
  const std::vector<double> flown_pid = pid_fit_residuals(pid, tiny_fit(), pid.gains);
  EXPECT_NE(pid_fit_residuals(hydestoc, tiny_fit(), pid.gains), flown_pid);
  // Halving the miss scale doubles the miss residual (the third of each
  // episode's seven) and leaves the others.
  PidFitOptions halved = tiny_fit();
  set_residual_scale(halved.scales, "miss=0.05", "--scale");
  const std::vector<double> r = pid_fit_residuals(pid, halved, pid.gains);
  ASSERT_EQ(r.size(), flown_pid.size());
  for (std::size_t i = 0; i < r.size(); ++i)
    EXPECT_DOUBLE_EQ(r[i], i % 7 == 2 ? 2.0 * flown_pid[i] : flown_pid[i]) << i;
  EXPECT_THROW(set_residual_scale(halved.scales, "miss=-1", "--scale"), InputError);
  EXPECT_THROW(set_residual_scale(halved.scales, "speed=1", "--scale"), InputError);
}

TEST(PidFit, FitsWithinTheBoundsItIsGiven) {
  // The shipped gains' side x coupling (0.2) sits inside its default
  // bounds; bounds that leave it out refuse the start, by name.
  const RigSetup setup = shipped_setup();
  PidFitOptions o = tiny_fit();
  set_gain_bound(o, "side_thrusters.x_coupling=0.5:16", "--bound");
  try {
    fit_pid_gains(setup, o);
    FAIL() << "a start outside the given bounds was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("side_thrusters.x_coupling"), std::string::npos);
  }
  // Bounds tight around the start hold every fitted gain inside them.
  set_gain_bound(o, "side_thrusters.x_coupling=0.19:0.21", "--bound");
  set_gain_bound(o, "main_engine.kp=9.9:10.1", "--bound");
  const PidFitResult r = fit_pid_gains(setup, o);
  EXPECT_GT(r.gains.side.x_coupling, 0.19);
  EXPECT_LT(r.gains.side.x_coupling, 0.21);
  EXPECT_GT(r.gains.main.kp, 9.9);
  EXPECT_LT(r.gains.main.kp, 10.1);
  EXPECT_NE(r.gains.side.kd, setup.gains.side.kd);  // the other gains still move
  // A bound on the knee, which these starting gains lack, is refused.
  PidFitOptions knee = tiny_fit();
  set_gain_bound(knee, "main_engine.descent_knee=0.1:5", "--bound");
  EXPECT_THROW(fit_pid_gains(setup, knee), InputError);
  for (const char* bad : {"side_thrusters.x_coupling=2:1", "side_thrusters.x_coupling=0:",
                          "side.kp=0:1", "main_engine.kp=0:1x", "main_engine.kp"})
    EXPECT_THROW(set_gain_bound(o, bad, "--bound"), InputError) << bad;
}

TEST(PidFit, RefusesABadEnsemble) {
  EXPECT_THROW(parse_ensemble("reference", "--ensemble"), InputError);
  EXPECT_THROW(parse_ensemble("reference:0", "--ensemble"), InputError);
  EXPECT_THROW(parse_ensemble("reference:2,", "--ensemble"), InputError);
  PidFitOptions o = tiny_fit();
  o.ensemble = parse_ensemble("windy:2", "--ensemble");
  EXPECT_THROW(fit_pid_gains(shipped_setup(), o), InputError);
}

}  // namespace
}  // namespace hydestoc
