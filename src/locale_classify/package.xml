<?xml version="1.0"?>
<package format="2">
  <name>locale_classify</name>
  <version>0.1.0</version>
  <description>
    ROS-free locale classification (thesis chapter 5): normalisation, k-NN, minimum Mahalanobis
    distance and leave-one-out error estimation.
  </description>
  <maintainer email="dev@locale-robotics.example">Locale Robotics developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>eigen</depend>
  <depend>locale_core</depend>
  <test_depend>gtest</test_depend>
</package>
