<?xml version="1.0"?>
<package format="2">
  <name>locale_localization</name>
  <version>0.1.0</version>
  <description>
    Coarse-level localization: the Bayes-weighted locale classifier. A ROS-free recogniser (the lab's best
    pipeline, aligned map matching, with unknown-locale rejection) and the locale_localizer node, which
    weights its recognitions by the topological prior and publishes the belief over all locales and the
    recognised locale's frame under odom.
  </description>
  <maintainer email="dev@locale-robotics.example">Locale Robotics developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>diagnostic_updater</depend>
  <depend>dynamic_reconfigure</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>std_srvs</depend>
  <depend>visualization_msgs</depend>
  <depend>locale_msgs</depend>
  <depend>locale_core</depend>
  <depend>locale_features</depend>
  <depend>locale_topology</depend>
  <depend>locale_manager</depend>
  <depend>locale_mapping</depend>
  <depend>locale_classify</depend>
  <!-- nanoflann (the candidate stage's k-d tree) comes with MRPT's math headers -->
  <build_depend>mrpt</build_depend>
  <test_depend>gtest</test_depend>
</package>
