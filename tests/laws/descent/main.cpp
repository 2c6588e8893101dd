// hydestoc-descent: the descent test law as a DDS guidance node.

#include "components/bus/guidance_node.h"
#include "tests/laws/descent/descent_source.h"

int main(int argc, char** argv) {
  return hydestoc::bus::run_source_node(argc, argv, hydestoc::descent_source_kind());
}
