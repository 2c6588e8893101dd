// A steady step of the rig's members allocates nothing and, with memory
// locked, takes no page fault: the step functions the DDS nodes run (the
// sensor, the wind, the guidance sources, the arbiter, the dynamics and the
// bus's conversions and step cache) flown in the nodes' order over reference
// episodes, each call counted on its own (allocation_counter.h; the minor
// faults from getrusage). The first episode warms up; the counts are those
// of the episodes after it. The MPC and Simbody still allocate: their counts
// per step are recorded (the test's properties) and held below a bound.
// docs/real-time.md, "Allocations and page faults".

#include <gtest/gtest.h>
#include <spdlog/spdlog.h>
#include <sys/resource.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "components/arbiter/arbiter.h"
#include "components/bus/convert.h"
#include "components/bus/real_time.h"
#include "components/bus/step_cache.h"
#include "components/ddpg/ddpg_source.h"
#include "components/dynamics/dynamics.h"
#include "components/guidance/guidance_rule.h"
#include "components/mpc/mpc_source.h"
#include "components/pid/pid_source.h"
#include "components/sensor/sensor.h"
#include "components/wind/wind.h"
#include "sim/base/config_dir.h"
#include "sim/base/input_error.h"
#include "tests/realtime/allocation_counter.h"
#include "tests/test_support.h"

namespace hydestoc {
namespace {

using testing::AllocationCount;

constexpr std::int64_t kSteadySteps = 200;
constexpr std::uint64_t kSeed = 11;

/// What a step's work is counted as: one member's law, or the bus's share
/// of every member's step (the conversions to and from the wire).
enum Part { kBus, kSensor, kWind, kPid, kDdpg, kMpc, kArbiter, kDynamics, kParts };
constexpr std::array<const char*, kParts> kPartNames{"bus",  "sensor", "wind",    "pid",
                                                     "ddpg", "mpc",    "arbiter", "dynamics"};

struct Usage {
  std::int64_t allocations = 0;
  std::int64_t minor_faults = 0;
};

std::int64_t minor_faults() {
  rusage u{};
  getrusage(RUSAGE_THREAD, &u);
  return u.ru_minflt;
}

/// Counts what each call makes, by part, while on.
class Meter {
 public:
  template <typename Work>
  void operator()(Part part, Work&& work) {
    if (!on) {
      work();
      return;
    }
    const std::int64_t faults = minor_faults();
    AllocationCount count;
    work();
    count.stop();
    usage[part].allocations += count.allocations();
    usage[part].minor_faults += minor_faults() - faults;
  }

  bool on = false;
  std::array<Usage, kParts> usage{};
};

struct Flight {
  std::array<Usage, kParts> usage;
  std::int64_t steps = 0;  ///< counted
  bool wire_usable = true;
};

struct Source {
  Part part;
  std::string name;
  GuidanceSource law;
};

/// Flies `rule`'s sources over reference episodes: the first warms up,
/// those after it are counted until at least kSteadySteps steps.
Flight fly(const std::string& rule) {
  const VehicleConfig vehicle = testing::shipped_vehicle();
  const ScenarioFile scenarios = testing::shipped_scenarios();
  const std::filesystem::path config = shipped_config_dir();
  std::vector<Source> sources;
  sources.push_back(
      {kPid, kPidSource, pid_source(load_pid_gains(config / "pid_gains_hydestoc.yaml"), vehicle)});
  if (rule == "mpc") {
    sources.push_back({kMpc, "mpc", mpc_source_kind().load(config / "mpc.yaml", vehicle)()});
  } else {
    sources.push_back(
        {kDdpg, kDdpgSource,
         ddpg_source_kind().load(config / "policies" / "ddpg-reference.json", vehicle)()});
  }
  Dynamics dynamics(vehicle, scenarios.rules);
  Sensor sensor;
  Wind wind;
  Arbiter arbiter(ArbiterSettings{parse_rule(rule, "the test's rule"), 8.0, true, false, 4,
                                  SideModulation::kSigmaDelta},
                  vehicle);
  // The arbiter node's map of the step's commands, its keys made once; a
  // source without a command sends none, which the arbiter cannot use.
  GuidanceCommands commands;
  constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  for (const Source& s : sources)
    commands[s.name] = ActuatorCommand{kNone, kNone, kNone};

  Meter meter;
  Flight flight;
  for (std::uint32_t episode = 0; !meter.on || flight.steps < kSteadySteps; ++episode) {
    meter.on = episode > 0;
    const Scenario plan = plan_episode(scenarios, "reference", "", vehicle, kSeed, episode);
    VehicleState state = dynamics.reset(plan);
    sensor.reset(plan);
    wind.reset(plan);
    for (Source& s : sources)
      s.law.reset();
    arbiter.reset();
    hydestoc_msg_Tick tick{};
    tick.rig = 1;
    tick.campaign = 1;
    tick.episode = episode;
    while (!dynamics.done()) {
      tick.step = state.step;
      // The dynamics' state over the wire to the sensor and the wind.
      VehicleState heard_state;
      meter(kBus, [&] {
        hydestoc_msg_VehicleState m = bus::to_msg(state);
        bus::stamp_episode(m, tick);
        flight.wire_usable = flight.wire_usable && bus::usable(m);
        heard_state = bus::from_msg(m);
      });
      Measurement measured;
      WindForce blowing;
      meter(kSensor, [&] { measured = sensor.measure(heard_state); });
      meter(kWind, [&] { blowing = wind.force(heard_state); });
      Measurement heard;
      WindForce heard_wind;
      meter(kBus, [&] {
        hydestoc_msg_Measurement m = bus::to_msg(measured);
        bus::stamp_step(m, tick);
        hydestoc_msg_WindForce w = bus::to_msg(blowing);
        bus::stamp_step(w, tick);
        flight.wire_usable = flight.wire_usable && bus::usable(m) && bus::usable(w);
        heard = bus::from_msg(m);
        heard_wind = WindForce{w.fx_n, w.fy_n};
      });
      for (Source& s : sources) {
        std::optional<ActuatorCommand> c;
        meter(s.part, [&] { c = s.law.command(heard); });
        meter(kBus, [&] {
          hydestoc_msg_GuidanceCommand m{};
          bus::stamp_step(m, tick);
          bus::copy_text(m.source, s.name);
          bus::copy_text(m.member, s.name);
          bus::put_command(m, c);
          commands.find(s.name)->second =
              m.valid ? bus::command_of(m) : ActuatorCommand{kNone, kNone, kNone};
        });
      }
      Selection selected;
      meter(kArbiter, [&] { selected = arbiter.select(heard, commands); });
      ActuatorCommand flown;
      meter(kBus, [&] {
        hydestoc_msg_ActuatorCommand m{};
        bus::stamp_step(m, tick);
        bus::copy_text(m.source, selected.source);
        bus::put_command(m, selected.command);
        flown = ActuatorCommand{m.fe, m.fs, m.psi_rad};
      });
      if (!selected.command) {
        dynamics.abort_as_rig_fault("no usable guidance command");
        break;
      }
      meter(kDynamics, [&] { state = dynamics.step(flown, heard_wind); });
      flight.steps += meter.on ? 1 : 0;
    }
  }
  flight.usage = meter.usage;
  return flight;
}

/// Stands in for a Reader: the samples of one step, from one sender.
template <typename T>
struct OneStepReader {
  std::vector<bus::Taken<T>> taken = std::vector<bus::Taken<T>>(1);
  bus::ParticipantKey sender{1, 2, 3};
  const std::vector<bus::Taken<T>>& take_all() const { return taken; }
  std::optional<bus::ParticipantKey> writer_participant(dds_instance_handle_t) const {
    return sender;
  }
};

/// A sensor node's cache of states over episodes of `steps` each (after
/// one of `warm_up_steps`): each episode's start prunes, each step takes
/// its sample and finds it. Counts the steady episodes' work.
Usage step_cache_cycle(int warm_up_steps, const std::vector<int>& steps, std::int64_t& found) {
  bus::StepCache<hydestoc_msg_VehicleState> cache;
  OneStepReader<hydestoc_msg_VehicleState> reader;
  reader.taken[0].valid = true;
  Usage usage;
  found = 0;
  auto episode = [&](std::uint32_t e, int n, bool counted) {
    const std::int64_t faults = minor_faults();
    AllocationCount count;
    cache.start_episode(1, e);
    for (std::int64_t k = 0; k < n; ++k) {
      hydestoc_msg_VehicleState& m = reader.taken[0].sample;
      m = bus::to_msg(VehicleState{});
      m.rig = 1;
      m.campaign = 1;
      m.episode = e;
      m.step = k;
      cache.take_from(reader, 1, bus::step_key<hydestoc_msg_VehicleState>,
                      [](const auto& s) { return bus::usable(s); });
      const bool there = cache.find(bus::StepKey{1, e, k}, reader.sender) != nullptr;
      found += counted && there ? 1 : 0;
    }
    count.stop();
    if (counted) {
      usage.allocations += count.allocations();
      usage.minor_faults += minor_faults() - faults;
    }
  };
  episode(0, warm_up_steps, false);
  for (std::size_t i = 0; i < steps.size(); ++i)
    episode(static_cast<std::uint32_t>(i + 1), steps[i], true);
  return usage;
}

// A reference episode is 300 to 350 steps: the warm-up one is the longest,
// so the cache's pool holds what any later episode needs.
const std::vector<int> kCacheEpisodes{300, 320, 350};
constexpr int kCacheWarmUp = 350;

/// Expects `what` of each of `parts` to be zero over `flight`.
void expect_none(const Flight& flight, std::initializer_list<Part> parts,
                 std::int64_t Usage::*what) {
  for (Part p : parts) {
    EXPECT_EQ(flight.usage[p].*what, 0)
        << kPartNames[p] << " over " << flight.steps << " steady steps";
  }
}

TEST(SteadyStep, SensorWindPidDdpgArbiterAndConversionsAllocateNothing) {
  const Flight flight = fly("hydestoc");
  ASSERT_GE(flight.steps, kSteadySteps);
  EXPECT_TRUE(flight.wire_usable);
  expect_none(flight, {kSensor, kWind, kPid, kDdpg, kArbiter, kBus}, &Usage::allocations);
}

TEST(SteadyStep, StepCacheTakeFindAndEpisodeStartAllocateNothing) {
  std::int64_t found = 0;
  const Usage usage = step_cache_cycle(kCacheWarmUp, kCacheEpisodes, found);
  EXPECT_EQ(found, 300 + 320 + 350);
  EXPECT_EQ(usage.allocations, 0);
  // Not vacuous: an episode longer than any before it takes new entries.
  EXPECT_GT(step_cache_cycle(100, {300}, found).allocations, 0);
}

constexpr double kMpcBound = 3000.0;      // measured: 1474.4 (308 steps)
constexpr double kDynamicsBound = 240.0;  // measured: 117.2

TEST(SteadyStep, MpcAndSimbodyAllocationsPerStepStayWithinTheirMeasuredBound) {
  // Their steady steps still allocate (a Ceres problem and its solve each
  // step; inside Simbody's integrator): counted, recorded and bounded at
  // about twice what was measured (docs/real-time.md), so that a change
  // that makes either allocate much more fails here.
  const Flight flight = fly("mpc");
  ASSERT_GE(flight.steps, kSteadySteps);
  const double steps = static_cast<double>(flight.steps);
  const double mpc = static_cast<double>(flight.usage[kMpc].allocations) / steps;
  const double dynamics = static_cast<double>(flight.usage[kDynamics].allocations) / steps;
  RecordProperty("steady_steps", std::to_string(flight.steps));
  RecordProperty("mpc_allocations_per_step", std::to_string(mpc));
  RecordProperty("dynamics_allocations_per_step", std::to_string(dynamics));
  spdlog::info("over {} steady steps: mpc {:.1f} allocations a step, dynamics (Simbody) {:.1f}",
               flight.steps, mpc, dynamics);
  EXPECT_LE(mpc, kMpcBound);
  EXPECT_LE(dynamics, kDynamicsBound);
  expect_none(flight, {kSensor, kWind, kPid, kArbiter, kBus}, &Usage::allocations);
}

TEST(SteadyStep, TakesNoMinorPageFaultAfterMemoryIsLocked) {
  try {
    bus::lock_memory();
  } catch (const InputError& refused) {
    GTEST_SKIP() << "memory cannot be locked here (root or RLIMIT_MEMLOCK needed): "
                 << refused.what();
  }
  const Flight flight = fly("hydestoc");
  ASSERT_GE(flight.steps, kSteadySteps);
  expect_none(flight, {kSensor, kWind, kPid, kDdpg, kArbiter, kBus, kDynamics},
              &Usage::minor_faults);
  expect_none(fly("mpc"), {kMpc, kDynamics}, &Usage::minor_faults);
  std::int64_t found = 0;
  EXPECT_EQ(step_cache_cycle(kCacheWarmUp, kCacheEpisodes, found).minor_faults, 0);
}

}  // namespace
}  // namespace hydestoc
