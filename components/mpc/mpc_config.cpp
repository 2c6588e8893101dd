#include "components/mpc/mpc_config.h"

#include <fmt/format.h>

#include <cmath>

#include "sim/base/input_error.h"

namespace hydestoc {

MpcConfig load_mpc_config(const std::filesystem::path& file) {
  return parse_mpc_config(ConfigNode::load_file(file));
}

MpcConfig parse_mpc_config(const ConfigNode& root) {
  MpcConfig c;
  const ConfigNode plan = root.child("plan");
  c.knots = static_cast<int>(plan.integer("knots", 2, 64));
  c.substeps_per_knot = static_cast<int>(plan.integer("substeps_per_knot", 1, 16));
  c.horizon_min_s = plan.number("horizon_min_s", 0.01, 30.0);
  c.horizon_max_s = plan.number("horizon_max_s", 0.01, 30.0);
  if (c.horizon_max_s <= c.horizon_min_s) {
    throw InputError(fmt::format("{}: expected more than plan.horizon_min_s ({}), got {}",
                                 plan.path_of("horizon_max_s"), c.horizon_min_s, c.horizon_max_s));
  }
  c.throttle_max = plan.number("throttle_max", 0.01, 1.0);
  c.throttle_comfort = plan.number("throttle_comfort", 0.0, c.throttle_max);
  c.nozzle_max_rad = plan.number("nozzle_max_deg", 0.0, 90.0) * M_PI / 180.0;
  c.touchdown_vy_mps = plan.number("touchdown_vy_mps", -5.0, 0.0);
  c.glide_slope = plan.number("glide_slope", 0.0, 100.0);
  c.glide_offset_m = plan.number("glide_offset_m", 0.0, 100.0);
  c.descent_slope_per_s = plan.number("descent_slope_per_s", 0.0, 100.0);
  c.descent_offset_mps = plan.number("descent_offset_mps", 0.0, 100.0);

  const ConfigNode w = root.child("weights");
  MpcWeights& k = c.weights;
  k.x = w.number("x", 0.0, 1e6);
  k.vx = w.number("vx", 0.0, 1e6);
  k.y = w.number("y", 0.0, 1e6);
  k.vy = w.number("vy", 0.0, 1e6);
  k.theta = w.number("theta", 0.0, 1e6);
  k.omega = w.number("omega", 0.0, 1e6);
  k.fuel = w.number("fuel", 0.0, 1e6);
  k.smooth = w.number("smooth", 0.0, 1e6);
  k.path_theta = w.number("path_theta", 0.0, 1e6);
  k.ground = w.number("ground", 0.0, 1e6);
  k.margin = w.number("margin", 0.0, 1e6);
  k.glide = w.number("glide", 0.0, 1e6);
  k.descent = w.number("descent", 0.0, 1e6);
  k.horizon_jump = w.number("horizon_jump", 0.0, 1e6);

  const ConfigNode s = root.child("solver");
  c.max_iterations_cold = static_cast<int>(s.integer("max_iterations_cold", 1, 1000));
  c.max_iterations_warm = static_cast<int>(s.integer("max_iterations_warm", 1, 1000));

  const ConfigNode v = root.child("validity");
  c.max_miss_m = v.number("max_miss_m", 0.0, 100.0);
  c.max_speed_error_mps = v.number("max_speed_error_mps", 0.0, 100.0);

  // Optional: without it the envelope is always fully on (the MPC before it).
  if (root.has("robustness")) {
    const ConfigNode r = root.child("robustness");
    c.envelope_full_at_mps2 = r.number("envelope_full_at_mps2", 0.0, 1e3);
    c.disturbance_memory_s = r.number("disturbance_memory_s", 0.01, 100.0);
  }
  root.check_no_unknown_keys();
  return c;
}

}  // namespace hydestoc
