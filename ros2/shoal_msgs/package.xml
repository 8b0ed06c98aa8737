<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>shoal_msgs</name>
  <version>0.1.0</version>
  <description>The wire messages of shoal (world, agents, observer) as a ROS 2 interface package, field for field the same CDR layout as shoal's IDL, so ROS 2 tools can echo and record a shoal run.</description>
  <maintainer email="shoal@localhost">shoal</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>
  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>

  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
