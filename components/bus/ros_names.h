#pragma once

// ROS 2's names for what a rig carries. A bag always uses them (a topic
// hydestoc_vehicle_state is /hydestoc/vehicle_state, a type
// hydestoc::msg::VehicleState is hydestoc/msg/VehicleState). With
// HYDESTOC_ROS_NAMES=1 the rig itself does, as rmw_cyclonedds names what a
// ROS 2 node writes: the topic rt/hydestoc/vehicle_state, of the keyless
// type hydestoc::msg::dds_::VehicleState_ (idl/CMakeLists.txt), on a domain
// within ROS's 0..101; then `ros2 topic list` shows a rig's topics and
// `ros2 topic echo` reads them with ros/hydestoc's messages.

#include <cstdint>
#include <string>

namespace hydestoc::bus {

struct TopicQos;

/// "/hydestoc/vehicle_state" for "hydestoc_vehicle_state".
std::string ros_topic_name(const std::string& dds_topic);
/// "hydestoc/msg/VehicleState" for "hydestoc::msg::VehicleState".
std::string ros_type_name(const std::string& dds_type);
/// rosbag2's YAML of one writer with `qos` (rmw's enum values).
std::string offered_qos_profiles(const TopicQos& qos);

/// Whether this process's rig goes by ROS 2's names: HYDESTOC_ROS_NAMES
/// "1" yes, unset or "0" no, anything else refused (InputError naming it).
bool ros_names_on();
/// A topic's name on the wire: "rt/hydestoc/vehicle_state" under ROS names,
/// else `name`.
std::string wire_topic_name(const char* name);
/// ROS 2's largest domain id: a rig under ROS names must not exceed it.
constexpr std::uint32_t kRosMaxDomain = 101;

}  // namespace hydestoc::bus
