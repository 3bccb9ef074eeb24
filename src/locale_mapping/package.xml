<?xml version="1.0"?>
<package format="2">
  <name>locale_mapping</name>
  <version>0.1.0</version>
  <description>
    HIMM grid mapping on ROS 1: the himm_mapper node builds one histogram grid per sensor plugin
    (sonar ring, IR proximity detectors, bumpers), placed with tf2, publishes them as
    nav_msgs/OccupancyGrid and saves a locale's sensor maps.
  </description>
  <maintainer email="dev@locale-robotics.example">Locale Robotics developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>locale_core</depend>
  <depend>locale_msgs</depend>
  <depend>locale_vision</depend>
  <depend>locale_features</depend>
  <build_depend>locale_import</build_depend>
  <exec_depend>locale_import</exec_depend>
  <depend>roscpp</depend>
  <depend>pluginlib</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>cv_bridge</depend>
  <depend>image_transport</depend>
  <depend>diagnostic_updater</depend>
  <depend>dynamic_reconfigure</depend>
  <depend>std_srvs</depend>
  <depend>tf2_msgs</depend>
  <depend>rosbag</depend>
  <depend>roslib</depend>
  <depend>yaml-cpp</depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>rviz</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>diagnostic_msgs</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>locale_test_support</test_depend>
  <test_depend>python3-numpy</test_depend>
  <test_depend>python3-pil</test_depend>
  <test_depend>python3-yaml</test_depend>

  <export>
    <locale_mapping plugin="${prefix}/sensor_plugins.xml"/>
  </export>
</package>
