// hydestoc-wind: the wind injector as a DDS node (an optional member).
//   VehicleState(k) -> WindForce(k), from the episode's "wind" stream.

#include <cmath>

#include "components/bus/convert.h"
#include "components/bus/lockstep_member.h"
#include "components/bus/node_runtime.h"
#include "components/bus/node_setup.h"
#include "components/bus/step_cache.h"
#include "components/wind/wind.h"
#include "sim/base/rng.h"

using namespace hydestoc;       // NOLINT: a node's main
using namespace hydestoc::bus;  // NOLINT

int main(int argc, char** argv) {
  return run_node(
      argc, argv, "hydestoc-wind",
      "The wind injector: the episode's wind force, each lockstep step.", nullptr,
      [&](const NodeConfig& config, NodeRuntime& node) {
        Reader<hydestoc_msg_VehicleState> state_reader(node.participant());
        Writer<hydestoc_msg_WindForce> wind_writer(node.participant());
        node.waitset().attach(state_reader.condition());

        Wind wind;
        StepCache<hydestoc_msg_VehicleState> states;
        LockstepMember::Handlers h;
        h.drain = [&] {
          states.take_from(
              state_reader, node.rig(), step_key<hydestoc_msg_VehicleState>,
              [](const auto& m) { return std::isfinite(m.x_m) && std::isfinite(m.y_m); });
        };
        h.reset = [&](const hydestoc_msg_EpisodeStart& e) {
          states.drop_before({e.campaign, e.episode, 0});
          wind.reset(config.scenarios.wind(e.wind), episode_seed(e.base_seed, e.episode));
        };
        h.step = [&](const hydestoc_msg_Tick& t) {
          const hydestoc_msg_VehicleState* s = states.find(step_key(t));
          if (!s)
            return StepStatus::kWaiting;
          const WindForce f = wind.force(from_msg(*s));
          hydestoc_msg_WindForce m{};
          stamp_step(m, t);
          m.fx_n = f.fx_n;
          m.fy_n = f.fy_n;
          wind_writer.write(m);
          return StepStatus::kDone;
        };
        LockstepMember member(node.participant(), node.waitset(), {"wind", ""}, config.digest, h);
        return member.run(node.stop());
      });
}
