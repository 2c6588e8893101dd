#include "components/record/wire_decode.h"

#include "components/bus/convert.h"
#include "components/record/cdr_reader.h"

namespace hydestoc::record {
namespace {

// (rig, campaign, episode, step): every stepped type begins with them.
template <typename M>
void read_step(CdrReader& in, M& m) {
  m.rig = in.u32();
  m.campaign = in.u32();
  m.episode = in.u32();
  m.step = in.i64();
}

}  // namespace

hydestoc_msg_VehicleState decode_vehicle_state(WireBytes bytes, const std::string& what) {
  CdrReader in(bytes, what);
  hydestoc_msg_VehicleState m{};
  read_step(in, m);
  for (double* f : {&m.t_s, &m.x_m, &m.y_m, &m.vx_mps, &m.vy_mps, &m.theta_rad, &m.omega_radps,
                    &m.propellant_kg, &m.nozzle_rad})
    *f = in.f64();
  m.foot_contact_left = in.boolean();
  m.foot_contact_right = in.boolean();
  m.foot_height_left_m = in.f64();
  m.foot_height_right_m = in.f64();
  m.done = in.boolean();
  in.finish();
  return m;
}

hydestoc_msg_Measurement decode_measurement(WireBytes bytes, const std::string& what) {
  CdrReader in(bytes, what);
  hydestoc_msg_Measurement m{};
  read_step(in, m);
  for (double* f : {&m.x_m, &m.y_m, &m.vx_mps, &m.vy_mps, &m.theta_rad, &m.omega_radps})
    *f = in.f64();
  m.foot_contact_left = in.boolean();
  m.foot_contact_right = in.boolean();
  m.propellant_kg = in.f64();
  in.finish();
  return m;
}

hydestoc_msg_WindForce decode_wind_force(WireBytes bytes, const std::string& what) {
  CdrReader in(bytes, what);
  hydestoc_msg_WindForce m{};
  read_step(in, m);
  m.fx_n = in.f64();
  m.fy_n = in.f64();
  in.finish();
  return m;
}

hydestoc_msg_GuidanceCommand decode_guidance_command(WireBytes bytes, const std::string& what) {
  CdrReader in(bytes, what);
  hydestoc_msg_GuidanceCommand m{};
  read_step(in, m);
  bus::copy_text(m.source, in.text(sizeof(m.source) - 1));
  bus::copy_text(m.member, in.text(sizeof(m.member) - 1));
  m.valid = in.boolean();
  m.fe = in.f64();
  m.fs = in.f64();
  m.psi_rad = in.f64();
  in.finish();
  return m;
}

hydestoc_msg_ActuatorCommand decode_actuator_command(WireBytes bytes, const std::string& what) {
  CdrReader in(bytes, what);
  hydestoc_msg_ActuatorCommand m{};
  read_step(in, m);
  bus::copy_text(m.source, in.text(sizeof(m.source) - 1));
  m.valid = in.boolean();
  m.fe = in.f64();
  m.fs = in.f64();
  m.psi_rad = in.f64();
  m.fs_commanded = in.f64();
  m.fallbacks = in.i64();
  in.finish();
  return m;
}

}  // namespace hydestoc::record
