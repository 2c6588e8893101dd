#include "components/record/bag_trajectories.h"

#include <fmt/format.h>

#include <array>

#include "components/bus/convert.h"
#include "components/bus/topic_traits.h"
#include "components/campaign/trajectory_csv.h"
#include "components/record/wire_decode.h"
#include "sim/base/input_error.h"

namespace hydestoc::record {
namespace {

enum Stepped { kState, kMeasurement, kWind, kCommand, kSteppedCount };

// Each stepped topic's samples of one episode, by step: the bytes as
// recorded.
using BySteps = std::map<std::int64_t, std::vector<std::uint8_t>>;
using EpisodeSamples = std::array<BySteps, kSteppedCount>;

const std::array<std::string, kSteppedCount>& stepped_topics() {
  static const std::array<std::string, kSteppedCount> names{
      bus::ros_topic_of<hydestoc_msg_VehicleState>(), bus::ros_topic_of<hydestoc_msg_Measurement>(),
      bus::ros_topic_of<hydestoc_msg_WindForce>(),
      bus::ros_topic_of<hydestoc_msg_ActuatorCommand>()};
  return names;
}

// (campaign, episode, step) of a stepped sample: the same leading fields
// for every stepped type, read through the smallest of them.
struct StepKey {
  RecordedEpisode episode;
  std::int64_t step;
};
StepKey step_key(int topic, WireBytes bytes, const std::string& what) {
  switch (topic) {
    case kState: {
      const auto m = decode_vehicle_state(bytes, what);
      return {{m.campaign, m.episode}, m.step};
    }
    case kMeasurement: {
      const auto m = decode_measurement(bytes, what);
      return {{m.campaign, m.episode}, m.step};
    }
    case kWind: {
      const auto m = decode_wind_force(bytes, what);
      return {{m.campaign, m.episode}, m.step};
    }
    default: {
      const auto m = decode_actuator_command(bytes, what);
      return {{m.campaign, m.episode}, m.step};
    }
  }
}

EpisodeTrajectory assemble(const RecordedEpisode& e, const EpisodeSamples& samples) {
  const std::array<std::string, kSteppedCount>& names = stepped_topics();
  auto at = [&](int topic, std::int64_t step) -> const std::vector<std::uint8_t>* {
    const auto it = samples[topic].find(step);
    return it == samples[topic].end() ? nullptr : &it->second;
  };
  auto what = [&](int topic, std::int64_t step) {
    return fmt::format("{} of campaign {} episode {} step {}", names[topic], e.campaign, e.episode,
                       step);
  };
  // The final state: the one that ends the episode.
  std::int64_t last = -1;
  for (const auto& [step, bytes] : samples[kState]) {
    if (decode_vehicle_state(bytes, what(kState, step)).done) {
      last = step;
      break;
    }
  }
  if (last < 0)
    return {"", "no final state (the recording ends inside the episode)"};
  TrajectoryCsv csv;
  for (std::int64_t k = 0; k < last; ++k) {
    for (int topic = 0; topic < kSteppedCount; ++topic) {
      if (at(topic, k) == nullptr)
        return {"", fmt::format("no {} at step {}", names[topic], k)};
    }
    const VehicleState state = bus::from_msg(decode_vehicle_state(*at(kState, k), what(kState, k)));
    const Measurement measurement =
        bus::from_msg(decode_measurement(*at(kMeasurement, k), what(kMeasurement, k)));
    const auto w = decode_wind_force(*at(kWind, k), what(kWind, k));
    const auto c = decode_actuator_command(*at(kCommand, k), what(kCommand, k));
    const WindForce wind{w.fx_n, w.fy_n};
    const ActuatorCommand command{c.fe, c.fs, c.psi_rad};
    const std::string source = c.source;
    csv.add(StepRecord{state, measurement, wind, command, c.fs_commanded, source});
  }
  csv.add_final(bus::from_msg(decode_vehicle_state(*at(kState, last), what(kState, last))));
  return {csv.text(), ""};
}

}  // namespace

std::map<RecordedEpisode, EpisodeTrajectory> bag_trajectories(BagReader& bag) {
  const std::array<std::string, kSteppedCount>& names = stepped_topics();
  for (const std::string& name : names) {
    bool found = false;
    for (const BagTopic& t : bag.topics())
      found = found || t.name == name;
    if (!found)
      throw InputError(fmt::format("the bag has no topic {}", name));
  }
  std::map<RecordedEpisode, EpisodeSamples> episodes;
  bag.for_each([&](const BagMessage& m) {
    int topic = 0;
    while (topic < kSteppedCount && names[topic] != m.topic.name)
      ++topic;
    if (topic == kSteppedCount)
      return;
    const StepKey key = step_key(topic, m.data, fmt::format("message {} ({})", m.id, names[topic]));
    auto [it, fresh] = episodes[key.episode][topic].try_emplace(
        key.step, std::vector<std::uint8_t>(m.data.begin(), m.data.end()));
    if (!fresh && !std::equal(m.data.begin(), m.data.end(), it->second.begin(), it->second.end()))
      throw InputError(fmt::format("two different samples of {} for campaign {} episode {} step {}",
                                   names[topic], key.episode.campaign, key.episode.episode,
                                   key.step));
  });
  std::map<RecordedEpisode, EpisodeTrajectory> out;
  for (const auto& [episode, samples] : episodes)
    out.emplace(episode, assemble(episode, samples));
  return out;
}

}  // namespace hydestoc::record
