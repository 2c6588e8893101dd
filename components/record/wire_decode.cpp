#include "components/record/wire_decode.h"

#include <initializer_list>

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

// A stepped sample of type M: its step, then the fields `read_rest` reads,
// and nothing after them (CdrReader::finish refuses what is left).
template <typename M, typename ReadRest>
M decode_stepped(WireBytes bytes, const std::string& what, ReadRest read_rest) {
  CdrReader in(bytes, what);
  M m{};
  read_step(in, m);
  read_rest(in, m);
  in.finish();
  return m;
}

// Doubles, one after the other in the IDL's order.
void read_doubles(CdrReader& in, std::initializer_list<double*> fields) {
  for (double* f : fields)
    *f = in.f64();
}

// A bounded string: the bound is the field's, less its terminator.
template <std::size_t N>
void read_text(CdrReader& in, char (&field)[N]) {
  bus::copy_text(field, in.text(N - 1));
}

// valid, fe, fs, psi_rad: what both command types say after their names.
template <typename M>
void read_command(CdrReader& in, M& m) {
  m.valid = in.boolean();
  read_doubles(in, {&m.fe, &m.fs, &m.psi_rad});
}

}  // namespace

hydestoc_msg_VehicleState decode_vehicle_state(WireBytes bytes, const std::string& what) {
  return decode_stepped<hydestoc_msg_VehicleState>(bytes, what, [](CdrReader& in, auto& m) {
    read_doubles(in, {&m.t_s, &m.x_m, &m.y_m, &m.vx_mps, &m.vy_mps, &m.theta_rad, &m.omega_radps,
                      &m.propellant_kg, &m.nozzle_rad});
    m.foot_contact_left = in.boolean();
    m.foot_contact_right = in.boolean();
    read_doubles(in, {&m.foot_height_left_m, &m.foot_height_right_m});
    m.done = in.boolean();
  });
}

hydestoc_msg_Measurement decode_measurement(WireBytes bytes, const std::string& what) {
  return decode_stepped<hydestoc_msg_Measurement>(bytes, what, [](CdrReader& in, auto& m) {
    read_doubles(in, {&m.x_m, &m.y_m, &m.vx_mps, &m.vy_mps, &m.theta_rad, &m.omega_radps});
    m.foot_contact_left = in.boolean();
    m.foot_contact_right = in.boolean();
    m.propellant_kg = in.f64();
  });
}

hydestoc_msg_WindForce decode_wind_force(WireBytes bytes, const std::string& what) {
  return decode_stepped<hydestoc_msg_WindForce>(bytes, what, [](CdrReader& in, auto& m) {
    read_doubles(in, {&m.fx_n, &m.fy_n});
  });
}

hydestoc_msg_GuidanceCommand decode_guidance_command(WireBytes bytes, const std::string& what) {
  return decode_stepped<hydestoc_msg_GuidanceCommand>(bytes, what, [](CdrReader& in, auto& m) {
    read_text(in, m.source);
    read_text(in, m.member);
    read_command(in, m);
  });
}

hydestoc_msg_ActuatorCommand decode_actuator_command(WireBytes bytes, const std::string& what) {
  return decode_stepped<hydestoc_msg_ActuatorCommand>(bytes, what, [](CdrReader& in, auto& m) {
    read_text(in, m.source);
    read_command(in, m);
    m.fs_commanded = in.f64();
    m.fallbacks = in.i64();
    if (in.at_end())
      return;  // recorded before the overrun policy hold: nothing held
    m.held_count = in.u32();
    for (auto& source : m.held)
      read_text(in, source);
  });
}

}  // namespace hydestoc::record
