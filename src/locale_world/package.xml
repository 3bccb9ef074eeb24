<?xml version="1.0"?>
<package format="2">
  <name>locale_world</name>
  <version>0.1.0</version>
  <description>
    The building model, free of ROS: surfaces with the attributes sensors need, rooms, doorways and the
    thesis's locales with their frames; the versioned YAML world format, floor-plan images to worlds
    (image_to_world), and one Python reader of world files.
  </description>
  <maintainer email="dev@locale-robotics.example">Locale Robotics developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>locale_core</depend>
  <depend>libopencv-dev</depend>
  <depend>yaml-cpp</depend>
  <exec_depend>python3-yaml</exec_depend>
  <test_depend>gtest</test_depend>
</package>
