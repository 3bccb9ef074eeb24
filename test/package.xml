<?xml version="1.0"?>
<package format="2">
  <name>locale_integration_tests</name>
  <version>0.1.0</version>
  <description>
    Integration tests of the stack: rostests that start real nodes with a real master and check
    what they publish, count and save.
  </description>
  <maintainer email="dev@locale-robotics.example">Locale Robotics developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <test_depend>rostest</test_depend>
  <test_depend>diagnostic_msgs</test_depend>
  <test_depend>dynamic_reconfigure</test_depend>
  <test_depend>locale_test_support</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>locale_mapping</test_depend>
  <test_depend>locale_msgs</test_depend>
  <test_depend>locale_world</test_depend>
  <test_depend>locale_sim</test_depend>
  <test_depend>locale_sim_ros</test_depend>
  <test_depend>locale_manager</test_depend>
  <test_depend>locale_localization</test_depend>
  <test_depend>locale_delivery</test_depend>
  <test_depend>locale_bringup</test_depend>
  <test_depend>locale_teach</test_depend>
  <test_depend>locale_import</test_depend>
  <test_depend>rosbag</test_depend>
  <test_depend>actionlib</test_depend>
  <test_depend>tf2_ros</test_depend>
  <test_depend>python3-yaml</test_depend>
  <test_depend>python3-pil</test_depend>
  <test_depend>geometry_msgs</test_depend>
  <test_depend>nav_msgs</test_depend>
  <test_depend>sensor_msgs</test_depend>
  <test_depend>std_msgs</test_depend>
  <test_depend>std_srvs</test_depend>
  <test_depend>tf2_msgs</test_depend>
  <test_depend>visualization_msgs</test_depend>
  <test_depend>locale_lab</test_depend>
  <test_depend>python3-numpy</test_depend>
  <test_depend>python3-opencv</test_depend>
  <test_depend>python3-rospkg</test_depend>
</package>
