# The descent test law (docs/adding-a-law.md): its library, its node, and
# hydestoc-mc and hydestoc-clock built with it in their registry, to fly it
# over both rigs. For the tests only: nothing here is installed, so the
# shipped tools' --help and refusals do not know it.
add_library(hydestoc_descent STATIC descent.cpp descent_source.cpp)
target_link_libraries(hydestoc_descent PUBLIC hydestoc_guidance)
add_executable(hydestoc-descent main.cpp)
target_link_libraries(hydestoc-descent PRIVATE hydestoc_bus hydestoc_descent)

hydestoc_source_registry(hydestoc_registry_with_descent OBJECT
  LAWS ${hydestoc_guidance_sources} descent)
add_executable(hydestoc-test-mc ${PROJECT_SOURCE_DIR}/components/campaign/mc_main.cpp)
target_link_libraries(hydestoc-test-mc PRIVATE hydestoc_registry_with_descent hydestoc_campaign)
add_executable(hydestoc-test-clock ${PROJECT_SOURCE_DIR}/components/clock/main.cpp)
target_link_libraries(hydestoc-test-clock PRIVATE hydestoc_registry_with_descent hydestoc_clock)

add_test(NAME laws.descent_flies_both_rigs
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/descent_test.sh ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(laws.descent_flies_both_rigs PROPERTIES TIMEOUT 240)
