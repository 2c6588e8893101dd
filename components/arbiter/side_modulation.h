#pragma once

// Side-thruster modulation for the dead band. The side thrusters fire only
// for |fs| > dead band (sim/actuators.h), so a guidance law's small lateral
// commands do nothing and the last metre goes uncorrected. With sigma-delta
// modulation a command inside the band becomes a deterministic train of
// full-power pulses (fs = +-1, an on/off valve) whose mean over steps equals
// the command: each step adds the command to a running sum, and a pulse
// fires, and is taken off the sum, once the sum reaches half a pulse.
// Commands beyond the band pass unchanged and clear the sum, so the
// thrusters' proportional range is as before. Off: the study's thrusters.

#include "components/guidance/arbiter_settings.h"

namespace hydestoc {

/// Copyable; reset() for every episode.
class SideThrusterModulator {
 public:
  SideThrusterModulator(SideModulation modulation, double dead_band)
      : modulation_(modulation), dead_band_(dead_band) {}
  void reset() { sum_ = 0.0; }
  /// The side command to fly for the commanded `fs` in [-1, 1].
  double modulate(double fs);

 private:
  SideModulation modulation_;
  double dead_band_;
  double sum_ = 0.0;
};

}  // namespace hydestoc
