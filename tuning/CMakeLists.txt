# Offline tools: they link the simulation and the component logic in
# process, never DDS.
add_executable(hydestoc-policy policy_main.cpp)
target_link_libraries(hydestoc-policy PRIVATE hydestoc_ddpg hydestoc_tool)
