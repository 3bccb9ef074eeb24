<?xml version="1.0"?>
<package format="2">
  <name>locale_import</name>
  <version>0.1.0</version>
  <description>
    Real robot data in, free of ROS: log readers (CARMEN so far) and the replay of their laser scans
    through the HIMM sensor models the mapper's plugins run live, into locale map sets.
  </description>
  <maintainer email="dev@locale-robotics.example">Locale Robotics developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>locale_core</depend>
  <depend>locale_world</depend>
  <depend>locale_features</depend>  <!-- revisit_bench's matchers -->
  <depend>libopencv-dev</depend>  <!-- keypoints of the laser's echoes (scan_keypoints.h) -->
  <depend>mrpt</depend>
  <depend>yaml-cpp</depend>
  <test_depend>gtest</test_depend>
</package>
