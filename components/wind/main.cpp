// hydestoc-wind: the wind injector as a DDS node (an optional member).
//   VehicleState(k) -> WindForce(k), from the episode's "wind" stream.

#include "components/bus/state_node.h"
#include "components/wind/wind.h"
#include "sim/scenario.h"

using namespace hydestoc;       // NOLINT: a node's main
using namespace hydestoc::bus;  // NOLINT

int main(int argc, char** argv) {
  return run_node(argc, argv, "hydestoc-wind",
                  "The wind injector: the episode's wind force, each lockstep step.", nullptr,
                  [&](const NodeConfig& config, NodeRuntime& node) {
                    Wind wind;
                    return run_state_node<hydestoc_msg_WindForce>(
                        config, node, "wind",
                        [&](const hydestoc_msg_EpisodeStart& e) {
                          const Scenario plan =
                              plan_episode(config.scenarios, e.scenario, e.wind, config.vehicle,
                                           e.base_seed, e.episode);
                          wind.reset(plan.wind, plan.streams.wind);
                        },
                        [&](const VehicleState& s) { return to_msg(wind.force(s)); });
                  });
}
