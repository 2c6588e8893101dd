add_library(hydestoc_components STATIC
  arbiter/arbiter.cpp
  arbiter/guidance_rule.cpp
  arbiter/handover_blend.cpp
  arbiter/side_modulation.cpp
  dynamics/dynamics.cpp
  pid/pid.cpp
  sensor/sensor.cpp
  wind/wind.cpp)
target_link_libraries(hydestoc_components PUBLIC hydestoc_sim)

# DDPG building blocks (the agent of issue 4 is built on them).
add_library(hydestoc_ddpg STATIC
  ddpg/adam.cpp
  ddpg/agent.cpp
  ddpg/mlp.cpp
  ddpg/n_step_window.cpp
  ddpg/ou_noise.cpp
  ddpg/policy.cpp
  ddpg/replay_buffer.cpp
  ddpg/reward_shaping.cpp)
target_link_libraries(hydestoc_ddpg PUBLIC hydestoc_base Eigen3::Eigen nlohmann_json::nlohmann_json)

# The MPC guidance: planning on Ceres.
add_library(hydestoc_mpc STATIC
  mpc/disturbance_estimate.cpp
  mpc/mpc_config.cpp
  mpc/mpc_guidance.cpp
  mpc/plan_model.cpp)
target_link_libraries(hydestoc_mpc PUBLIC hydestoc_sim Ceres::ceres)

add_library(hydestoc_rig STATIC
  rig/campaign.cpp
  rig/campaign_merge.cpp
  rig/campaign_record.cpp
  rig/guidance_source.cpp
  rig/local_rig.cpp
  rig/paired_comparison.cpp
  rig/progress.cpp
  rig/results.cpp
  rig/trajectory_csv.cpp)
target_link_libraries(hydestoc_rig PUBLIC hydestoc_components hydestoc_ddpg hydestoc_mpc hydestoc_tool nlohmann_json::nlohmann_json)

add_executable(hydestoc-mc rig/mc_main.cpp)
target_link_libraries(hydestoc-mc PRIVATE hydestoc_rig)
add_executable(hydestoc-sim rig/sim_main.cpp)
target_link_libraries(hydestoc-sim PRIVATE hydestoc_rig)

# The DDS rig: the bus layer, one node per component, the clock and ctl.
add_library(hydestoc_bus STATIC
  bus/convert.cpp
  bus/dds.cpp
  bus/guidance_node.cpp
  bus/listener_delivery.cpp
  bus/lockstep_member.cpp
  bus/node_setup.cpp
  bus/ros_names.cpp
  bus/roster_senders.cpp
  bus/stop_signal.cpp)
# Below the rig: the components' types, the wire and the tools' frame.
target_link_libraries(hydestoc_bus PUBLIC hydestoc_components hydestoc_tool lander_types
  CycloneDDS::ddsc)

# Each node: the bus and its component's logic; the guidance nodes take
# their laws from the rig's registry.
foreach(node dynamics sensor wind arbiter ctl)
  add_executable(hydestoc-${node} ${node}/main.cpp)
  target_link_libraries(hydestoc-${node} PRIVATE hydestoc_bus)
endforeach()
add_executable(hydestoc-pid pid/main.cpp)
target_link_libraries(hydestoc-pid PRIVATE hydestoc_bus hydestoc_rig)
# The guidance sources besides the PID, each with its library hydestoc_NAME
# and its node hydestoc-NAME: one main, the registry's entry named
# (rig/guidance_source.cpp). The top level installs and exports them.
set(hydestoc_guidance_sources ddpg mpc)
set(hydestoc_guidance_sources ${hydestoc_guidance_sources} PARENT_SCOPE)
foreach(source ${hydestoc_guidance_sources})
  add_executable(hydestoc-${source} rig/source_node_main.cpp)
  target_compile_definitions(hydestoc-${source} PRIVATE HYDESTOC_SOURCE_KIND="${source}")
  target_link_libraries(hydestoc-${source} PRIVATE hydestoc_bus hydestoc_rig)
endforeach()
add_executable(hydestoc-clock
  clock/campaign_file.cpp
  clock/change_schedule.cpp
  clock/latency_histogram.cpp
  clock/lockstep_clock.cpp
  clock/main.cpp
  clock/membership.cpp
  clock/operator_desk.cpp)
target_link_libraries(hydestoc-clock PRIVATE hydestoc_bus hydestoc_rig)
add_executable(hydestoc-compare rig/compare_main.cpp)
target_link_libraries(hydestoc-compare PRIVATE hydestoc_rig)
add_executable(hydestoc-merge rig/merge_main.cpp)
target_link_libraries(hydestoc-merge PRIVATE hydestoc_rig)

# Recording a rig (rosbag2's sqlite3 layout) and reading recordings back.
find_package(SQLite3 REQUIRED)
add_library(hydestoc_record STATIC
  record/bag.cpp
  record/bag_trajectories.cpp
  record/cdr_reader.cpp
  record/rig_player.cpp
  record/rig_recorder.cpp
  record/wire_decode.cpp)
target_link_libraries(hydestoc_record PUBLIC hydestoc_bus hydestoc_rig SQLite::SQLite3)
foreach(tool record replay)
  add_executable(hydestoc-${tool} record/${tool}_main.cpp)
  target_link_libraries(hydestoc-${tool} PRIVATE hydestoc_record)
endforeach()
