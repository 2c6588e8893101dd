// Benchmarks of the vehicle model and the local rig (not tests):
//   cmake --build build --target bench   (runs them all)
// The figures go into docs/results/ with the command that produced them.

#include <benchmark/benchmark.h>

#include "components/campaign/campaign.h"
#include "components/rig/local_rig.h"
#include "sim/mass_properties.h"
#include "sim/vehicle_model.h"

namespace hydestoc {
namespace {

VehicleConfig shipped_vehicle() {
  return load_vehicle_config(shipped_config_dir() / "vehicle.yaml");
}

VehicleInputs hover_inputs(const VehicleConfig& v, double propellant_kg) {
  VehicleInputs in;
  in.main_thrust_n = vehicle_mass_properties(v, propellant_kg).mass_kg * v.gravity_mps2;
  in.flow_kgps = in.main_thrust_n / v.main_thrust_per_throttle_n * v.main_flow_kgps_per_throttle;
  return in;
}

/// One control step of the Simbody model in flight, hovering.
void BM_ModelStepInFlight(benchmark::State& st) {
  const VehicleConfig v = shipped_vehicle();
  VehicleModel model(v);
  RigidPose pose;
  pose.y_m = 10.0;
  model.reset(pose, v.propellant_kg);
  std::int64_t k = 0;
  for (auto _ : st) {
    if (model.propellant_kg() < 0.5) {
      model.reset(pose, v.propellant_kg);
      k = 0;
    }
    model.advance_to(static_cast<double>(++k) * v.step_s, hover_inputs(v, model.propellant_kg()));
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_ModelStepInFlight);

/// One control step of the Simbody model resting on its feet.
void BM_ModelStepAtRest(benchmark::State& st) {
  const VehicleConfig v = shipped_vehicle();
  VehicleModel model(v);
  RigidPose pose;
  pose.y_m = -v.leg_foot_m[1] - 0.008;
  model.reset(pose, v.propellant_kg);
  std::int64_t k = 0;
  for (auto _ : st)
    model.advance_to(static_cast<double>(++k) * v.step_s, VehicleInputs{});
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_ModelStepAtRest);

/// Whole reference-PID episodes on the local rig; items are control steps.
void BM_LocalRigCampaign(benchmark::State& st) {
  CampaignOptions options;
  options.out = "unused";
  LocalRig rig(make_rig_setup(options));
  std::uint64_t index = 0;
  std::int64_t steps = 0;
  for (auto _ : st)
    steps += rig.run_episode(1, index++).result.steps;
  st.SetItemsProcessed(steps);
  st.counters["steps_per_episode"] =
      benchmark::Counter(static_cast<double>(steps) / static_cast<double>(st.iterations()));
}
BENCHMARK(BM_LocalRigCampaign)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hydestoc

BENCHMARK_MAIN();
