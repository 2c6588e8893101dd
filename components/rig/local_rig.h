#pragma once

// The local rig: every component's logic driven in-process, in the lockstep
// order of the lockstep (docs/architecture.md). For step k:
//   1. scheduled live changes for step k reach the arbiter;
//   2. wind turns VehicleState_k into WindForce_k; the sensor turns it into
//      Measurement_k;
//   3. every guidance source (components/guidance/guidance_source.h: the PID, and each other
//      source the campaign has) turns Measurement_k into its command,
//      every step, selected or not, so that a hand-over is bumpless;
//   4. the arbiter selects ActuatorCommand_k;
//   5. dynamics integrates it with WindForce_k to VehicleState_{k+1}.
// This is the reference the DDS rig must match bit for bit; the offline
// tools use it too.

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "components/arbiter/arbiter.h"
#include "components/dynamics/dynamics.h"
#include "components/guidance/guidance_source.h"
#include "components/pid/pid.h"
#include "components/sensor/sensor.h"
#include "components/wind/wind.h"
#include "sim/scenario.h"
#include "sim/vehicle_config.h"

namespace hydestoc {

/// A live change at a step of every episode (--switch-at STEP:CHANGE).
struct ScheduledChange {
  std::int64_t step = 0;
  ArbiterChange change;
};

/// Parses "STEP:CHANGE" (parse_change() for CHANGE); refused naming `what`.
ScheduledChange parse_scheduled_change(const std::string& text, const std::string& what);
/// Appends "STEP:CHANGE" to `changes` ("STEP:CHANGE;...": an episode's, a
/// row's). Beside its parser, since the local rig records its own changes.
void add_change(std::string& changes, std::int64_t step, const std::string& change);

/// Guidance commands to fly without, as a campaign under the overrun policy
/// hold flew without them (its drops.csv): by episode index, then step, the
/// sources. A dropped command is as one never sent: the arbiter falls back.
using DroppedCommands = std::map<std::uint64_t, std::map<std::int64_t, std::vector<std::string>>>;

/// What a source was made from, for the record (campaign.json).
struct SourceSettingsRecord {
  std::string file;  ///< as given, or the shipped file's name
  bool shipped = false;
  std::uint64_t digest = 0;  ///< FNV-1a 64 of the bytes loaded
};

struct RigSetup {
  VehicleConfig vehicle;
  ScenarioFile scenarios;
  PidGains gains;
  ArbiterSettings arbiter;
  std::string scenario_set;
  std::optional<std::string> wind;  ///< replaces the set's wind
  std::vector<ScheduledChange> schedule;
  /// Commands held from the start to the end instead of guidance (the
  /// study's open-loop validation); the arbiter is bypassed.
  std::optional<ActuatorCommand> open_loop;
  /// The guidance sources besides the PID, by name (guidance_source.h), and
  /// the settings file each was made from.
  std::map<std::string, SourceMaker> sources;
  std::map<std::string, SourceSettingsRecord> source_settings;
  DroppedCommands drops;
};

/// One step as the rig saw it, for trajectory files.
/// The sources `setup` has, by name: pid always, and one of each maker.
std::map<std::string, GuidanceSource> make_guidance_sources(const RigSetup& setup);

struct StepRecord {
  const VehicleState& state;
  const Measurement& measurement;
  const WindForce& wind;
  const ActuatorCommand& command;  ///< what the actuators fly
  double fs_commanded;             ///< the side command before modulation
  const std::string& source;
};
using StepObserver = std::function<void(const StepRecord&)>;

struct EpisodeRecord {
  Scenario scenario;
  EpisodeResult result;
  std::int64_t fallbacks = 0;
  VehicleState final_state;
  /// What flew it: the arbiter's settings at step 0 (scheduled changes
  /// there included) and the later changes, "STEP:CHANGE;...".
  ArbiterSettings flown;
  std::string changes;
};

/// Move-only (it owns the Simbody model through Dynamics). An episode runs
/// whole (run_episode) or a step at a time (begin_episode, then step until
/// done) for a caller that is itself a guidance source: a trainer's agent, a
/// Python controller. Both are the same lockstep, so the same bits.
class LocalRig {
 public:
  /// Refuses (InputError) an unknown scenario set or wind.
  explicit LocalRig(const RigSetup& setup);

  /// Runs episode `index` of the campaign seeded `base_seed`; the result
  /// depends only on the setup and these two numbers.
  EpisodeRecord run_episode(std::uint64_t base_seed, std::uint64_t index,
                            const StepObserver& observer = nullptr);

  /// Begins episode `index` of `base_seed`; returns Measurement_0.
  const Measurement& begin_episode(std::uint64_t base_seed, std::uint64_t index);
  /// Steps k to k+1: `external` holds the commands of sources this rig does
  /// not have itself (e.g. "ddpg" without a policy; a name the rig has is
  /// replaced). Returns Measurement_{k+1}; meaningless once done().
  const Measurement& step(const GuidanceCommands& external = {},
                          const StepObserver& observer = nullptr);
  bool done() const { return dynamics_.done(); }
  /// The true state (VehicleState_k before a step, k+1 after).
  const VehicleState& state() const { return state_; }
  /// The episode so far; its result is final once done().
  EpisodeRecord record() const;

  const RigSetup& setup() const { return setup_; }
  /// The name of the wind the episodes use.
  const std::string& wind_name() const { return wind_spec_.name; }

 private:
  /// Step k's scheduled changes, wind and measurement.
  void sense();

  RigSetup setup_;
  WindSpec wind_spec_;
  Dynamics dynamics_;
  Sensor sensor_;
  Wind wind_;
  std::map<std::string, GuidanceSource> sources_;
  Arbiter arbiter_;
  // The episode in progress.
  const std::map<std::int64_t, std::vector<std::string>>* drops_ = nullptr;  ///< its drops
  EpisodeRecord record_;
  VehicleState state_;
  WindForce wind_force_;
  Measurement measurement_;
  GuidanceCommands commands_;
};

}  // namespace hydestoc
