# libFuzzer targets (HYDESTOC_FUZZ=ON, clang; tests/fuzz/run_fuzzers.sh
# configures and runs them): one per file parser and one for the wire
# conversion, and one for a recording's samples.
set(yaml_parsers
  vehicle "hydestoc::parse_vehicle_config"
  scenarios "hydestoc::parse_scenario_file"
  gains "hydestoc::parse_pid_gains"
  mpc "hydestoc::parse_mpc_config"
  rsf "hydestoc::parse_reward_shaping")
add_custom_target(fuzzers)
while(yaml_parsers)
  list(POP_FRONT yaml_parsers name parse)
  add_executable(fuzz-${name} yaml_parser_fuzz.cpp)
  target_compile_definitions(fuzz-${name} PRIVATE HYDESTOC_FUZZ_PARSER=${parse})
  target_link_libraries(fuzz-${name} PRIVATE hydestoc_components hydestoc_ddpg hydestoc_mpc)
  add_dependencies(fuzzers fuzz-${name})
endwhile()
add_executable(fuzz-policy policy_fuzz.cpp)
target_link_libraries(fuzz-policy PRIVATE hydestoc_ddpg)
add_executable(fuzz-wire wire_fuzz.cpp)
target_link_libraries(fuzz-wire PRIVATE hydestoc_bus)
add_executable(fuzz-recording recording_fuzz.cpp
  ${PROJECT_SOURCE_DIR}/components/record/cdr_reader.cpp
  ${PROJECT_SOURCE_DIR}/components/record/wire_decode.cpp)
target_link_libraries(fuzz-recording PRIVATE hydestoc_bus)
add_dependencies(fuzzers fuzz-policy fuzz-wire fuzz-recording)
foreach(t vehicle scenarios gains mpc rsf policy wire recording)
  target_link_options(fuzz-${t} PRIVATE -fsanitize=fuzzer)
endforeach()
