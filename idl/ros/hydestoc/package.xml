<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<!-- The rig's types as a ROS 2 interface package: build it in a ROS 2
     workspace (colcon build), then `ros2 topic echo /hydestoc/vehicle_state`
     reads a rig run under HYDESTOC_ROS_NAMES=1. msg/ is made from
     idl/lander.idl by idl/ros/make_msgs.py (a test checks they agree). -->
<package format="3">
  <name>hydestoc</name>
  <version>0.1.0</version>
  <description>Messages of the hydestoc landing-guidance rig</description>
  <maintainer email="hydestoc@localhost">hydestoc</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>
  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>
  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
