<?xml version="1.0"?>
<package format="2">
  <name>locale_lab</name>
  <version>0.1.0</version>
  <description>
    The locale classification lab (thesis chapter 5): from a dataset of locale map sets, the thesis's
    pipelines and ours, forward selection, leave-one-out and bootstrap error estimates, unknown-locale
    rejection, and the report (Markdown, JSON, figures). Python on the C++ core's binding.
  </description>
  <maintainer email="dev@locale-robotics.example">Locale Robotics developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>locale_core</depend>
  <depend>locale_features</depend>
  <depend>locale_classify</depend>
  <depend>locale_world</depend>
  <build_depend>pybind11-dev</build_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-sklearn</exec_depend>  <!-- lab_bench.py's peer -->
  <test_depend>python3-opencv</test_depend>
  <test_depend>locale_sim</test_depend>
  <test_depend>locale_import</test_depend>
  <test_depend>locale_manager</test_depend>
  <test_depend>locale_test_support</test_depend>
</package>
