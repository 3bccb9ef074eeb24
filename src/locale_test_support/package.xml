<?xml version="1.0"?>
<package format="2">
  <name>locale_test_support</name>
  <version>0.1.0</version>
  <description>
    What the rostests of the stack share: waiting for a condition with a deadline, starting a node with
    its private parameters and reading what it printed, finding a package's executable, and synthetic
    camera images.
  </description>
  <maintainer email="dev@locale-robotics.example">Locale Robotics developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>roslib</exec_depend>
  <exec_depend>python3-rospkg</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
</package>
