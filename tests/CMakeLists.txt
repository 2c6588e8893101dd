add_library(hydestoc_test_main INTERFACE)
target_link_libraries(hydestoc_test_main INTERFACE hydestoc_campaign GTest::gtest_main)

# hydestoc_test(NAME [RIG_LOCK LOCK] SOURCES...): its tests run one at a
# time where they share a rig id (LOCK).
function(hydestoc_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "RIG_LOCK" "")
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE hydestoc_test_main)
  if(arg_RIG_LOCK)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES RESOURCE_LOCK ${arg_RIG_LOCK})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

hydestoc_test(sim_tests
  sim/config_test.cpp
  sim/engine_pulses_test.cpp
  sim/vehicle_physics_test.cpp
  sim/staged_dir_test.cpp)
hydestoc_test(component_tests
  components/arbiter_test.cpp
  components/pid_test.cpp
  components/sensor_wind_test.cpp
  components/side_modulation_test.cpp)
hydestoc_test(campaign_tests
  campaign/campaign_test.cpp
  campaign/drops_csv_test.cpp
  campaign/step_timing_test.cpp)
hydestoc_test(mpc_tests components/mpc_test.cpp)
hydestoc_test(ddpg_tests
  components/ddpg_test.cpp
  components/policy_test.cpp
  components/reward_shaping_test.cpp)
target_link_libraries(ddpg_tests PRIVATE hydestoc_ddpg)
hydestoc_test(trainer_tests tuning/trainer_test.cpp tuning/ga_test.cpp tuning/crossval_test.cpp)
target_link_libraries(trainer_tests PRIVATE hydestoc_ga)
hydestoc_test(pidfit_tests tuning/pidfit_test.cpp)
target_link_libraries(pidfit_tests PRIVATE hydestoc_pidfit)
hydestoc_test(record_tests components/record_test.cpp)
target_link_libraries(record_tests PRIVATE hydestoc_record)
hydestoc_test(study_tests tuning/statistics_test.cpp tuning/switching_study_test.cpp)
target_link_libraries(study_tests PRIVATE hydestoc_study)
hydestoc_test(clock_tests
  clock/campaign_file_test.cpp
  clock/membership_test.cpp
  clock/tick_planner_test.cpp)
target_link_libraries(clock_tests PRIVATE hydestoc_clock)
hydestoc_test(bus_tests components/listener_delivery_test.cpp)
target_link_libraries(bus_tests PRIVATE hydestoc_bus)
# A steady step allocates nothing and takes no page fault (tests/realtime).
# Its allocation counter replaces operator new and malloc for the whole
# binary: it is linked into this test alone.
hydestoc_test(realtime_tests
  realtime/allocation_counter.cpp
  realtime/allocation_counter_test.cpp
  realtime/steady_step_test.cpp)
target_link_libraries(realtime_tests PRIVATE hydestoc_bus hydestoc_ddpg hydestoc_mpc)

add_subdirectory(bench)

# hydestoc_cli_test(NAME SCRIPT): cli.NAME runs tests/cli/SCRIPT_test.sh on
# the build tree.
function(hydestoc_cli_test name script)
  add_test(NAME cli.${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/${script}_test.sh ${PROJECT_BINARY_DIR})
endfunction()
hydestoc_cli_test(bad_arguments_are_refused bad_arguments)
hydestoc_cli_test(report_is_drawn_and_renders report)
hydestoc_cli_test(merge_gives_one_runs_bytes merge)
hydestoc_cli_test(ga_over_mpi_is_the_jobs_search ga_mpi)
hydestoc_cli_test(ga_resumes_after_a_kill ga_resume)
hydestoc_cli_test(train_resumes_after_a_kill train_resume)
hydestoc_cli_test(install_and_deb_find_their_configuration install)
add_test(NAME campaign.old_spellings_still_read
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign/old_spellings_test.sh ${PROJECT_BINARY_DIR})
add_test(NAME cli.ros_messages_are_the_idls
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/ros_messages_test.sh)
hydestoc_cli_test(package_config_embeds_the_rig package)

# The Python module against the tools, with Debian's python3 (its numpy).
if(HYDESTOC_BUILD_PYTHON)
  add_test(NAME python.module_flies_the_tools_bits
    COMMAND ${Python_EXECUTABLE} -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python.module_flies_the_tools_bits PROPERTIES ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;HYDESTOC_MC=$<TARGET_FILE:hydestoc-mc>")
endif()

# Integration tests over real DDS processes (loopback only).
hydestoc_test(wire_tests RIG_LOCK rig206 dds/wire_refusal_test.cpp)
target_link_libraries(wire_tests PRIVATE hydestoc_bus)
target_compile_definitions(wire_tests PRIVATE HYDESTOC_BIN_DIR="${PROJECT_BINARY_DIR}/components")
# An unwelcome process writing under the members' names (integrity_test.sh).
add_executable(hydestoc-test-impostor dds/impostor_main.cpp)
target_link_libraries(hydestoc-test-impostor PRIVATE hydestoc_bus)
# A Fast DDS reader standing in for a ROS 2 node (ros_names_test.sh, which
# fails naming launch/deps.sh where libfastrtps-dev is missing).
find_package(fastrtps CONFIG QUIET)
if(fastrtps_FOUND)
  add_executable(hydestoc-test-fastdds-reader dds/fastdds_reader_main.cpp)
  target_link_libraries(hydestoc-test-fastdds-reader PRIVATE fastrtps fmt::fmt)
endif()
foreach(t matches_local_rig operator_change faults two_rigs guidance_swap second_campaign
    two_clocks security integrity isolated over_rigs two_hosts record_replay ros_names
    source_limit real_time hold)
  add_test(NAME dds.${t} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dds/${t}_test.sh)
  set_tests_properties(dds.${t} PROPERTIES TIMEOUT 240)
endforeach()

# The fuzzers build with clang into build-fuzz/ (tests/fuzz/run_fuzzers.sh);
# alone, so that its compiler does not starve the DDS tests' deadlines.
if(HYDESTOC_FUZZ)
  add_subdirectory(fuzz)
else()
  add_test(NAME fuzz.parsers_and_wire COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzzers.sh)
  set_tests_properties(fuzz.parsers_and_wire PROPERTIES TIMEOUT 1200 RUN_SERIAL TRUE)
endif()

# A law of the tests' own, flown over both rigs (docs/adding-a-law.md).
add_subdirectory(laws/descent)

# The structure: the layer order of the sources (docs/architecture.md).
add_test(NAME structure.layers_go_down
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/structure/layers_test.sh)

# The documentation: links, paths, commands and their flags, the front
# page's cap and headline figures (check_docs.py, and shown failing for a
# broken link, a missing flag and a README over its cap); the results pages'
# structure; the architecture picture's source.
add_test(NAME docs.links_paths_and_commands_hold
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs/docs_test.sh ${PROJECT_BINARY_DIR})
add_test(NAME docs.results_pages_have_their_structure
  COMMAND ${PROJECT_SOURCE_DIR}/launch/study.sh --check)
add_test(NAME docs.architecture_picture_is_the_repositorys
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/docs/make_architecture.py --check)
