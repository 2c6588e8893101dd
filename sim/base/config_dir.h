#pragma once

// Where the shipped configuration files are, so that a tool finds them in a
// source tree and, installed, under its prefix:
//   1. $HYDESTOC_CONFIG_DIR, when set (it must be a folder);
//   2. <the executable's folder>/../share/hydestoc/config, when it exists
//      (cmake --install, the .deb);
//   3. the source tree's config/ the build was made from.

#include <cstdint>
#include <filesystem>

namespace hydestoc {

/// The folder of the shipped configuration files; refuses (InputError) a
/// HYDESTOC_CONFIG_DIR that is not a folder.
std::filesystem::path shipped_config_dir();

/// `file`, or the shipped file `name` where `file` is empty.
std::filesystem::path or_shipped(const std::filesystem::path& file, const char* name);

/// FNV-1a over the bytes of the vehicle, scenarios and gains files (the
/// shipped ones where a path is empty): what DDS members and the clock must
/// agree on, and what a training checkpoint was made with.
std::uint64_t config_digest(const std::filesystem::path& vehicle,
                            const std::filesystem::path& scenarios,
                            const std::filesystem::path& gains);

}  // namespace hydestoc
