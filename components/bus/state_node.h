#pragma once

// The body of every node driven by the vehicle state (sensor, wind):
// VehicleState(k) -> one output sample of type Out for step k.

#include <functional>
#include <string>
#include <utility>

#include "components/bus/convert.h"
#include "components/bus/lockstep_member.h"
#include "components/bus/node_runtime.h"
#include "components/bus/node_setup.h"
#include "components/bus/one_input.h"
#include "components/bus/roles.h"

namespace hydestoc::bus {

/// The member of `role` that run_state_node runs, on `node`.
template <typename Out>
int run_state_member(const NodeConfig& config, NodeRuntime& node, const std::string& role,
                     const std::function<void(const Scenario&)>& reset,
                     const std::function<Out(const VehicleState&)>& output) {
  OneInput<hydestoc_msg_VehicleState> states(node, kDynamicsRole);
  Writer<Out> writer(node.participant());
  LockstepMember::Handlers h =
      states.handlers([&](const hydestoc_msg_EpisodeStart& e) { reset(plan_of(config, e)); },
                      [&](const hydestoc_msg_Tick& t, const hydestoc_msg_VehicleState& s) {
                        // The state after the last step ends the chain: nothing is made of
                        // it (the clock ticks ahead, past the end it cannot foresee).
                        if (s.done)
                          return StepStatus::kEpisodeOver;
                        Out out = output(from_msg(s));
                        stamp_step(out, t);
                        writer.write(out);
                        return StepStatus::kDone;
                      });
  LockstepMember member(node.participant(), node.waitset(), {role, ""}, config.digest, h);
  return member.run(node.stop());
}

/// The main of the node `name` (run_node), a member of `role` flying a
/// Component: reset with each episode's plan, and `sample` of each step's
/// state sent as the step's Out (the node stamps and publishes it).
/// Returns the exit status.
template <typename Component, typename Sample>
int run_state_node(int argc, char** argv, const char* name, const char* description,
                   const std::string& role, Sample (Component::*sample)(const VehicleState&)) {
  using Out = decltype(to_msg(std::declval<Sample>()));
  return run_node(argc, argv, name, description, nullptr,
                  [&](const NodeConfig& config, NodeRuntime& node) {
                    Component component;
                    return run_state_member<Out>(
                        config, node, role, [&](const Scenario& plan) { component.reset(plan); },
                        [&](const VehicleState& s) { return to_msg((component.*sample)(s)); });
                  });
}

}  // namespace hydestoc::bus
