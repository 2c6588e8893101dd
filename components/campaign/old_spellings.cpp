#include "components/campaign/old_spellings.h"

#include <fmt/format.h>

#include <sstream>

#include "components/campaign/results.h"
#include "components/guidance/arbiter_change.h"
#include "components/rig/local_rig.h"

namespace hydestoc {
namespace {

/// Today's header with the rule column under its old name.
std::string old_episodes_csv_header() {
  std::string header = episodes_csv_header();
  header.replace(header.find(",rule,"), 6, ",controller,");
  return header;
}

/// One change, "STEP:CHANGE", as today's tools write it.
std::string respelled(const std::string& scheduled) {
  const ScheduledChange c = parse_scheduled_change(scheduled, "a recorded change");
  return fmt::format("{}:{}", c.step, change_text(c.change));
}

}  // namespace

std::string changes_in_todays_spelling(const std::string& changes) {
  std::string out;
  std::stringstream parts(changes);
  for (std::string part; std::getline(parts, part, ';');)
    out += fmt::format("{}{}", out.empty() ? "" : ";", respelled(part));
  return out;
}

std::optional<std::string> episodes_csv_in_todays_spelling(const std::string& text) {
  const std::string header = episodes_csv_header();
  if (text.starts_with(header))
    return text;
  const std::string old_header = old_episodes_csv_header();
  if (!text.starts_with(old_header))
    return std::nullopt;
  // changes is the last column, and a change holds no comma.
  std::string out = header;
  std::istringstream rows(text.substr(old_header.size()));
  for (std::string row; std::getline(rows, row);) {
    const std::size_t last = row.rfind(',') + 1;
    out += row.substr(0, last) + changes_in_todays_spelling(row.substr(last)) + "\n";
  }
  return out;
}

nlohmann::ordered_json record_in_todays_spelling(const nlohmann::ordered_json& record) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const auto& [key, value] : record.items()) {
    if (key == "controller" && !record.contains("rule")) {
      out["rule"] = value;
    } else if (key == "switch_at" && value.is_array()) {
      out[key] = nlohmann::ordered_json::array();
      for (const auto& change : value)
        out[key].push_back(change.is_string()
                               ? nlohmann::ordered_json(respelled(change.get<std::string>()))
                               : change);
    } else {
      out[key] = value;
    }
  }
  return out;
}

}  // namespace hydestoc
