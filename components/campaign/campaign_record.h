#pragma once

// What both rigs record of a campaign: its rows in episode order, and from
// them the run folder's files (episodes.csv, summary.json, summary.txt,
// campaign.json), so that the local rig and the DDS clock write the same
// bytes by the same code.

#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "components/campaign/campaign.h"
#include "components/campaign/results.h"

namespace hydestoc {

class CampaignRecord {
 public:
  /// `columns`: the campaign's configuration (flown_columns);
  /// `source_settings`: the rig setup's.
  CampaignRecord(const CampaignOptions& options, CampaignColumns columns,
                 std::map<std::string, SourceSettingsRecord> source_settings);

  /// The next episode's row.
  void add(EpisodeRow row);
  const std::vector<EpisodeRow>& rows() const { return rows_; }
  std::size_t landed() const { return landed_; }

  /// Writes the files into `dir` (a staged folder's path); returns the summary.
  Summary write(const std::filesystem::path& dir) const;

 private:
  const CampaignOptions& options_;
  CampaignColumns columns_;
  std::map<std::string, SourceSettingsRecord> source_settings_;
  std::vector<EpisodeRow> rows_;
  std::size_t landed_ = 0;
};

}  // namespace hydestoc
