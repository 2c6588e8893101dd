#pragma once

// Where the shipped configuration files are, so that a tool finds them in a
// source tree and, installed, under its prefix:
//   1. $HYDESTOC_CONFIG_DIR, when set (it must be a folder);
//   2. <the executable's folder>/../share/hydestoc/config, when it exists
//      (cmake --install, the .deb);
//   3. the source tree's config/ the build was made from.

#include <filesystem>

namespace hydestoc {

/// The folder of the shipped configuration files; refuses (InputError) a
/// HYDESTOC_CONFIG_DIR that is not a folder.
std::filesystem::path shipped_config_dir();

}  // namespace hydestoc
