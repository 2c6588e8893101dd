#pragma once

#include <spdlog/spdlog.h>

#include <filesystem>
#include <optional>
#include <string>

namespace hydestoc {

/// Sets up this process's one logger: named after the process, to stderr
/// and, if given, to `file` as well; `level` is an spdlog level name
/// (trace, debug, info, warn, error, critical, off). An unknown level is
/// refused with InputError.
void init_logging(const std::string& process_name, const std::string& level,
                  const std::optional<std::filesystem::path>& file = std::nullopt);

}  // namespace hydestoc
