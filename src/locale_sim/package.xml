<?xml version="1.0"?>
<package format="2">
  <name>locale_sim</name>
  <version>0.1.0</version>
  <description>
    The ROS-free simulator core: worlds (versioned YAML, or occupancy and room-label images), a
    ROME-like robot with drifting odometry, sonar ring, IR detectors, bumpers and cameras,
    scripted exploration, and the thesis dataset builder.
  </description>
  <maintainer email="dev@locale-robotics.example">Locale Robotics developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>locale_core</depend>
  <depend>locale_world</depend>
  <depend>locale_vision</depend>
  <depend>libopencv-dev</depend>
  <depend>yaml-cpp</depend>
  <depend>mrpt</depend>
  <test_depend>gtest</test_depend>
  <test_depend>locale_features</test_depend>
</package>
