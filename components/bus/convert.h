#pragma once

// Between the logic's types and the wire's. Exact: doubles travel as they
// are, so both rigs compute on the same bits.

#include <optional>
#include <string>

#include "components/guidance/arbiter_change.h"
#include "components/guidance/arbiter_settings.h"
#include "lander.h"
#include "sim/episode_result.h"
#include "sim/signals.h"

namespace hydestoc::bus {

/// Copies `text` into a bounded IDL string (truncating).
template <std::size_t N>
void copy_text(char (&field)[N], const std::string& text) {
  const std::size_t n = std::min(text.size(), N - 1);
  text.copy(field, n);
  field[n] = '\0';
}

/// Copies (rig, campaign, episode) of `from` into `to`.
template <typename To, typename From>
void stamp_episode(To& to, const From& from) {
  to.rig = from.rig;
  to.campaign = from.campaign;
  to.episode = from.episode;
}

/// Copies (rig, campaign, episode, step) of `from` into `to`.
template <typename To, typename From>
void stamp_step(To& to, const From& from) {
  stamp_episode(to, from);
  to.step = from.step;
}

/// Whether a sample of the stepped data can be flown: every quantity
/// finite. Every reader of the topic drops another, as if it had not come
/// (and counts it).
bool usable(const hydestoc_msg_VehicleState& m);
bool usable(const hydestoc_msg_Measurement& m);
bool usable(const hydestoc_msg_WindForce& m);

hydestoc_msg_VehicleState to_msg(const VehicleState& s);
VehicleState from_msg(const hydestoc_msg_VehicleState& m);
hydestoc_msg_Measurement to_msg(const Measurement& m);
Measurement from_msg(const hydestoc_msg_Measurement& m);
ActuatorCommand command_of(const hydestoc_msg_GuidanceCommand& m);
/// A guidance or actuator command on the wire: `c`, or not valid (none:
/// the arbiter falls back; the dynamics flies its own fallback).
template <typename Msg>
void put_command(Msg& out, const std::optional<ActuatorCommand>& c) {
  out.valid = c.has_value();
  if (c) {
    out.fe = c->fe;
    out.fs = c->fs;
    out.psi_rad = c->psi_rad;
  }
}
hydestoc_msg_WindForce to_msg(const WindForce& f);
hydestoc_msg_EpisodeResult to_msg(const EpisodeResult& r);
/// Refuses (InputError) an outcome that is none of the known ones.
EpisodeResult from_msg(const hydestoc_msg_EpisodeResult& m);
hydestoc_msg_ArbiterChange to_msg(const ArbiterChange& c);
/// Refuses (InputError) an unknown rule.
ArbiterChange from_msg(const hydestoc_msg_ArbiterChange& m);
/// The arbiter's settings into and out of an episode start (the rest of it
/// is the clock's); reading refuses (InputError) an unknown rule or side
/// modulation.
void put_arbiter_settings(hydestoc_msg_EpisodeStart& start, const ArbiterSettings& s);
ArbiterSettings arbiter_settings_of(const hydestoc_msg_EpisodeStart& start);

}  // namespace hydestoc::bus
