<?xml version="1.0"?>
<package format="2">
  <name>locale_topology</name>
  <version>0.1.0</version>
  <description>
    ROS-free topological locale graph: the locale database (doors and rooms, their frames, training
    patterns and relations) in a versioned file written atomically, and the discrete Bayes filter over
    its locales that turns motion and recognitions into a belief (thesis sections 2.2, 2.3, 6.3).
  </description>
  <maintainer email="dev@locale-robotics.example">Locale Robotics developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>locale_core</depend>
  <depend>yaml-cpp</depend>
  <test_depend>gtest</test_depend>
</package>
