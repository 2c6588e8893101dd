#include "sim/base/tool_main.h"

#include <spdlog/spdlog.h>

#include <filesystem>
#include <optional>

#include "sim/base/input_error.h"
#include "sim/base/logging.h"

namespace hydestoc {

int run_tool(CLI::App& app, int argc, char** argv, const std::function<int()>& body) {
  std::string level = "info";
  std::string log_file;
  app.add_option("--log-level", level, "trace, debug, info, warn, error, critical or off")
      ->capture_default_str();
  app.add_option("--log-file", log_file, "also write the log to this file");
  app.set_version_flag("--version", std::string(app.get_name()) + " " + hydestoc_version());
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    init_logging(app.get_name(), level,
                 log_file.empty() ? std::nullopt : std::optional<std::filesystem::path>(log_file));
    return body();
  } catch (const InputError& e) {
    spdlog::error("{}", e.what());
    return 2;
  } catch (const std::exception& e) {
    spdlog::critical("failed: {}", e.what());
    return 1;
  }
}

std::string hydestoc_version() {
  return HYDESTOC_VERSION " (" HYDESTOC_BUILD ")";
}

std::string recorded_command(const std::string& tool, int argc, char** argv) {
  std::string command = tool;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--out")
      ++i;
    else if (arg != "--resume" && arg != "--replace" && !arg.starts_with("--out="))
      command += " " + arg;
  }
  return command;
}

}  // namespace hydestoc
