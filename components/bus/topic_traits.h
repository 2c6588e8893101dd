#pragma once

// Each message type's topic name and QoS (see dds.h for the reasons).

#include <vector>

#include "components/bus/dds.h"
#include "components/bus/ros_names.h"
#include "lander.h"
#include "lander_ros.h"

namespace hydestoc::bus {

// descriptor() is the type under ROS names or not (ros_names.h); the two C
// structs are the same fields in the same order, so either describes T.
#define HYDESTOC_TOPIC_OF_DEPTH(Type, name, transient, depth)                         \
  static_assert(sizeof(hydestoc_msg_##Type) == sizeof(hydestoc_msg_dds__##Type##_));  \
  template <>                                                                         \
  struct TopicTraits<hydestoc_msg_##Type> {                                           \
    static constexpr const char* kName = name;                                        \
    static const dds_topic_descriptor_t* plain_descriptor() {                         \
      return &hydestoc_msg_##Type##_desc;                                             \
    }                                                                                 \
    static const dds_topic_descriptor_t* descriptor() {                               \
      return ros_names_on() ? &hydestoc_msg_dds__##Type##__desc : plain_descriptor(); \
    }                                                                                 \
    static TopicQos qos() { return TopicQos{transient, depth}; }                      \
  }
#define HYDESTOC_TOPIC(Type, name, transient) HYDESTOC_TOPIC_OF_DEPTH(Type, name, transient, 16)

// Membership and configuration: a late joiner needs the last of each.
HYDESTOC_TOPIC(Hello, "hydestoc_hello", true);
HYDESTOC_TOPIC(Roster, "hydestoc_roster", true);
HYDESTOC_TOPIC(EpisodeStart, "hydestoc_episode_start", true);
// The step barrier and the stepped data. Transient-local so that a guidance
// process swapped in at a step boundary finds that step's measurement.
HYDESTOC_TOPIC(Tick, "hydestoc_tick", true);
HYDESTOC_TOPIC(VehicleState, "hydestoc_vehicle_state", true);
HYDESTOC_TOPIC(Measurement, "hydestoc_measurement", true);
HYDESTOC_TOPIC(WindForce, "hydestoc_wind_force", true);
HYDESTOC_TOPIC(GuidanceCommand, "hydestoc_guidance_command", true);
HYDESTOC_TOPIC(ActuatorCommand, "hydestoc_actuator_command", true);
HYDESTOC_TOPIC(StepDone, "hydestoc_step_done", false);
HYDESTOC_TOPIC(EpisodeResult, "hydestoc_episode_result", false);
// Operator requests and answers: only those present at the time matter.
HYDESTOC_TOPIC(Control, "hydestoc_control", false);
HYDESTOC_TOPIC(ControlAck, "hydestoc_control_ack", false);
// Members' execution times, for a paced clock's account: volatile, as the
// step reports are. 64 batches per member (4096 steps) wait for the clock,
// which takes them between episodes; a batch lost only leaves a histogram
// short.
HYDESTOC_TOPIC_OF_DEPTH(ExecutionTimes, "hydestoc_execution_times", false, 64);

#undef HYDESTOC_TOPIC
#undef HYDESTOC_TOPIC_OF_DEPTH

/// One topic of a rig, for code that handles every topic alike (the
/// recorder).
struct RigTopic {
  const char* name;
  const dds_topic_descriptor_t* descriptor;
  TopicQos qos;
  const char* type_name;  ///< the IDL's (hydestoc::msg::VehicleState), under ROS names too
};

template <typename... T>
std::vector<RigTopic> rig_topics_of() {
  return {RigTopic{TopicTraits<T>::kName, TopicTraits<T>::descriptor(), TopicTraits<T>::qos(),
                   TopicTraits<T>::plain_descriptor()->m_typename}...};
}

/// Every topic of a rig, in the IDL's order.
inline const std::vector<RigTopic>& rig_topics() {
  static const std::vector<RigTopic> all =
      rig_topics_of<hydestoc_msg_Hello, hydestoc_msg_Roster, hydestoc_msg_EpisodeStart,
                    hydestoc_msg_Tick, hydestoc_msg_VehicleState, hydestoc_msg_Measurement,
                    hydestoc_msg_WindForce, hydestoc_msg_GuidanceCommand,
                    hydestoc_msg_ActuatorCommand, hydestoc_msg_StepDone, hydestoc_msg_EpisodeResult,
                    hydestoc_msg_Control, hydestoc_msg_ControlAck, hydestoc_msg_ExecutionTimes>();
  return all;
}

/// The ROS name of the topic of message type T (a bag's name for it).
template <typename T>
const std::string& ros_topic_of() {
  static const std::string name = ros_topic_name(TopicTraits<T>::kName);
  return name;
}

}  // namespace hydestoc::bus
