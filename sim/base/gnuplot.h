#pragma once

// Plots through gnuplot (Debian's gnuplot-nox, which launch/deps.sh
// installs): the script is written beside its data, so a user can edit and
// re-render it, and gnuplot runs in that folder.

#include <filesystem>
#include <string>

namespace hydestoc {

/// Writes `script` to `file` and runs gnuplot on it in the file's folder.
/// A missing or failing gnuplot is logged as a warning and returns false:
/// a plot never costs the results it draws.
bool render_gnuplot(const std::filesystem::path& file, const std::string& script);

}  // namespace hydestoc
