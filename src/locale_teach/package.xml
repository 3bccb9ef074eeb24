<?xml version="1.0"?>
<package format="2">
  <name>locale_teach</name>
  <version>0.1.0</version>
  <description>
    Teaching a building live: the locale_teacher node fixes a locale's frame from where the robot stands in
    its doorway (or a pose placed in rviz), has the HIMM mapper map it in that frame, saves the maps as a
    training map set and adds the locale to the database through the locale manager (the localizer
    retrains); the teach command calls its two steps.
  </description>
  <maintainer email="dev@locale-robotics.example">Locale Robotics developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>locale_msgs</exec_depend>
  <exec_depend>locale_mapping</exec_depend>
  <exec_depend>locale_manager</exec_depend>
  <exec_depend>locale_delivery</exec_depend>
</package>
