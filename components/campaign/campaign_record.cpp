#include "components/campaign/campaign_record.h"

#include <utility>

#include "sim/base/staged_dir.h"

namespace hydestoc {

CampaignRecord::CampaignRecord(const CampaignOptions& options, CampaignColumns columns,
                               std::map<std::string, SourceSettingsRecord> source_settings)
    : options_(options),
      columns_(std::move(columns)),
      source_settings_(std::move(source_settings)) {}

void CampaignRecord::add(EpisodeRow row) {
  if (row.result.outcome == Outcome::kLanded)
    ++landed_;
  rows_.push_back(std::move(row));
}

Summary CampaignRecord::write(const std::filesystem::path& dir) const {
  std::string csv = episodes_csv_header();
  for (const EpisodeRow& row : rows_)
    csv += episodes_csv_row(row);
  const Summary summary = summarise(rows_);
  write_file_atomically(dir / "episodes.csv", csv);
  write_file_atomically(dir / "summary.json",
                        summary_json(columns_, options_.scenario, options_.seed, summary));
  write_file_atomically(dir / "summary.txt", summary_table(summary));
  write_file_atomically(dir / "campaign.json",
                        campaign_json(options_, columns_.wind, source_settings_));
  return summary;
}

}  // namespace hydestoc
