#include "components/campaign/trajectory_csv.h"

#include <fmt/format.h>

#include <numbers>

namespace hydestoc {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

std::string state_columns(const VehicleState& s) {
  return fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}", s.step, s.t_s, s.x_m, s.y_m, s.vx_mps,
                     s.vy_mps, s.theta_rad * kDeg, s.omega_radps * kDeg, s.propellant_kg,
                     s.nozzle_rad * kDeg, s.foot_contact[0] ? 1 : 0, s.foot_contact[1] ? 1 : 0);
}

}  // namespace

TrajectoryCsv::TrajectoryCsv()
    : text_(
          "step,t_s,x_m,y_m,vx_mps,vy_mps,theta_deg,omega_dps,propellant_kg,nozzle_deg,"
          "foot_left,foot_right,meas_x_m,meas_y_m,meas_vx_mps,meas_vy_mps,meas_theta_deg,"
          "meas_omega_dps,wind_fx_n,wind_fy_n,fe,fs,fs_commanded,psi_deg,source\n") {}

void TrajectoryCsv::add(const StepRecord& r) {
  const Measurement& m = r.measurement;
  text_ += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", state_columns(r.state), m.x_m,
                       m.y_m, m.vx_mps, m.vy_mps, m.theta_rad * kDeg, m.omega_radps * kDeg,
                       r.wind.fx_n, r.wind.fy_n, r.command.fe, r.command.fs, r.fs_commanded,
                       r.command.psi_rad * kDeg, r.source);
}

void TrajectoryCsv::add_final(const VehicleState& state) {
  text_ += fmt::format("{},,,,,,,,,,,,,\n", state_columns(state));
}

}  // namespace hydestoc
