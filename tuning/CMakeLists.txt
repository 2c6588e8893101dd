# Offline tools: they link the simulation and the component logic in
# process, never DDS. Each family in its folder; every tool lands in
# build/tuning, where launch/common.sh and the tests run them.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_subdirectory(training)
add_subdirectory(ga)
add_subdirectory(pidfit)
add_subdirectory(study)
add_subdirectory(report)

if(HYDESTOC_BUILD_PYTHON)
  add_subdirectory(python)
endif()
