add_library(hydestoc_base STATIC
  base/config_dir.cpp
  base/config_reader.cpp
  base/csv_table.cpp
  base/duration_text.cpp
  base/eigen_blocking.cpp
  base/parallel_for.cpp
  base/plain_name.cpp
  base/gnuplot.cpp
  base/logging.cpp
  base/rng.cpp
  base/staged_dir.cpp)
target_include_directories(hydestoc_base PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/hydestoc>)
target_link_libraries(hydestoc_base PUBLIC yaml-cpp spdlog::spdlog Eigen3::Eigen)
set_property(SOURCE base/config_dir.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  HYDESTOC_SOURCE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")

# The frame of every executable (command line, logging, exit codes).
add_library(hydestoc_tool STATIC base/tool_main.cpp)
target_link_libraries(hydestoc_tool PUBLIC hydestoc_base CLI11::CLI11)
target_compile_definitions(hydestoc_tool PRIVATE HYDESTOC_VERSION="${PROJECT_VERSION}"
  HYDESTOC_BUILD="${HYDESTOC_BUILD_DESCRIPTION}")

add_library(hydestoc_vehicle STATIC
  actuators.cpp
  engine_pulses.cpp
  mass_properties.cpp
  vehicle_config.cpp)
target_link_libraries(hydestoc_vehicle PUBLIC hydestoc_base)

# The only code that sees Simbody's headers: C++17 (see simbody_debian).
add_library(hydestoc_simbody_model STATIC vehicle_model.cpp)
set_target_properties(hydestoc_simbody_model PROPERTIES CXX_STANDARD 17)
target_link_libraries(hydestoc_simbody_model PUBLIC hydestoc_vehicle PRIVATE simbody_debian)

add_library(hydestoc_sim STATIC
  episode_monitor.cpp
  episode_rules.cpp episode_result.cpp
  fitness.cpp
  scenario.cpp)
target_link_libraries(hydestoc_sim PUBLIC hydestoc_simbody_model)
