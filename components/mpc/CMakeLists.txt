# The MPC guidance: planning on Ceres; hydestoc-mpc, its DDS node.
add_library(hydestoc_mpc STATIC
  disturbance_estimate.cpp
  mpc_config.cpp
  mpc_guidance.cpp
  mpc_source.cpp
  plan_model.cpp)
target_link_libraries(hydestoc_mpc PUBLIC hydestoc_guidance Ceres::ceres)

add_executable(hydestoc-mpc main.cpp)
target_link_libraries(hydestoc-mpc PRIVATE hydestoc_bus hydestoc_mpc)
