<?xml version="1.0"?>
<package format="2">
  <name>locale_bringup</name>
  <version>0.1.0</version>
  <description>
    Bringup of the coarse-level localization stack: the launch files (the simulated building, a real robot,
    the delivery bench, mapping demos), the rviz configurations and the built-in building's maps (the default
    world and its locale graph), installed with the stack.
  </description>
  <maintainer email="dev@locale-robotics.example">Locale Robotics developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>xterm</exec_depend>
  <exec_depend>locale_sim</exec_depend>
  <exec_depend>locale_sim_ros</exec_depend>
  <exec_depend>locale_mapping</exec_depend>
  <exec_depend>locale_manager</exec_depend>
  <exec_depend>locale_localization</exec_depend>
  <exec_depend>locale_delivery</exec_depend>
  <exec_depend>locale_teach</exec_depend>
</package>
