<?xml version="1.0"?>
<package format="2">
  <name>locale_sim_ros</name>
  <version>0.1.0</version>
  <description>
    The simulated ROME robot on ROS 1: the rome_simulator node (simulated time, odometry, tf, sonar,
    IR, bumpers, cameras, cmd_vel) and the keyboard teleoperation program in the spirit of the
    thesis's ROME Cartographer.
  </description>
  <maintainer email="dev@locale-robotics.example">Locale Robotics developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>locale_world</depend>
  <depend>locale_sim</depend>
  <depend>locale_msgs</depend>
  <depend>roscpp</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>visualization_msgs</depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>locale_mapping</exec_depend>
  <exec_depend>xterm</exec_depend>  <!-- the teleop's terminal in the demo launch files -->
  <test_depend>rostest</test_depend>
</package>
