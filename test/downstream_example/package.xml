<?xml version="1.0"?>
<package format="2">
  <name>locale_downstream_example</name>
  <version>0.1.0</version>
  <description>
    A package of another workspace that builds against locale_core and locale_features as a user's
    would: the downstream_build test builds it in a workspace of its own, overlaying this one.
  </description>
  <maintainer email="dev@locale-robotics.example">Locale Robotics developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>locale_core</depend>
  <depend>locale_features</depend>
</package>
