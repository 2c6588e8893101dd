add_executable(hydestoc-bench-model model_bench.cpp)
target_link_libraries(hydestoc-bench-model PRIVATE hydestoc_rig benchmark::benchmark)

add_custom_target(bench
  COMMAND hydestoc-bench-model
  DEPENDS hydestoc-bench-model
  USES_TERMINAL
  COMMENT "Benchmarks: the vehicle model and the local rig")
