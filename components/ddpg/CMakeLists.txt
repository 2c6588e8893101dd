# DDPG: the agent's building blocks (also the trainer's), the policy and its
# guidance source; hydestoc-ddpg, its DDS node.
add_library(hydestoc_ddpg STATIC
  adam.cpp
  agent.cpp
  ddpg_source.cpp
  mlp.cpp
  n_step_window.cpp
  ou_noise.cpp
  policy.cpp
  replay_buffer.cpp
  reward_shaping.cpp)
target_link_libraries(hydestoc_ddpg PUBLIC hydestoc_guidance Eigen3::Eigen nlohmann_json::nlohmann_json)

add_executable(hydestoc-ddpg main.cpp)
target_link_libraries(hydestoc-ddpg PRIVATE hydestoc_bus hydestoc_ddpg)
