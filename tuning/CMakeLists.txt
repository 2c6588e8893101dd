# Offline tools: they link the simulation and the component logic in
# process, never DDS.
add_executable(hydestoc-policy policy_main.cpp)
target_link_libraries(hydestoc-policy PRIVATE hydestoc_ddpg hydestoc_tool)

add_library(hydestoc_training STATIC checkpoint.cpp landing_env.cpp trainer.cpp)
target_link_libraries(hydestoc_training PUBLIC hydestoc_rig hydestoc_ddpg)
add_executable(hydestoc-train train_main.cpp)
target_link_libraries(hydestoc-train PRIVATE hydestoc_training)
