// The arbiter's decision logic, exhaustively over modes, altitudes and the
// state of each source, plus clamping, TVC and the latch.

#include "components/arbiter/arbiter.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim/base/input_error.h"
#include "sim/feet_altitude.h"
#include "tests/test_support.h"

namespace hydestoc {
namespace {

enum class SourceState { kAbsent, kFinite, kNaN };

Measurement at_feet_height(const VehicleConfig& v, double h) {
  Measurement m;
  m.y_m = h - v.leg_foot_m[1];
  return m;
}

void put(GuidanceCommands& commands, const std::string& name, SourceState state, double fe) {
  if (state == SourceState::kAbsent)
    return;
  commands[name] = ActuatorCommand{
      state == SourceState::kNaN ? std::numeric_limits<double>::quiet_NaN() : fe, 0.0, 0.0};
}

TEST(Arbiter, AStepFlownWithoutItsLateCommandsHoldsTheLastCommandWhereNoneIsUsable) {
  const VehicleConfig v = testing::shipped_vehicle();
  Arbiter arbiter(ArbiterSettings{parse_rule("hydestoc", "test"), 8.0, true, false}, v);
  EXPECT_FALSE(arbiter.select_or_hold(at_feet_height(v, 12.0), {}).command)
      << "nothing flown yet: a rig fault, as select() says";
  GuidanceCommands both;
  put(both, kPidSource, SourceState::kFinite, 0.25);
  put(both, kDdpgSource, SourceState::kFinite, 0.75);
  const Selection flown = arbiter.select_or_hold(at_feet_height(v, 12.0), both);
  EXPECT_EQ(flown.source, kDdpgSource);
  EXPECT_EQ(arbiter.fallbacks(), 0);
  // DDPG late: PID flies, as select() falls back.
  GuidanceCommands pid_only;
  put(pid_only, kPidSource, SourceState::kFinite, 0.25);
  const Selection fallback = arbiter.select_or_hold(at_feet_height(v, 12.0), pid_only);
  EXPECT_EQ(fallback.source, kPidSource);
  EXPECT_EQ(arbiter.fallbacks(), 1);
  // Both late: the last command again, counted.
  const Selection held = arbiter.select_or_hold(at_feet_height(v, 12.0), {});
  ASSERT_TRUE(held.command);
  EXPECT_EQ(held.command->fe, fallback.command->fe);
  EXPECT_EQ(held.source, kPidSource);
  EXPECT_TRUE(held.fell_back);
  EXPECT_EQ(arbiter.fallbacks(), 2);
  EXPECT_FALSE(arbiter.select(at_feet_height(v, 12.0), {}).command)
      << "select() itself never holds";
  GuidanceCommands steering;
  steering[kPidSource] = ActuatorCommand{0.5, 0.0, 0.05};
  EXPECT_EQ(arbiter.select_or_hold(at_feet_height(v, 12.0), steering).command->psi_rad, 0.05);
  ArbiterChange tvc_off;
  tvc_off.tvc = false;
  arbiter.apply(tvc_off);
  EXPECT_EQ(arbiter.select_or_hold(at_feet_height(v, 12.0), {}).command->psi_rad, 0.0)
      << "TVC turned off holds the nozzle at zero in a held step too";
  arbiter.reset();
  EXPECT_FALSE(arbiter.select_or_hold(at_feet_height(v, 12.0), {}).command)
      << "a new episode holds nothing of the last";
}

TEST(Arbiter, SelectsFallsBackOrFaultsForEveryModeAltitudeAndSourceState) {
  const VehicleConfig v = testing::shipped_vehicle();
  const std::array<SourceState, 3> states{SourceState::kAbsent, SourceState::kFinite,
                                          SourceState::kNaN};
  for (const char* mode : {"pid", "ddpg", "hydestoc"}) {
    for (double h : {2.0, 8.0, 12.0}) {
      for (SourceState pid : states) {
        for (SourceState ddpg : states) {
          Arbiter arbiter(ArbiterSettings{parse_rule(mode, "test"), 8.0, true, false}, v);
          GuidanceCommands commands;
          put(commands, kPidSource, pid, 0.25);
          put(commands, kDdpgSource, ddpg, 0.75);
          const Selection s = arbiter.select(at_feet_height(v, h), commands);

          const bool wants_ddpg =
              mode == std::string("ddpg") || (mode == std::string("hydestoc") && h > 8.0);
          const SourceState wanted = wants_ddpg ? ddpg : pid;
          const SourceState other = wants_ddpg ? pid : ddpg;
          const std::string trace = fmt::format("mode {} h {} pid {} ddpg {}", mode, h,
                                                static_cast<int>(pid), static_cast<int>(ddpg));
          if (wanted == SourceState::kFinite) {
            EXPECT_EQ(s.source, wants_ddpg ? kDdpgSource : kPidSource) << trace;
            EXPECT_FALSE(s.fell_back) << trace;
            EXPECT_EQ(arbiter.fallbacks(), 0) << trace;
          } else if (other == SourceState::kFinite) {
            EXPECT_EQ(s.source, wants_ddpg ? kPidSource : kDdpgSource) << trace;
            EXPECT_TRUE(s.fell_back) << trace;
            EXPECT_EQ(arbiter.fallbacks(), 1) << trace;
          } else {
            EXPECT_FALSE(s.command.has_value()) << trace;
            continue;
          }
          ASSERT_TRUE(s.command.has_value()) << trace;
          EXPECT_EQ(s.command->fe, s.source == kPidSource ? 0.25 : 0.75) << trace;
        }
      }
    }
  }
}

TEST(Arbiter, ClampsEveryCommandAndHoldsTheNozzleWithTvcOff) {
  const VehicleConfig v = testing::shipped_vehicle();
  Arbiter arbiter(ArbiterSettings{GuidanceRule{}, 8.0, true, false}, v);
  GuidanceCommands commands{{kPidSource, ActuatorCommand{3.0, -7.0, 2.0}}};
  Selection s = arbiter.select(at_feet_height(v, 5.0), commands);
  EXPECT_EQ(s.command->fe, 1.0);
  EXPECT_EQ(s.command->fs, -1.0);
  EXPECT_DOUBLE_EQ(s.command->psi_rad, v.nozzle_max_angle_rad);
  commands[kPidSource] = ActuatorCommand{-1.0, 0.3, -2.0};
  s = arbiter.select(at_feet_height(v, 5.0), commands);
  EXPECT_EQ(s.command->fe, 0.0);
  EXPECT_DOUBLE_EQ(s.command->psi_rad, -v.nozzle_max_angle_rad);
  arbiter.apply(parse_change("tvc=off", "test"));
  s = arbiter.select(at_feet_height(v, 5.0), commands);
  EXPECT_EQ(s.command->psi_rad, 0.0);
}

TEST(Arbiter, HydestocRetestsEveryStepUnlessLatched) {
  const VehicleConfig v = testing::shipped_vehicle();
  const GuidanceCommands both{{kPidSource, ActuatorCommand{0.1, 0, 0}},
                              {kDdpgSource, ActuatorCommand{0.2, 0, 0}}};
  for (bool latch : {false, true}) {
    Arbiter arbiter(ArbiterSettings{parse_rule("hydestoc", "test"), 8.0, true, latch}, v);
    EXPECT_EQ(arbiter.select(at_feet_height(v, 9.0), both).source, kDdpgSource);
    EXPECT_EQ(arbiter.select(at_feet_height(v, 8.0), both).source, kPidSource);  // at h_switch: PID
    EXPECT_EQ(arbiter.select(at_feet_height(v, 9.0), both).source,
              latch ? kPidSource : kDdpgSource);
    arbiter.reset();
    EXPECT_EQ(arbiter.select(at_feet_height(v, 9.0), both).source, kDdpgSource);
  }
}

TEST(Arbiter, BumplessHandoverBlendsFromTheOldSourceOverItsSteps) {
  const VehicleConfig v = testing::shipped_vehicle();
  GuidanceCommands both{{kPidSource, ActuatorCommand{1.0, 0.2, 0.0}},
                        {kDdpgSource, ActuatorCommand{0.6, -0.2, 0.0}}};
  Arbiter arbiter(ArbiterSettings{parse_rule("hydestoc", "test"), 8.0, true, false, 4}, v);
  EXPECT_DOUBLE_EQ(arbiter.select(at_feet_height(v, 9.0), both).command->fe, 0.6);  // DDPG
  // Below h_switch PID takes over: a quarter of the way each step.
  for (const double fe : {0.7, 0.8, 0.9, 1.0, 1.0}) {
    const Selection s = arbiter.select(at_feet_height(v, 7.0), both);
    EXPECT_EQ(s.source, kPidSource);
    EXPECT_NEAR(s.command->fe, fe, 1e-12);
  }
  // Without a blend the handover jumps (the study's).
  Arbiter jump(ArbiterSettings{parse_rule("hydestoc", "test"), 8.0, true, false, 0}, v);
  jump.select(at_feet_height(v, 9.0), both);
  EXPECT_DOUBLE_EQ(jump.select(at_feet_height(v, 7.0), both).command->fe, 1.0);
  // A lost old source is not blended from.
  arbiter.reset();
  arbiter.select(at_feet_height(v, 9.0), both);
  GuidanceCommands pid_only{{kPidSource, both.at(kPidSource)}};
  EXPECT_DOUBLE_EQ(arbiter.select(at_feet_height(v, 7.0), pid_only).command->fe, 1.0);
}

TEST(Arbiter, AltitudeIsTheLowerFootFromTheMeasurement) {
  const VehicleConfig v = testing::shipped_vehicle();
  Measurement m = at_feet_height(v, 8.0);
  EXPECT_NEAR(feet_altitude_m(m, v.leg_foot_m), 8.0, 1e-12);
  m.theta_rad = 0.2;  // tilting lowers one foot
  EXPECT_LT(feet_altitude_m(m, v.leg_foot_m), 8.0);
}

TEST(Arbiter, LiveChangesParseAndApplyAndBadOnesAreRefused) {
  const VehicleConfig v = testing::shipped_vehicle();
  Arbiter arbiter(ArbiterSettings{}, v);
  arbiter.apply(parse_change("rule=hydestoc+h_switch_m=5+tvc=off", "test"));
  EXPECT_EQ(rule_name(arbiter.settings().rule), "hydestoc");
  EXPECT_EQ(arbiter.settings().h_switch_m, 5.0);
  EXPECT_FALSE(arbiter.settings().tvc);
  arbiter.reset();
  EXPECT_EQ(rule_name(arbiter.settings().rule), "pid");
  arbiter.apply(parse_change("rule=ddpg/mpc", "test"));
  EXPECT_EQ(arbiter.settings().rule, (GuidanceRule{kDdpgSource, "mpc"}));
  for (const char* bad :
       {"rule=LQR", "rule=l q", "rule=a-source-name-longer-than-24",
        "rule=abcdefghijklmnop/qrstuvwxyz123456", "rule=pid/pid", "rule=ddpg/", "rule=/pid",
        "rule=a/b/c", "h_switch_m=-1", "h_switch_m=abc", "tvc=maybe", "gain=3", ""}) {
    EXPECT_THROW(parse_change(bad, "test"), InputError) << bad;
  }
}

TEST(GuidanceRule, NamesReadBackAndTheStudysHybridIsDdpgOverPid) {
  for (const char* name : {"pid", "ddpg", "mpc", "hydestoc", "ddpg/mpc", "mpc/pid", "pid/ddpg"})
    EXPECT_EQ(rule_name(parse_rule(name, "test")), name);
  EXPECT_EQ(parse_rule("hydestoc", "test"), parse_rule("ddpg/pid", "test"));
  EXPECT_EQ(rule_sources(parse_rule("ddpg/mpc", "test")),
            (std::vector<std::string>{kDdpgSource, "mpc"}));
}

TEST(Arbiter, AnUpperOverLowerRuleOfAnySourcesSwitchesAndFallsBackToItsOtherThenPid) {
  const VehicleConfig v = testing::shipped_vehicle();
  Arbiter arbiter(ArbiterSettings{parse_rule("ddpg/mpc", "test"), 8.0, true, false}, v);
  const GuidanceCommands all{{kPidSource, ActuatorCommand{0.1, 0, 0}},
                             {kDdpgSource, ActuatorCommand{0.2, 0, 0}},
                             {"mpc", ActuatorCommand{0.3, 0, 0}}};
  EXPECT_EQ(arbiter.select(at_feet_height(v, 9.0), all).source, kDdpgSource);
  EXPECT_EQ(arbiter.select(at_feet_height(v, 7.0), all).source, "mpc");
  GuidanceCommands no_mpc = all;
  no_mpc.erase("mpc");
  Selection s = arbiter.select(at_feet_height(v, 7.0), no_mpc);
  EXPECT_EQ(s.source, kDdpgSource);  // the rule's other source first
  EXPECT_TRUE(s.fell_back);
  const GuidanceCommands pid_only{{kPidSource, all.at(kPidSource)}};
  s = arbiter.select(at_feet_height(v, 7.0), pid_only);
  EXPECT_EQ(s.source, kPidSource);  // then pid
  EXPECT_EQ(arbiter.fallbacks(), 2);
}

}  // namespace
}  // namespace hydestoc
