<?xml version="1.0"?>
<package format="2">
  <name>locale_fuzz</name>
  <version>0.1.0</version>
  <description>
    libFuzzer targets of every file loader of the stack (worlds, robot descriptions, datasets, locale map
    sets, locale databases, CARMEN logs, MRPT rawlogs, trajectories, the mapper's configuration), built
    with AddressSanitizer and UndefinedBehaviorSanitizer by `make fuzz`. Nothing is built without
    -DLOCALE_FUZZ=ON.
  </description>
  <maintainer email="dev@locale-robotics.example">Locale Robotics developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>locale_core</depend>
  <depend>locale_world</depend>
  <depend>locale_topology</depend>
  <depend>locale_import</depend>
  <depend>locale_mapping</depend>
  <depend>locale_sim</depend>
</package>
