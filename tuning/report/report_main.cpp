// hydestoc-report: one HTML page (with its gnuplot PNGs) over campaign
// folders; launch/report.sh wraps it and checks the page in a browser.
//   hydestoc-report RUN_DIR... --out DIR [--replace]

#include <fmt/format.h>

#include "sim/base/tool_main.h"
#include "tuning/report/report.h"

using namespace hydestoc;  // NOLINT: a tool's main

int main(int argc, char** argv) {
  CLI::App app("Writes an HTML report over campaign folders.", "hydestoc-report");
  std::vector<std::filesystem::path> runs;
  std::filesystem::path out;
  bool replace = false;
  app.add_option("runs", runs, "campaign folders, or folders of them")->required();
  app.add_option("--out", out, "report folder to write")->required();
  app.add_flag("--replace", replace, "replace the report folder if it exists");
  return run_tool(app, argc, argv, [&] {
    const auto campaigns = find_campaigns(runs);
    const auto figures =
        write_report(campaigns, out, replace, recorded_command("hydestoc-report", argc, argv));
    fmt::print("report of {} campaign(s), {} trajectory figure(s): {}\n", campaigns.size(),
               figures.size(), (out / "index.html").string());
    return 0;
  });
}
