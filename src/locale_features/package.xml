<?xml version="1.0"?>
<package format="2">
  <name>locale_features</name>
  <version>0.1.0</version>
  <description>
    ROS-free locale features (thesis chapter 4): certainty-weighted moments, Hu's invariants and the
    Table 4.1 feature vector of a locale's sensor maps, and the dataset-to-CSV command.
  </description>
  <maintainer email="dev@locale-robotics.example">Locale Robotics developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>locale_core</depend>
  <depend>libopencv-dev</depend>
  <depend>libfftw3</depend>
  <build_depend>pkg-config</build_depend>
  <test_depend>gtest</test_depend>
</package>
