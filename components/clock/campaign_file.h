#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>

#include "components/rig/campaign.h"

namespace hydestoc {

/// Reads a campaign file (config/FORMATS.md: controller, scenario,
/// episodes, first_episode, seed, h_switch_m, tvc, latch, wind, switch_at)
/// into `options`, leaving alone what the command line set explicitly.
/// Refuses a malformed file or an unknown key with InputError.
void apply_campaign_file(const std::filesystem::path& file, const CLI::App& app,
                         CampaignOptions& options);

}  // namespace hydestoc
