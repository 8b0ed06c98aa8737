# A ROS 2 interface package (build it in a colcon workspace on a ROS 2 machine;
# shoal's own build does not include it). Each msg/*.msg mirrors one struct of
# shoal's idl/*.idl field for field; IDL enums are uint32 fields with constants,
# which is how an IDL enum travels in CDR (4 bytes).
cmake_minimum_required(VERSION 3.8)
project(shoal_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  msg/Arena.msg
  msg/Pose.msg
  msg/SensedRobot.msg
  msg/SensedObstacle.msg
  msg/SensedThreat.msg
  msg/SensorView.msg
  msg/Command.msg
  msg/RobotState.msg
  msg/ObstaclePosition.msg
  msg/WorldEvent.msg
  msg/WorldState.msg
  msg/Vec2.msg
  msg/ObstacleInfo.msg
  msg/ThreatInfo.msg
  msg/RunInfo.msg
  msg/RunEnd.msg
  msg/DebugFrame.msg
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
