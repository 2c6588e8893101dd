// hydestoc-compare: one table of several campaigns' summaries, side by side,
// each row named by its run folder and scenario set; with --paired, each run
// against the first episode by episode (paired_comparison.h).
//   hydestoc-compare [--paired] RUN_DIR...   (each holding a summary.json)

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "components/campaign/paired_comparison.h"
#include "sim/base/input_error.h"
#include "sim/base/tool_main.h"

int main(int argc, char** argv) {
  CLI::App app("Prints the summaries of campaign run folders side by side.", "hydestoc-compare");
  std::vector<std::string> dirs;
  bool paired = false;
  app.add_option("run_dirs", dirs, "run folders with a summary.json")->required();
  app.add_flag("--paired", paired,
               "also compare each run with the first on the same episodes (episodes.csv)");
  return hydestoc::run_tool(app, argc, argv, [&] {
    // The failures by phase: in flight, at touchdown, after touchdown.
    fmt::print("{:<32} {:>8} {:>8} {:>7} {:>14} {:>9} {:>9} {:>9} {:>8} {:>8}\n", "run", "episodes",
               "landed", "failed", "flight/td/after", "miss_m", "td_speed", "fuel_kg", "time_s",
               "fitness");
    for (const std::string& dir : dirs) {
      const std::string file = dir + "/summary.json";
      std::ifstream in(file);
      if (!in)
        throw hydestoc::InputError(fmt::format("{}: cannot open the file", file));
      nlohmann::json s;
      try {
        s = nlohmann::json::parse(in);
        const auto& o = s.at("outcomes");
        const auto& l = s.at("landed");
        const int episodes = s.at("episodes").get<int>();
        const int landed = o.at("landed").get<int>();
        // Summaries written before the failure phases have none: "-".
        const auto phase = [&](const char* name) {
          return s.contains("failure_phases")
                     ? std::to_string(s.at("failure_phases").at(name).get<int>())
                     : std::string("-");
        };
        fmt::print("{:<32} {:>8} {:>8} {:>7} {:>14} {:>9.3f} {:>9.3f} {:>9.3f} {:>8.2f} {:>8.3f}\n",
                   fmt::format("{} ({})", std::filesystem::path(dir).filename().string(),
                               s.at("scenario").get<std::string>()),
                   episodes, landed, episodes - landed,
                   fmt::format("{}/{}/{}", phase("in_flight"), phase("at_touchdown"),
                               phase("after_touchdown")),
                   l.at("miss_m").at("mean").get<double>(),
                   l.at("td_speed_mps").at("mean").get<double>(),
                   l.at("fuel_kg").at("mean").get<double>(),
                   l.at("time_s").at("mean").get<double>(), s.at("mean_fitness").get<double>());
      } catch (const nlohmann::json::exception& e) {
        throw hydestoc::InputError(fmt::format("{}: not a campaign summary: {}", file, e.what()));
      }
    }
    if (!paired || dirs.size() < 2)
      return 0;
    const std::string base = std::filesystem::path(dirs.front()).filename().string();
    fmt::print(
        "\npaired with {}, on the episodes both landed: mean difference [95 % interval], "
        "share of episodes better\n",
        base);
    for (std::size_t i = 1; i < dirs.size(); ++i) {
      std::string line = fmt::format("{:<32}", std::filesystem::path(dirs[i]).filename().string());
      for (const hydestoc::PairedDifference& d : hydestoc::paired_difference(dirs.front(), dirs[i]))
        line += fmt::format(" {} {:+.3f} [{:+.3f}, {:+.3f}] {:3.0f} %", d.metric, d.mean,
                            d.mean - d.half_width, d.mean + d.half_width, 100.0 * d.better);
      fmt::print("{}\n", line);
    }
    return 0;
  });
}
