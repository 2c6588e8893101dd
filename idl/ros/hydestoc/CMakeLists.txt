# A ROS 2 interface package (colcon, in a ROS 2 workspace), not part of
# hydestoc's own build: the messages of the rig (package.xml).
cmake_minimum_required(VERSION 3.8)
project(hydestoc)
find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
file(GLOB messages RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} msg/*.msg)
rosidl_generate_interfaces(${PROJECT_NAME} ${messages})
ament_package()
