add_library(hydestoc_components STATIC
  arbiter/arbiter.cpp
  dynamics/dynamics.cpp
  pid/pid.cpp
  sensor/sensor.cpp
  wind/wind.cpp)
target_link_libraries(hydestoc_components PUBLIC hydestoc_sim)

add_library(hydestoc_rig STATIC
  rig/campaign.cpp
  rig/local_rig.cpp
  rig/progress.cpp
  rig/results.cpp
  rig/trajectory_csv.cpp)
target_link_libraries(hydestoc_rig PUBLIC hydestoc_components hydestoc_tool nlohmann_json::nlohmann_json)
target_compile_definitions(hydestoc_rig PRIVATE HYDESTOC_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")

add_executable(hydestoc-mc rig/mc_main.cpp)
target_link_libraries(hydestoc-mc PRIVATE hydestoc_rig)
add_executable(hydestoc-sim rig/sim_main.cpp)
target_link_libraries(hydestoc-sim PRIVATE hydestoc_rig)
