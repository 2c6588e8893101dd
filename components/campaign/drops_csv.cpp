#include "components/campaign/drops_csv.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "sim/base/csv_table.h"
#include "sim/base/input_error.h"

namespace hydestoc {

std::string drops_csv_text(const DroppedCommands& drops) {
  std::string text = "episode,step,source\n";
  for (const auto& [episode, steps] : drops) {
    for (const auto& [step, sources] : steps) {
      for (const std::string& source : sources)
        text += fmt::format("{},{},{}\n", episode, step, source);
    }
  }
  return text;
}

DroppedCommands read_drops_csv(const std::filesystem::path& file) {
  const CsvTable csv = read_csv_table(file);
  const std::size_t episode = csv.at("episode"), step = csv.at("step"), source = csv.at("source");
  DroppedCommands drops;
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    const std::vector<std::string>& row = csv.rows[i];
    const auto whole = [&](std::size_t column, const char* name) {
      const double v = csv.number(row.at(column));
      if (!(v >= 0.0 && v < 0x1p53 && std::floor(v) == v)) {
        throw InputError(fmt::format("{}: row {}: {} must be a whole number >= 0, got '{}'",
                                     file.string(), i + 2, name, row.at(column)));
      }
      return v;
    };
    const auto e = static_cast<std::uint64_t>(whole(episode, "episode"));
    const auto s = static_cast<std::int64_t>(whole(step, "step"));
    const std::string& name = row.at(source);
    if (name.empty())
      throw InputError(fmt::format("{}: row {}: source is empty", file.string(), i + 2));
    std::vector<std::string>& at = drops[e][s];
    if (std::find(at.begin(), at.end(), name) != at.end()) {
      throw InputError(fmt::format("{}: row {}: episode {} step {} source {} is listed twice",
                                   file.string(), i + 2, e, s, name));
    }
    at.push_back(name);
  }
  return drops;
}

}  // namespace hydestoc
