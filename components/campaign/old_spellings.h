#pragma once

// Run folders written before the guidance selection had one name (hydestoc
// up to e26f77f): their episodes.csv's "controller" column, campaign.json's
// and summary.json's "controller" key, and live changes spelled
// "mode=RULE" and "h_switch=M". The readers of run folders (merge, compare,
// report) read them through these functions, in today's spelling.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace hydestoc {

/// episodes.csv's text in today's spelling (the header, and each row's
/// changes); nullopt if it starts with neither today's nor the old header.
std::optional<std::string> episodes_csv_in_todays_spelling(const std::string& text);

/// A campaign.json or summary.json in today's spelling: "controller" is
/// "rule", in its place, and each switch_at change is respelled.
nlohmann::ordered_json record_in_todays_spelling(const nlohmann::ordered_json& record);

/// "STEP:CHANGE;..." with every change in today's spelling.
std::string changes_in_todays_spelling(const std::string& changes);

}  // namespace hydestoc
