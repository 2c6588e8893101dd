#include "components/clock/campaign_file.h"

#include <fmt/format.h>

#include <string>
#include <utility>
#include <vector>

#include "sim/base/config_reader.h"
#include "sim/base/input_error.h"

namespace hydestoc {

void apply_campaign_file(const std::filesystem::path& file, const CLI::App& app,
                         CampaignOptions& o) {
  const ConfigNode root = ConfigNode::load_file(file);
  auto given = [&](const char* flag) { return app.count(flag) > 0; };
  std::vector<std::pair<std::string, std::string>> taken;  // (field, the flag it stands for)
  auto take = [&](const char* key, const char* flag, auto read) {
    if (root.has(key) && !given(flag)) {
      read();
      taken.emplace_back(key, flag);
    }
  };
  take("controller", "--controller", [&] { o.controller = root.text("controller"); });
  take("scenario", "--scenario", [&] { o.scenario = root.text("scenario"); });
  take("episodes", "--episodes",
       [&] { o.episodes = static_cast<std::uint64_t>(root.integer("episodes", 1, 10000000)); });
  take("first_episode", "--first-episode", [&] {
    o.first_episode = static_cast<std::uint64_t>(root.integer("first_episode", 0, 1LL << 31));
  });
  take("seed", "--seed",
       [&] { o.seed = static_cast<std::uint64_t>(root.integer("seed", 0, 1LL << 62)); });
  take("h_switch_m", "--h-switch", [&] { o.h_switch_m = root.number("h_switch_m", 0.0, 1e4); });
  take("tvc", "--tvc", [&] { o.tvc = root.choice("tvc", {"on", "off"}); });
  take("latch", "--latch", [&] { o.latch = root.boolean("latch"); });
  take("blend_steps", "--blend-steps",
       [&] { o.blend_steps = static_cast<int>(root.integer("blend_steps", 0, 600)); });
  take("side_modulation", "--side-modulation", [&] {
    o.side_modulation = root.choice("side_modulation", {"off", "sigma-delta"});
  });
  take("wind", "--wind", [&] { o.wind = root.text("wind"); });
  if (root.has("switch_at") && !given("--switch-at")) {
    const ConfigNode changes = root.child("switch_at");
    for (const std::string& step : changes.keys()) {
      o.switch_at.push_back(step + ":" + changes.text(step));
    }
    taken.emplace_back("switch_at", "--switch-at");
  }
  root.check_no_unknown_keys();
  // The file's values are checked here, so that a refusal names the file
  // and its field rather than the flag the field stands for.
  try {
    make_rig_setup(o, all_source_names());
  } catch (const InputError& e) {
    const std::string message = e.what();
    for (const auto& [key, flag] : taken) {
      if (message.starts_with(flag + ":") || message.starts_with(flag + " "))
        throw InputError(fmt::format("{}: {}{}", file.string(), key, message.substr(flag.size())));
    }
    throw;
  }
}

}  // namespace hydestoc
