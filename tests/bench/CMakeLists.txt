add_executable(hydestoc-bench-model model_bench.cpp)
target_link_libraries(hydestoc-bench-model PRIVATE hydestoc_campaign benchmark::benchmark)

add_executable(hydestoc-bench-ddpg ddpg_bench.cpp)
target_link_libraries(hydestoc-bench-ddpg PRIVATE hydestoc_training benchmark::benchmark)

add_executable(hydestoc-bench-mpc mpc_bench.cpp)
target_link_libraries(hydestoc-bench-mpc PRIVATE hydestoc_campaign)

add_custom_target(bench
  COMMAND hydestoc-bench-model
  COMMAND hydestoc-bench-ddpg
  COMMAND hydestoc-bench-mpc
  DEPENDS hydestoc-bench-model hydestoc-bench-ddpg hydestoc-bench-mpc
  USES_TERMINAL
  COMMENT "Benchmarks: the vehicle model, the local rig, the DDPG agent and the MPC's solves")

add_executable(hydestoc-bench-relay relay_main.cpp)
target_link_libraries(hydestoc-bench-relay PRIVATE hydestoc_bus)

add_custom_target(bench-dds
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dds_bench.sh 20 3
  DEPENDS hydestoc-bench-relay hydestoc-clock hydestoc-dynamics hydestoc-sensor hydestoc-wind
          hydestoc-pid hydestoc-arbiter
  USES_TERMINAL
  COMMENT "Benchmark: lockstep rate of the DDS rig against a bare chain")
