#pragma once

// The names ROS 2 gives what a rig carries, as a bag of ROS's tools needs
// them: a topic hydestoc_vehicle_state is /hydestoc/vehicle_state, a type
// hydestoc::msg::VehicleState is hydestoc/msg/VehicleState, and a writer's
// QoS is rosbag2's offered_qos_profiles YAML.

#include <string>

#include "components/bus/dds.h"
#include "components/bus/topic_traits.h"

namespace hydestoc::record {

/// "/hydestoc/vehicle_state" for "hydestoc_vehicle_state".
std::string ros_topic_name(const std::string& dds_topic);
/// The ROS name of the topic of message type T.
template <typename T>
const std::string& ros_topic_of() {
  static const std::string name = ros_topic_name(bus::TopicTraits<T>::kName);
  return name;
}
/// "hydestoc/msg/VehicleState" for "hydestoc::msg::VehicleState".
std::string ros_type_name(const std::string& dds_type);
/// rosbag2's YAML of one writer with `qos` (rmw's enum values).
std::string offered_qos_profiles(const bus::TopicQos& qos);

}  // namespace hydestoc::record
