#include "sim/base/config_dir.h"

#include <fmt/format.h>

#include <cstdlib>
#include <system_error>

#include "sim/base/input_error.h"

#ifndef HYDESTOC_SOURCE_CONFIG_DIR
#error "HYDESTOC_SOURCE_CONFIG_DIR must name the source tree's config folder"
#endif

namespace hydestoc {

namespace fs = std::filesystem;

std::filesystem::path shipped_config_dir() {
  if (const char* env = std::getenv("HYDESTOC_CONFIG_DIR"); env != nullptr && *env != '\0') {
    std::error_code ec;
    if (!fs::is_directory(env, ec))
      throw InputError(fmt::format("HYDESTOC_CONFIG_DIR: {} is not a folder", env));
    return fs::path(env);
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "hydestoc" / "config";
    if (fs::is_directory(installed, ec))
      return installed;
  }
  return fs::path(HYDESTOC_SOURCE_CONFIG_DIR);
}

}  // namespace hydestoc
