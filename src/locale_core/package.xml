<?xml version="1.0"?>
<package format="2">
  <name>locale_core</name>
  <version>0.1.0</version>
  <description>
    The ROS-free core of the coarse-level localization stack: HIMM histogram grids, one sensor
    model per sensor type, locale map files, and the grid as an MRPT metric map.
  </description>
  <maintainer email="dev@locale-robotics.example">Locale Robotics developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>eigen</depend>
  <depend>libopencv-dev</depend>
  <depend>yaml-cpp</depend>
  <depend>mrpt</depend>
  <test_depend>gtest</test_depend>
</package>
