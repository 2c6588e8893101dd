// hydestoc-wind: the wind injector as a DDS node (an optional member).
//   VehicleState(k) -> WindForce(k), from the episode's "wind" stream.

#include "components/bus/state_node.h"
#include "components/wind/wind.h"

int main(int argc, char** argv) {
  return hydestoc::bus::run_state_node(
      argc, argv, "hydestoc-wind",
      "The wind injector: the episode's wind force, each lockstep step.", "wind",
      &hydestoc::Wind::force);
}
