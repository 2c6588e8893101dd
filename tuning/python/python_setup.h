#pragma once

// What the Python module's keyword arguments mean: the campaign options of
// the command-line tools under the same names (campaign_options.h: rule,
// scenario, seed, h_switch_m, tvc, latch, blend_steps, side_modulation,
// wind, vehicle, scenarios, gains, ...; and each source's settings: policy,
// mpc), so that a Python user and a hydestoc-mc user fly the same
// configuration from the same words. Old spellings (controller, h_switch)
// still read.

#include <pybind11/pybind11.h>

#include <string>

#include "components/campaign/campaign.h"

namespace hydestoc {

/// The options named by `kwargs`; refuses (InputError) an unknown name or a
/// value of the wrong type, naming `what` (the Python call).
CampaignOptions options_from(const pybind11::kwargs& kwargs, const std::string& what);

/// The rig of `options`. A rule with ddpg and no `policy` leaves "ddpg" to
/// the caller (LocalRig::step's external commands).
RigSetup rig_setup_from(const CampaignOptions& options);

}  // namespace hydestoc
