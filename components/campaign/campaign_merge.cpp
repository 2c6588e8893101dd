#include "components/campaign/campaign_merge.h"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <sstream>

#include "components/campaign/drops_csv.h"
#include "components/campaign/old_spellings.h"
#include "components/campaign/results.h"
#include "components/campaign/step_timing.h"
#include "sim/base/csv_table.h"
#include "sim/base/input_error.h"
#include "sim/base/staged_dir.h"

namespace hydestoc {
namespace fs = std::filesystem;
namespace {

using Json = nlohmann::ordered_json;

/// A campaign.json or summary.json, in today's spelling.
Json read_json(const fs::path& file) {
  try {
    return record_in_todays_spelling(Json::parse(read_file(file)));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: not JSON ({})", file.string(), e.what()));
  }
}

/// A part's campaign.json with what differs between parts taken out.
Json configuration_of(Json campaign) {
  for (const char* key : {"episodes", "first_episode", "command"})
    campaign.erase(key);
  return campaign;
}

struct Part {
  fs::path dir;
  Json campaign;
  std::uint64_t first = 0, episodes = 0;
  std::vector<std::string> lines;  ///< episodes.csv's rows, as written
  CsvTable csv;
};

Part read_part(const fs::path& dir) {
  Part p;
  p.dir = dir;
  p.campaign = read_json(dir / "campaign.json");
  for (const char* key : {"first_episode", "episodes"}) {
    if (!p.campaign.contains(key) || !p.campaign[key].is_number_unsigned())
      throw InputError(fmt::format("{}: '{}' missing or not a whole number",
                                   (dir / "campaign.json").string(), key));
  }
  p.first = p.campaign["first_episode"].get<std::uint64_t>();
  p.episodes = p.campaign["episodes"].get<std::uint64_t>();
  const fs::path csv_file = dir / "episodes.csv";
  std::optional<std::string> text;
  try {
    text = episodes_csv_in_todays_spelling(read_file(csv_file));
  } catch (const InputError& e) {  // an old row's change that does not parse
    throw InputError(fmt::format("{}: {}", csv_file.string(), e.what()));
  }
  if (!text)
    throw InputError(fmt::format("{}: its header is not an episodes.csv header this version reads",
                                 csv_file.string()));
  std::istringstream rows(text->substr(episodes_csv_header().size()));
  for (std::string line; std::getline(rows, line);)
    p.lines.push_back(line + "\n");
  p.csv = read_csv_table(csv_file);
  if (p.lines.size() != p.csv.rows.size() || p.lines.size() != p.episodes) {
    throw InputError(fmt::format("{}: {} rows, but its campaign.json says {} episodes",
                                 csv_file.string(), p.lines.size(), p.episodes));
  }
  const std::size_t episode = p.csv.at("episode");
  for (std::size_t i = 0; i < p.csv.rows.size(); ++i) {
    if (p.csv.rows[i][episode] != std::to_string(p.first + i)) {
      throw InputError(fmt::format("{}: row {} is episode {}, expected {}", csv_file.string(),
                                   i + 1, p.csv.rows[i][episode], p.first + i));
    }
  }
  return p;
}

/// The columns summary.json repeats, as the first part wrote them.
CampaignColumns columns_of(const Json& summary, const fs::path& file) {
  try {
    return CampaignColumns{
        summary.at("rule").get<std::string>(), summary.at("h_switch_m").get<double>(),
        summary.at("tvc").get<std::string>() == "on", summary.at("wind").get<std::string>()};
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: {}", file.string(), e.what()));
  }
}

/// Each part's file `name`, or none where no part has one; refused where
/// some have and some have not.
std::vector<fs::path> every_parts(const std::vector<Part>& parts, const std::string& name) {
  std::vector<fs::path> files;
  for (const Part& p : parts) {
    if (fs::exists(p.dir / name))
      files.push_back(p.dir / name);
  }
  if (!files.empty() && files.size() != parts.size())
    throw InputError(fmt::format("{}: only {} of the {} parts have a {}: not one campaign",
                                 files.front().string(), files.size(), parts.size(), name));
  return files;
}

/// The parts' timing.json (paced campaigns) as one account, their drops
/// (the overrun policy hold's) added; nullopt where no part has one.
std::optional<nlohmann::ordered_json> merged_timing(const std::vector<Part>& parts) {
  const std::vector<fs::path> files = every_parts(parts, "timing.json");
  if (files.empty())
    return std::nullopt;
  const Json first = read_json(files.front());
  StepTiming timing(
      std::chrono::microseconds(static_cast<std::int64_t>(first.value("budget_us", 0.0))));
  std::uint64_t drops = 0;
  for (const fs::path& file : files) {
    const Json part = read_json(file);
    if (part.value("policy", "") != first.value("policy", "")) {
      throw InputError(fmt::format("{}: policy '{}', not {}'s '{}': not one campaign",
                                   file.string(), part.value("policy", ""), files.front().string(),
                                   first.value("policy", "")));
    }
    // An older clock's file has no execution times: merged only with its
    // like, so that no member's histogram holds some rigs' steps only.
    if (part.contains("execution") != first.contains("execution")) {
      throw InputError(fmt::format(
          "{} has {} 'execution' (the members' execution times) and {} {}: not one version's "
          "timing files",
          files.front().string(), first.contains("execution") ? "an" : "no", file.string(),
          part.contains("execution") ? "has" : "has not"));
    }
    timing.merge(part, file);
    drops += part.value("drops", std::uint64_t{0});
  }
  nlohmann::ordered_json out =
      timing.json(first.value("realtime_factor", 0.0), first.value("policy", ""));
  if (first.contains("drops"))
    out["drops"] = drops;
  return out;
}

/// The parts' drops.csv as one; nullopt where no part has one.
std::optional<std::string> merged_drops(const std::vector<Part>& parts) {
  const std::vector<fs::path> files = every_parts(parts, "drops.csv");
  if (files.empty())
    return std::nullopt;
  DroppedCommands drops;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    // Each part's drops in its own episodes, so that no row is lost in the join.
    for (auto& [episode, steps] : read_drops_csv(files[i])) {
      if (episode < parts[i].first || episode >= parts[i].first + parts[i].episodes) {
        throw InputError(fmt::format("{}: drops in episode {}, not in its part ({}..{})",
                                     files[i].string(), episode, parts[i].first,
                                     parts[i].first + parts[i].episodes - 1));
      }
      drops[episode] = std::move(steps);
    }
  }
  return drops_csv_text(drops);
}

}  // namespace

void merge_campaigns(const MergeOptions& o) {
  if (o.parts.empty())
    throw InputError("expected at least one part to merge");
  std::vector<Part> parts;
  for (const fs::path& dir : o.parts)
    parts.push_back(read_part(dir));
  std::sort(parts.begin(), parts.end(),
            [](const Part& a, const Part& b) { return a.first < b.first; });
  const Json configuration = configuration_of(parts.front().campaign);
  for (std::size_t i = 1; i < parts.size(); ++i) {
    const Json other = configuration_of(parts[i].campaign);
    for (const auto& [key, value] : configuration.items()) {
      if (!other.contains(key) || other[key] != value) {
        throw InputError(fmt::format("{}: campaign.json's '{}' differs from {}'s: not one campaign",
                                     parts[i].dir.string(), key, parts.front().dir.string()));
      }
    }
    if (other.size() != configuration.size())
      throw InputError(fmt::format("{}: campaign.json has other keys than {}'s",
                                   parts[i].dir.string(), parts.front().dir.string()));
    const std::uint64_t expected = parts[i - 1].first + parts[i - 1].episodes;
    if (parts[i].first != expected) {
      throw InputError(fmt::format(
          "{} starts at episode {}, but {} ends before episode {}: {}", parts[i].dir.string(),
          parts[i].first, parts[i - 1].dir.string(), expected,
          parts[i].first < expected ? "the parts overlap" : "episodes are missing between them"));
    }
  }

  std::string csv = episodes_csv_header();
  std::vector<RowFigures> figures;
  for (const Part& p : parts) {
    for (const std::string& line : p.lines)
      csv += line;
    for (std::size_t i = 0; i < p.csv.rows.size(); ++i)
      figures.push_back(row_figures(p.csv, i));
  }
  const fs::path summary_file = parts.front().dir / "summary.json";
  const Json first_summary = read_json(summary_file);
  const CampaignColumns columns = columns_of(first_summary, summary_file);
  const Summary summary = summarise(figures);
  Json campaign = parts.front().campaign;
  campaign["episodes"] = parts.back().first + parts.back().episodes - parts.front().first;
  campaign["command"] = o.command;
  const std::optional<nlohmann::ordered_json> timing = merged_timing(parts);
  const std::optional<std::string> drops = merged_drops(parts);

  StagedDir out(o.out, o.replace);
  write_file_atomically(out.path() / "episodes.csv", csv);
  write_file_atomically(out.path() / "summary.json",
                        summary_json(columns, first_summary.value("scenario", ""),
                                     first_summary.value("seed", std::uint64_t{0}), summary));
  write_file_atomically(out.path() / "summary.txt", summary_table(summary));
  write_file_atomically(out.path() / "campaign.json", campaign.dump(2) + "\n");
  if (timing)
    write_file_atomically(out.path() / "timing.json", timing->dump(2) + "\n");
  if (drops)
    write_file_atomically(out.path() / "drops.csv", *drops);
  for (const Part& p : parts) {
    if (!fs::is_directory(p.dir / "trajectories"))
      continue;
    fs::create_directories(out.path() / "trajectories");
    for (const auto& file : fs::directory_iterator(p.dir / "trajectories"))
      fs::copy_file(file.path(), out.path() / "trajectories" / file.path().filename());
  }
  out.commit();
}

}  // namespace hydestoc
