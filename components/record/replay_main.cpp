// hydestoc-replay: reads a rig's recording (hydestoc-record) back.
//   hydestoc-replay --bag BAG --trajectories OUT [--campaign C] [--episodes 0,3]
//     the local rig's per-step trajectory files, episode_NNNNNN.csv, one per
//     episode. Without --episodes every episode recorded whole is written
//     and the others are named in a warning; an episode asked for that the
//     bag lacks, or holds only in part, is refused.
//   hydestoc-replay --bag BAG --into-rig N [--speed 1]
//     plays the stepped samples back into rig N (rig_player.h) at the
//     recorded pace times --speed (0: as fast as the readers take them),
//     once every topic has a reader there.

#include <spdlog/spdlog.h>

#include <chrono>
#include <optional>
#include <set>
#include <thread>

#include "components/bus/node_runtime.h"
#include "components/record/bag_trajectories.h"
#include "components/record/rig_player.h"
#include "sim/base/input_error.h"
#include "sim/base/staged_dir.h"
#include "sim/base/tool_main.h"

using namespace hydestoc;  // NOLINT: a tool's main

namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

int write_trajectories(record::BagReader& bag, const std::string& bag_dir, const std::string& out,
                       std::optional<std::uint32_t> campaign,
                       const std::vector<std::uint32_t>& episodes) {
  const auto trajectories = record::bag_trajectories(bag);
  std::set<std::uint32_t> campaigns;
  for (const auto& [e, t] : trajectories)
    campaigns.insert(e.campaign);
  if (campaigns.empty())
    throw InputError(fmt::format("--bag: {} holds no episode", bag_dir));
  if (!campaign && campaigns.size() > 1)
    throw InputError(fmt::format("--campaign: {} holds campaigns {}; choose one", bag_dir,
                                 fmt::join(campaigns, ", ")));
  const std::uint32_t chosen = campaign.value_or(*campaigns.begin());
  if (!campaigns.contains(chosen))
    throw InputError(fmt::format("--campaign: {} holds no campaign {} (it holds {})", bag_dir,
                                 chosen, fmt::join(campaigns, ", ")));
  StagedDir staged(out, false);
  std::size_t written = 0;
  auto write = [&](std::uint32_t episode, const record::EpisodeTrajectory& t) {
    write_file_atomically(staged.path() / fmt::format("episode_{:06d}.csv", episode), t.csv);
    ++written;
  };
  if (episodes.empty()) {
    for (const auto& [e, t] : trajectories) {
      if (e.campaign != chosen)
        continue;
      if (t.missing.empty())
        write(e.episode, t);
      else
        spdlog::warn("episode {} is not whole in the bag: {}", e.episode, t.missing);
    }
  }
  for (std::uint32_t episode : episodes) {
    const auto it = trajectories.find({chosen, episode});
    if (it == trajectories.end())
      throw InputError(fmt::format("--episodes: the bag holds no episode {}", episode));
    if (!it->second.missing.empty())
      throw InputError(
          fmt::format("--episodes: episode {} is not whole: {}", episode, it->second.missing));
    write(episode, it->second);
  }
  if (written == 0)
    throw InputError(
        fmt::format("--bag: {} holds no whole episode of campaign {}", bag_dir, chosen));
  staged.commit();
  spdlog::info("{} trajectories of campaign {} written into {}", written, chosen, out);
  return 0;
}

int play_into_rig(record::BagReader& bag, std::uint32_t rig, double speed) {
  bus::NodeRuntime node(rig);
  record::RigPlayer player(node.participant());
  if (!player.wait_for_readers(std::chrono::seconds(10))) {
    spdlog::error("rig {}: no reader of every stepped topic within 10 s", rig);
    return 1;
  }
  std::uint64_t played = 0;
  std::optional<std::int64_t> first_ns;
  const auto start = Clock::now();
  auto report = start;
  bag.for_each([&](const record::BagMessage& m) {
    if (node.stop().requested())
      return;
    if (!first_ns)
      first_ns = m.receive_ns;
    if (speed > 0.0) {
      const double offset_s = static_cast<double>(m.receive_ns - *first_ns) * 1e-9 / speed;
      std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(
                                                std::chrono::duration<double>(offset_s)));
    }
    if (player.play(m))
      ++played;
    if (Clock::now() - report > std::chrono::seconds(5)) {
      report = Clock::now();
      spdlog::info("rig {}: {} samples played", rig, played);
    }
  });
  if (!player.wait_for_acks(std::chrono::seconds(5))) {
    spdlog::error("rig {}: {} samples played, but not every reader had them within 5 s", rig,
                  played);
    return 1;
  }
  spdlog::info("rig {}: {} samples played{}", rig, played,
               node.stop().requested() ? " (stopped)" : "");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Reads a rig's recording back: as trajectory files, or into a rig.",
               "hydestoc-replay");
  std::string bag_dir, out;
  std::vector<std::uint32_t> episodes;
  std::optional<std::uint32_t> campaign, into_rig;
  double speed = 1.0;
  app.add_option("--bag", bag_dir, "a recording of hydestoc-record")->required();
  auto* trajectories =
      app.add_option("--trajectories", out, "folder for episode_NNNNNN.csv (must not exist)");
  auto* rig = app.add_option("--into-rig", into_rig, "rig id, 0..230, to play the samples into")
                  ->check(CLI::Range(0, 230));
  trajectories->excludes(rig);
  app.add_option("--campaign", campaign, "with --trajectories: the campaign, of several");
  app.add_option("--episodes", episodes,
                 "with --trajectories: episode indices (default: every one recorded whole)")
      ->delimiter(',');
  app.add_option("--speed", speed, "with --into-rig: times the recorded pace (0: flat out)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  return run_tool(app, argc, argv, [&] {
    if (out.empty() && !into_rig)
      throw InputError("expected one of --trajectories and --into-rig");
    record::BagReader bag(bag_dir);
    return into_rig ? play_into_rig(bag, *into_rig, speed)
                    : write_trajectories(bag, bag_dir, out, campaign, episodes);
  });
}
