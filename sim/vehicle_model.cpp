#include "sim/vehicle_model.h"

#ifdef NDEBUG
#error "Simbody from Debian must be compiled without NDEBUG: link it through simbody_debian"
#endif

#include <Simbody.h>

#include <algorithm>
#include <cmath>

#include "sim/mass_properties.h"
#include "sim/planar.h"

namespace hydestoc {
namespace {

using namespace planar;  // NOLINT: the small vector vocabulary of this file
using Vec2d = Vec2;

/// What the force element needs to know of the current control step.
struct StepInputs {
  VehicleInputs inputs;
  double t0_s = 0.0;            ///< when these inputs started
  double propellant0_kg = 0.0;  ///< propellant at t0
};

VehicleGeometry make_geometry(const VehicleConfig& c) {
  const double half_width = 0.5 * c.body_width_m;
  VehicleGeometry g;
  g.feet = {{{-c.leg_foot_m[0], c.leg_foot_m[1]}, {c.leg_foot_m[0], c.leg_foot_m[1]}}};
  g.corners = {{{-half_width, 0.0},
                {half_width, 0.0},
                {-half_width, c.body_length_m},
                {half_width, c.body_length_m}}};
  return g;
}

/// The whole physics of the vehicle (see the header's paragraph).
class VehicleForces : public SimTK::Force::Custom::Implementation {
 public:
  VehicleForces(const VehicleConfig& config, const SimTK::MobilizedBody::Planar& body,
                SimTK::SubsystemIndex forces_index)
      : config_(config),
        geometry_(make_geometry(config)),
        nominal_(vehicle_mass_properties(config, config.propellant_kg)),
        body_(body),
        forces_index_(forces_index) {}

  void realizeTopology(SimTK::State& state) const override {
    inputs_index_ = state.allocateDiscreteVariable(forces_index_, SimTK::Stage::Dynamics,
                                                   new SimTK::Value<StepInputs>());
  }

  const StepInputs& step_inputs(const SimTK::State& state) const {
    return SimTK::Value<StepInputs>::downcast(
               state.getDiscreteVariable(forces_index_, inputs_index_))
        .get();
  }
  StepInputs& upd_step_inputs(SimTK::State& state) const {
    return SimTK::Value<StepInputs>::updDowncast(
               state.updDiscreteVariable(forces_index_, inputs_index_))
        .upd();
  }

  double propellant_at(const SimTK::State& state) const {
    const StepInputs& in = step_inputs(state);
    return std::max(0.0, in.propellant0_kg - in.inputs.flow_kgps * (state.getTime() - in.t0_s));
  }

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {
    const SimTK::Vec3 q = body_.getQ(state);
    const SimTK::Vec3 u = body_.getU(state);
    const double theta = q[0], omega = u[0];
    const Vec2d v_bottom{u[1], u[2]};
    const VehicleInputs& in = step_inputs(state).inputs;
    const MassProperties2d now = vehicle_mass_properties(config_, propellant_at(state));

    // Sum the forces and their moments about the bottom centre B.
    Vec2d force{0.0, 0.0};
    double moment_b = 0.0;
    auto apply = [&](const Vec2d& f, const Vec2d& r_from_b) {
      force[0] += f[0];
      force[1] += f[1];
      moment_b += cross(r_from_b, f);
    };
    const Vec2d r_com = rotate(theta, {0.0, now.com_height_m});
    apply({in.external_fx_n, in.external_fy_n - now.mass_kg * config_.gravity_mps2}, r_com);

    const double nozzle_world = theta + in.nozzle_rad;
    const Vec2d along{-std::sin(nozzle_world), std::cos(nozzle_world)};
    const Vec2d across{std::cos(nozzle_world), std::sin(nozzle_world)};
    apply({in.main_thrust_n * along[0] + in.main_lateral_n * across[0],
           in.main_thrust_n * along[1] + in.main_lateral_n * across[1]},
          {0.0, 0.0});
    apply({in.side_force_n * std::cos(theta), in.side_force_n * std::sin(theta)},
          rotate(theta, {0.0, config_.side_height_m}));

    for (const Vec2d& foot : geometry_.feet) {
      const Vec2d r = rotate(theta, foot);
      const double depth = -(q[2] + r[1]);
      if (depth <= 0.0)
        continue;
      const Vec2d v = v_bottom + spin(omega, r);
      const ContactConfig& k = config_.contact;
      const double normal = std::max(0.0, k.stiffness_n_per_m1_5 * std::pow(depth, 1.5) *
                                              (1.0 - 1.5 * k.dissipation_s_per_m * v[1]));
      const double slip = std::clamp(v[0] / k.slip_speed_mps, -1.0, 1.0);
      apply({-k.friction * normal * slip, normal}, r);
    }

    // The accelerations of the vehicle as it is now ...
    const double moment_com = moment_b - cross(r_com, force);
    const double alpha = moment_com / now.inertia_kgm2;
    const Vec2d a_com = (1.0 / now.mass_kg) * force;
    const Vec2d a_bottom = a_com - spin(alpha, r_com) + (omega * omega) * r_com;
    // ... given to Simbody's nominal body as the force that produces them.
    const Vec2d r_nominal = rotate(theta, {0.0, nominal_.com_height_m});
    const Vec2d a_nominal = a_bottom + spin(alpha, r_nominal) - (omega * omega) * r_nominal;
    const Vec2d f_sim = nominal_.mass_kg * a_nominal;
    const double moment_sim = nominal_.inertia_kgm2 * alpha + cross(r_nominal, f_sim);
    body_.applyBodyForce(
        state, SimTK::SpatialVec(SimTK::Vec3(0, 0, moment_sim), SimTK::Vec3(f_sim[0], f_sim[1], 0)),
        body_forces);
  }

  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

  const VehicleGeometry& geometry() const { return geometry_; }
  const MassProperties2d& nominal() const { return nominal_; }

 private:
  VehicleConfig config_;
  VehicleGeometry geometry_;
  MassProperties2d nominal_;
  SimTK::MobilizedBody::Planar body_;
  SimTK::SubsystemIndex forces_index_;
  mutable SimTK::DiscreteVariableIndex inputs_index_;
};

SimTK::Body::Rigid nominal_body(const MassProperties2d& nominal) {
  // The planar motion uses only Izz; the other moments just need to be valid.
  const double izz_origin =
      nominal.inertia_kgm2 + nominal.mass_kg * nominal.com_height_m * nominal.com_height_m;
  return SimTK::Body::Rigid(SimTK::MassProperties(
      nominal.mass_kg, SimTK::Vec3(0, nominal.com_height_m, 0),
      SimTK::Inertia(SimTK::Vec3(izz_origin, 0.01 * izz_origin, izz_origin))));
}

std::unique_ptr<SimTK::Integrator> make_integrator(const IntegratorConfig& c, double control_step_s,
                                                   const SimTK::MultibodySystem& system) {
  std::unique_ptr<SimTK::Integrator> integ;
  switch (c.method) {
    case IntegratorConfig::Method::kRungeKuttaMerson:
      integ = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system);
      break;
    case IntegratorConfig::Method::kRungeKutta3:
      integ = std::make_unique<SimTK::RungeKutta3Integrator>(system);
      break;
    case IntegratorConfig::Method::kRungeKutta2:
      integ = std::make_unique<SimTK::RungeKutta2Integrator>(system);
      break;
  }
  integ->setAccuracy(c.accuracy);
  // Each control step restarts the integrator (its inputs change); start
  // from a whole control step so that smooth flight takes one step.
  if (c.method == IntegratorConfig::Method::kRungeKuttaMerson) {
    integ->setInitialStepSize(control_step_s);
  } else {
    integ->setFixedStepSize(control_step_s / c.substeps_in_flight);
  }
  // Every control step must end on the true trajectory, not an interpolant.
  integ->setAllowInterpolation(false);
  return integ;
}

}  // namespace

struct VehicleModel::Impl {
  explicit Impl(const VehicleConfig& c)
      : config(c),
        matter(system),
        forces(system),
        body(matter.Ground(), SimTK::Transform(),
             nominal_body(vehicle_mass_properties(c, c.propellant_kg)), SimTK::Transform()) {
    physics = new VehicleForces(c, body, forces.getMySubsystemIndex());
    SimTK::Force::Custom(forces, physics);  // the subsystem owns `physics`
    system.realizeTopology();
    integrator = make_integrator(c.integrator, c.step_s, system);
  }

  /// Fixed-step methods: fine steps while a foot is near the surface.
  void choose_substep(double duration_s) {
    const IntegratorConfig& ic = config.integrator;
    if (ic.method == IntegratorConfig::Method::kRungeKuttaMerson)
      return;
    const SimTK::State& s = integrator->getState();
    const SimTK::Vec3 q = body.getQ(s), u = body.getU(s);
    const double reach = ic.near_ground_m + std::max(0.0, -u[2]) * duration_s;
    bool near = false;
    for (const Vec2d& foot : physics->geometry().feet) {
      near = near || q[2] + rotate(q[0], foot)[1] < reach;
    }
    const int n = near ? ic.substeps_near_ground : ic.substeps_in_flight;
    integrator->setFixedStepSize(config.step_s / n);
  }

  void set_inputs(const VehicleInputs& inputs, double propellant_kg) {
    SimTK::State& state = integrator->updAdvancedState();
    physics->upd_step_inputs(state) = StepInputs{inputs, state.getTime(), propellant_kg};
    integrator->reinitialize(SimTK::Stage::Dynamics, false);
  }

  void run_to(double t_end) {
    while (integrator->getTime() < t_end)
      integrator->stepTo(t_end);
  }

  VehicleConfig config;
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter;
  SimTK::GeneralForceSubsystem forces;
  SimTK::MobilizedBody::Planar body;
  VehicleForces* physics = nullptr;
  std::unique_ptr<SimTK::Integrator> integrator;
};

VehicleModel::VehicleModel(const VehicleConfig& config) : impl_(std::make_unique<Impl>(config)) {}
VehicleModel::~VehicleModel() = default;
VehicleModel::VehicleModel(VehicleModel&&) noexcept = default;
VehicleModel& VehicleModel::operator=(VehicleModel&&) noexcept = default;

void VehicleModel::reset(const RigidPose& pose, double propellant_kg) {
  SimTK::State state = impl_->system.getDefaultState();
  impl_->body.setQ(state, SimTK::Vec3(pose.theta_rad, pose.x_m, pose.y_m));
  impl_->body.setU(state, SimTK::Vec3(pose.omega_radps, pose.vx_mps, pose.vy_mps));
  impl_->physics->upd_step_inputs(state) = StepInputs{VehicleInputs{}, 0.0, propellant_kg};
  // A fresh integrator: one that ran an earlier episode keeps history (its
  // step-size state) that changes the last bits of the next episode.
  impl_->integrator =
      make_integrator(impl_->config.integrator, impl_->config.step_s, impl_->system);
  impl_->integrator->initialize(state);
}

VehicleModel::Advance VehicleModel::advance_to(double t_end_s, const VehicleInputs& inputs) {
  const double t_start = time_s();
  const double duration = t_end_s - t_start;
  const double propellant = propellant_kg();
  Advance out;
  out.burn_s = duration;
  const bool runs_dry = inputs.flow_kgps > 0.0 && propellant < inputs.flow_kgps * duration;
  if (runs_dry)
    out.burn_s = propellant / inputs.flow_kgps;
  VehicleInputs dry = inputs;
  dry.main_thrust_n = dry.main_lateral_n = dry.side_force_n = dry.flow_kgps = 0.0;
  impl_->choose_substep(duration);
  impl_->set_inputs(out.burn_s > 0.0 ? inputs : dry, propellant);
  out.start_acceleration = acceleration();
  if (runs_dry) {
    impl_->run_to(t_start + out.burn_s);
    impl_->set_inputs(dry, 0.0);  // empty, exactly
  }
  impl_->run_to(t_end_s);
  return out;
}

double VehicleModel::time_s() const {
  return impl_->integrator->getTime();
}

RigidPose VehicleModel::pose() const {
  const SimTK::State& s = impl_->integrator->getState();
  const SimTK::Vec3 q = impl_->body.getQ(s);
  const SimTK::Vec3 u = impl_->body.getU(s);
  return RigidPose{q[1], q[2], q[0], u[1], u[2], u[0]};
}

RigidAcceleration VehicleModel::acceleration() const {
  const SimTK::State& s = impl_->integrator->getState();
  impl_->system.realize(s, SimTK::Stage::Acceleration);
  const SimTK::Vec3 udot = impl_->body.getUDot(s);
  return RigidAcceleration{udot[1], udot[2], udot[0]};
}

double VehicleModel::propellant_kg() const {
  return impl_->physics->propellant_at(impl_->integrator->getState());
}

std::array<double, 2> VehicleModel::to_world(const std::array<double, 2>& body_point) const {
  const RigidPose p = pose();
  return Vec2d{p.x_m, p.y_m} + rotate(p.theta_rad, body_point);
}

const VehicleGeometry& VehicleModel::geometry() const {
  return impl_->physics->geometry();
}
const VehicleConfig& VehicleModel::config() const {
  return impl_->config;
}

}  // namespace hydestoc
