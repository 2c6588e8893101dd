#include "components/bus/ros_names.h"

#include <fmt/format.h>

#include <cstdlib>

#include "components/bus/dds.h"
#include "sim/base/input_error.h"

namespace hydestoc::bus {

std::string ros_topic_name(const std::string& dds_topic) {
  std::string name = "/" + dds_topic;
  const std::size_t first = name.find('_');
  if (first != std::string::npos)
    name[first] = '/';
  return name;
}

std::string ros_type_name(const std::string& dds_type) {
  std::string name;
  for (std::size_t i = 0; i < dds_type.size(); ++i) {
    if (dds_type.compare(i, 2, "::") == 0) {
      name += '/';
      ++i;
    } else {
      name += dds_type[i];
    }
  }
  return name;
}

std::string offered_qos_profiles(const TopicQos& qos) {
  // rmw: history 1 keep last, 2 keep all; reliability 1 reliable;
  // durability 1 transient local, 2 volatile; liveliness 1 automatic; an
  // infinite duration as rmw writes it.
  constexpr const char* kInfinite = "\n    sec: 9223372036\n    nsec: 854775807";
  return fmt::format(
      "- history: 1\n  depth: {}\n  reliability: 1\n  durability: {}\n  deadline:{}\n"
      "  lifespan:{}\n  liveliness: 1\n  liveliness_lease_duration:{}\n"
      "  avoid_ros_namespace_conventions: false",
      qos.depth, qos.transient_local ? 1 : 2, kInfinite, kInfinite, kInfinite);
}

bool ros_names_on() {
  static const bool on = [] {
    const char* value = std::getenv("HYDESTOC_ROS_NAMES");
    const std::string v = value == nullptr ? "" : value;
    if (v != "" && v != "0" && v != "1")
      throw InputError(fmt::format("HYDESTOC_ROS_NAMES: expected 0 or 1, got '{}'", v));
    return v == "1";
  }();
  return on;
}

std::string wire_topic_name(const char* name) {
  return ros_names_on() ? "rt" + ros_topic_name(name) : std::string(name);
}

}  // namespace hydestoc::bus
