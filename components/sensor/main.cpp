// hydestoc-sensor: the sensor component as a DDS node.
//   VehicleState(k) -> Measurement(k), noise from the episode's "sensor" stream.

#include "components/bus/state_node.h"
#include "components/sensor/sensor.h"

int main(int argc, char** argv) {
  return hydestoc::bus::run_state_node(
      argc, argv, "hydestoc-sensor",
      "The sensor: truth plus seeded noise and bias, each lockstep step.", "sensor",
      &hydestoc::Sensor::measure);
}
