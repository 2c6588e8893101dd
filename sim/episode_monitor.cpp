#include "sim/episode_monitor.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/fitness.h"

namespace hydestoc {

EpisodeMonitor::EpisodeMonitor(const EpisodeRules& rules, const VehicleConfig& v)
    : rules_(rules),
      pad_half_length_m_(v.pad_half_length_m),
      bound_x_m_(v.bound_x_m),
      bound_top_m_(v.bound_top_m),
      tilt_limit_rad_(v.tilt_limit_rad),
      max_touchdown_vy_mps_(v.max_touchdown_vy_mps),
      step_s_(v.step_s) {}

void EpisodeMonitor::reset() {
  result_ = EpisodeResult{};
  done_ = false;
  rest_since_s_.reset();
}

void EpisodeMonitor::finish(Outcome outcome, std::string reason, const StepReport& report,
                            double time_s) {
  result_.outcome = outcome;
  result_.reason = std::move(reason);
  result_.steps = report.state.step;
  result_.time_s = time_s;
  result_.miss_m = std::abs(report.state.x_m);
  result_.fuel_kg = report.initial_propellant_kg - report.state.propellant_kg;
  result_.fitness = potential_fitness(result_, rules_.fitness);
  done_ = true;
}

void EpisodeMonitor::end_as_rig_fault(const StepReport& last, const std::string& reason) {
  if (done_)
    return;
  finish(Outcome::kRigFault, reason, last, last.state.t_s);
}

bool EpisodeMonitor::observe(const StepReport& r) {
  if (done_)
    return true;
  const VehicleState& s = r.state;
  result_.max_tilt_rad = std::max(result_.max_tilt_rad, std::abs(s.theta_rad));

  if (r.touchdown && !result_.touched_down) {
    result_.touched_down = true;
    result_.td_time_s = s.t_s;
    result_.td_vx_mps = r.touchdown->vx_mps;
    result_.td_vy_mps = r.touchdown->vy_mps;
    result_.td_tilt_rad = r.touchdown->tilt_rad;
    if (std::abs(r.touchdown->vy_mps) > max_touchdown_vy_mps_) {
      finish(Outcome::kCrashed,
             fmt::format("touchdown at {:.2f} m/s, faster than the legs' {:.2f} m/s",
                         std::abs(r.touchdown->vy_mps), max_touchdown_vy_mps_),
             r, s.t_s);
      return true;
    }
  }
  if (r.lowest_hull_m < 0.0) {
    finish(
        Outcome::kCrashed,
        r.lowest_hull_is_nozzle ? "nozzle contact with the ground" : "body contact with the ground",
        r, s.t_s);
    return true;
  }
  if (std::abs(s.theta_rad) > tilt_limit_rad_) {
    finish(Outcome::kCrashed,
           fmt::format("tilt {:.1f} deg past the {:.1f} deg limit",
                       s.theta_rad * 180.0 / std::numbers::pi,
                       tilt_limit_rad_ * 180.0 / std::numbers::pi),
           r, s.t_s);
    return true;
  }
  if (std::abs(s.x_m) > bound_x_m_ || s.y_m > bound_top_m_) {
    finish(Outcome::kOutOfBounds,
           fmt::format("left the world at x {:.2f} m, y {:.2f} m", s.x_m, s.y_m), r, s.t_s);
    return true;
  }

  const bool resting = s.foot_contact[0] && s.foot_contact[1] &&
                       std::hypot(s.vx_mps, s.vy_mps) < rules_.rest_speed_mps &&
                       std::abs(s.omega_radps) < rules_.rest_omega_radps;
  if (!resting) {
    rest_since_s_.reset();
  } else if (!rest_since_s_) {
    rest_since_s_ = s.t_s;
  }
  // The hold counts whole steps, so compare with half a step of slack.
  if (rest_since_s_ && s.t_s - *rest_since_s_ >= rules_.rest_hold_s - 0.5 * step_s_) {
    const bool on_pad = std::abs(r.foot_x_m[0]) <= pad_half_length_m_ &&
                        std::abs(r.foot_x_m[1]) <= pad_half_length_m_;
    finish(on_pad ? Outcome::kLanded : Outcome::kLandedOffPad,
           on_pad ? "at rest on the pad" : "at rest with a foot off the pad", r, *rest_since_s_);
    return true;
  }
  if (s.t_s >= rules_.timeout_s - 0.5 * step_s_) {
    finish(Outcome::kTimeout, fmt::format("no rest within {:.1f} s", rules_.timeout_s), r, s.t_s);
    return true;
  }
  return false;
}

}  // namespace hydestoc
