#pragma once

// Planar mass properties of the whole vehicle as a function of the
// propellant left. The body (a uniform rectangle with the propellant spread
// through it) keeps its centre of mass and loses mass and inertia about it
// in proportion; the legs are uniform rods from hinge to foot and the nozzle a
// point mass on the axis below the gimbal, both of fixed mass:
//   m = m_body(p) + 2 m_leg + m_nozzle,   m_body(p) = m_body_full - (p0 - p)
//   h = (m_body h_body + sum m_i y_i) / m
//   I = I_body_full m_body / m_body_full + m_body (h_body - h)^2
//       + sum_legs (m_leg L^2 / 12 + m_leg |c_leg - c|^2) + m_nozzle (y_nozzle - h)^2

#include "sim/vehicle_config.h"

namespace hydestoc {

struct MassProperties2d {
  double mass_kg = 0.0;
  double com_height_m = 0.0;  ///< on the body axis, above the bottom centre
  double inertia_kgm2 = 0.0;  ///< about the centre of mass
};

MassProperties2d vehicle_mass_properties(const VehicleConfig& config, double propellant_kg);

}  // namespace hydestoc
