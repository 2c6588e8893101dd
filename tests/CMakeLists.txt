add_library(hydestoc_test_main INTERFACE)
target_link_libraries(hydestoc_test_main INTERFACE hydestoc_rig GTest::gtest_main)

function(hydestoc_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hydestoc_test_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

hydestoc_test(sim_tests
  sim/vehicle_physics_test.cpp)

add_subdirectory(bench)
