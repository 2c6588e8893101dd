// hydestoc-merge: one campaign flown in parts (--first-episode, --episodes)
// merged into the run folder one run of all its episodes writes.
//   hydestoc-merge --out DIR PART_DIR...

#include <spdlog/spdlog.h>

#include "components/campaign/campaign_merge.h"
#include "sim/base/tool_main.h"

int main(int argc, char** argv) {
  CLI::App app(
      "Merges the run folders of one campaign flown in parts (by episode range) into the run "
      "folder one run of all its episodes writes: episodes.csv and the summaries the same bytes.",
      "hydestoc-merge");
  hydestoc::MergeOptions options;
  std::vector<std::string> parts;
  std::string out;
  app.add_option("parts", parts, "run folders of the parts (hydestoc-mc, hydestoc-clock)")
      ->required();
  app.add_option("--out", out, "run folder to write")->required();
  app.add_flag("--replace", options.replace, "replace the run folder if it exists");
  app.add_option("--command", options.command,
                 "what made the whole, for campaign.json (default: this command)");
  return hydestoc::run_tool(app, argc, argv, [&] {
    options.parts.assign(parts.begin(), parts.end());
    options.out = out;
    if (options.command.empty())
      options.command = hydestoc::recorded_command("hydestoc-merge", argc, argv);
    hydestoc::merge_campaigns(options);
    spdlog::info("merged {} parts into {}", parts.size(), out);
    return 0;
  });
}
