// hydestoc-ddpg: the DDPG as a DDS guidance node (components/bus/guidance_node.h).
//   Measurement(k) -> GuidanceCommand(k) of its source, every step; a step
//   with no usable command is sent as not valid, so the arbiter falls back.

#include "components/bus/guidance_node.h"
#include "components/ddpg/ddpg_source.h"

int main(int argc, char** argv) {
  return hydestoc::bus::run_source_node(argc, argv, hydestoc::ddpg_source_kind());
}
