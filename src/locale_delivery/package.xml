<?xml version="1.0"?>
<package format="2">
  <name>locale_delivery</name>
  <version>0.1.0</version>
  <description>
    The delivery-task planner (thesis section 2.3): an actionlib server that delivers to a room by
    planning on the locale graph, driving along the corridor on odometry and sonar, recognising the
    doors on the way, entering the target's door and verifying the room by recognition.
  </description>
  <maintainer email="dev@locale-robotics.example">Locale Robotics developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>actionlib</exec_depend>
  <exec_depend>locale_msgs</exec_depend>
  <exec_depend>locale_world</exec_depend>
  <exec_depend>locale_manager</exec_depend>
  <exec_depend>locale_localization</exec_depend>
  <exec_depend>locale_mapping</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>diagnostic_updater</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
</package>
