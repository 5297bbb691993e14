<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>twinhull_ros</name>
  <version>0.1.0</version>
  <description>
    Onboard seakeeping predictions for twin-hull ships: 2D strip theory with the
    hydrodynamic interaction between the demihulls (after Ohkusu and Takaki) gives RAOs and
    bridge loads offline; the predictor node turns a measured sea state and the ship's speed
    and heading into predicted motions, accelerations, loads and warnings.
  </description>
  <maintainer email="twinhull-ros@example.org">The twinhull_ros developers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>

  <test_depend>ament_flake8</test_depend>
  <test_depend>ament_pep257</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>rosgraph_msgs</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
