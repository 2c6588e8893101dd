// hydestoc-sensor: the sensor component as a DDS node.
//   VehicleState(k) -> Measurement(k), noise from the episode's "sensor" stream.

#include "components/bus/state_node.h"
#include "components/sensor/sensor.h"
#include "sim/scenario.h"

using namespace hydestoc;       // NOLINT: a node's main
using namespace hydestoc::bus;  // NOLINT

int main(int argc, char** argv) {
  return run_node(argc, argv, "hydestoc-sensor",
                  "The sensor: truth plus seeded noise and bias, each lockstep step.", nullptr,
                  [&](const NodeConfig& config, NodeRuntime& node) {
                    Sensor sensor;
                    return run_state_node<hydestoc_msg_Measurement>(
                        config, node, "sensor",
                        [&](const hydestoc_msg_EpisodeStart& e) {
                          const Scenario plan =
                              plan_episode(config.scenarios, e.scenario, e.wind, config.vehicle,
                                           e.base_seed, e.episode);
                          sensor.reset(plan.sensor, plan.streams.sensor);
                        },
                        [&](const VehicleState& s) { return to_msg(sensor.measure(s)); });
                  });
}
