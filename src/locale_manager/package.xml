<?xml version="1.0"?>
<package format="2">
  <name>locale_manager</name>
  <version>0.1.0</version>
  <description>
    The locale manager node: serves the locale database of locale_topology (add, remove, rename, retrain,
    relate, query, reload), saves every edit atomically, and publishes the topological graph as a message
    and as rviz markers. Also build_locale_database, which builds the database of a simulated building.
  </description>
  <maintainer email="dev@locale-robotics.example">Locale Robotics developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>std_srvs</depend>
  <depend>visualization_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>locale_msgs</depend>
  <depend>locale_topology</depend>
  <depend>locale_world</depend>
  <depend>locale_import</depend>
</package>
