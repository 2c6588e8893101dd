#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>

#include "components/campaign/campaign.h"

namespace hydestoc {

/// Reads a campaign file (config/FORMATS.md: the campaign options a file
/// may give, under their keys, campaign_options.h) into `options`, leaving
/// alone what the command line set explicitly. Refuses a malformed file, an
/// unknown key, an option given twice (under its key and an old spelling)
/// or a value the campaign cannot fly (an unknown rule, set or wind, a bad
/// switch_at) with InputError naming the file and the field.
void apply_campaign_file(const std::filesystem::path& file, const CLI::App& app,
                         CampaignOptions& options);

}  // namespace hydestoc
