#include "sim/base/config_dir.h"

#include <fmt/format.h>

#include <cstdlib>
#include <system_error>

#include "sim/base/fnv.h"
#include "sim/base/input_error.h"
#include "sim/base/staged_dir.h"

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

fs::path or_shipped(const fs::path& file, const char* name) {
  return file.empty() ? shipped_config_dir() / name : file;
}

std::uint64_t config_digest(const fs::path& vehicle, const fs::path& scenarios,
                            const fs::path& gains) {
  Fnv1a64 hash;
  for (const fs::path& file :
       {or_shipped(vehicle, "vehicle.yaml"), or_shipped(scenarios, "scenarios.yaml"),
        or_shipped(gains, "pid_gains.yaml")})
    hash.add(read_file(file));
  return hash.value();
}

}  // namespace hydestoc
