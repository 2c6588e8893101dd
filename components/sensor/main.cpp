// hydestoc-sensor: the sensor component as a DDS node.
//   VehicleState(k) -> Measurement(k), noise from the episode's "sensor" stream.

#include <cmath>

#include "components/bus/convert.h"
#include "components/bus/lockstep_member.h"
#include "components/bus/node_runtime.h"
#include "components/bus/node_setup.h"
#include "components/bus/step_cache.h"
#include "components/sensor/sensor.h"
#include "sim/base/rng.h"

using namespace hydestoc;       // NOLINT: a node's main
using namespace hydestoc::bus;  // NOLINT

int main(int argc, char** argv) {
  return run_node(
      argc, argv, "hydestoc-sensor",
      "The sensor: truth plus seeded noise and bias, each lockstep step.", nullptr,
      [&](const NodeConfig& config, NodeRuntime& node) {
        Reader<hydestoc_msg_VehicleState> state_reader(node.participant());
        Writer<hydestoc_msg_Measurement> measurement_writer(node.participant());
        node.waitset().attach(state_reader.condition());

        Sensor sensor;
        StepCache<hydestoc_msg_VehicleState> states;
        LockstepMember::Handlers h;
        h.drain = [&] {
          states.take_from(
              state_reader, node.rig(), step_key<hydestoc_msg_VehicleState>,
              [](const auto& m) { return std::isfinite(m.x_m) && std::isfinite(m.y_m); });
        };
        h.reset = [&](const hydestoc_msg_EpisodeStart& e) {
          states.drop_before({e.campaign, e.episode, 0});
          sensor.reset(config.scenarios.set(e.scenario).sensor,
                       episode_seed(e.base_seed, e.episode));
        };
        h.step = [&](const hydestoc_msg_Tick& t) {
          const hydestoc_msg_VehicleState* s = states.find(step_key(t));
          if (!s)
            return StepStatus::kWaiting;
          hydestoc_msg_Measurement m = to_msg(sensor.measure(from_msg(*s)));
          stamp_step(m, t);
          measurement_writer.write(m);
          return StepStatus::kDone;
        };
        LockstepMember member(node.participant(), node.waitset(), {"sensor", ""}, config.digest, h);
        return member.run(node.stop());
      });
}
