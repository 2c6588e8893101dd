#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>

#include "components/campaign/campaign.h"

namespace hydestoc {

/// Reads a campaign file (config/FORMATS.md: controller, scenario,
/// episodes, first_episode, seed, h_switch_m, tvc, latch, wind, switch_at)
/// into `options`, leaving alone what the command line set explicitly.
/// Refuses a malformed file, an unknown key or a value the campaign cannot
/// fly (an unknown controller, set or wind, a bad switch_at) with
/// InputError naming the file and the field.
void apply_campaign_file(const std::filesystem::path& file, const CLI::App& app,
                         CampaignOptions& options);

}  // namespace hydestoc
