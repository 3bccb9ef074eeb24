<?xml version="1.0"?>
<package format="2">
  <name>locale_vision</name>
  <version>0.1.0</version>
  <description>
    ROS-free motion vision (thesis sections 3.2.3 and 3.2.4): epipolar-plane images from side- and
    forward-looking cameras, edge traces, and the points they locate for a vision HIMM grid.
  </description>
  <maintainer email="dev@locale-robotics.example">Locale Robotics developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>libopencv-dev</depend>
  <test_depend>gtest</test_depend>
</package>
