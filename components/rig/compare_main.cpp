// hydestoc-compare: one table of several campaigns' summaries, side by side,
// each row named by its run folder and scenario set.
//   hydestoc-compare RUN_DIR...   (each holding a summary.json)

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "sim/base/input_error.h"
#include "sim/base/tool_main.h"

int main(int argc, char** argv) {
  CLI::App app("Prints the summaries of campaign run folders side by side.", "hydestoc-compare");
  std::vector<std::string> dirs;
  app.add_option("run_dirs", dirs, "run folders with a summary.json")->required();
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
    return 0;
  });
}
