# DDPG training on the local rig (hydestoc-train), the trainer's pass rate
# on the point mass (hydestoc-learncheck) and a policy's file
# (hydestoc-policy).
add_library(hydestoc_training STATIC
  checkpoint.cpp
  landing_env.cpp
  learning_check.cpp
  point_mass_env.cpp
  trainer.cpp)
target_link_libraries(hydestoc_training PUBLIC hydestoc_campaign hydestoc_ddpg)
# Recorded in every policy it trains: a policy's bits depend on the build.
target_compile_definitions(hydestoc_training PRIVATE HYDESTOC_BUILD="${HYDESTOC_BUILD_DESCRIPTION}")
# The hyper-parameter flags of every tool that trains.
add_library(hydestoc_trainer_options STATIC trainer_options.cpp)
target_link_libraries(hydestoc_trainer_options PUBLIC hydestoc_training hydestoc_tool)

add_executable(hydestoc-train train_main.cpp)
target_link_libraries(hydestoc-train PRIVATE hydestoc_trainer_options)
add_executable(hydestoc-learncheck learncheck_main.cpp)
target_link_libraries(hydestoc-learncheck PRIVATE hydestoc_trainer_options)
add_executable(hydestoc-policy policy_main.cpp)
target_link_libraries(hydestoc-policy PRIVATE hydestoc_ddpg hydestoc_tool)
