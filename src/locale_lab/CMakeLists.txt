cmake_minimum_required(VERSION 3.16)
project(locale_lab)

find_package(catkin REQUIRED COMPONENTS locale_features locale_classify)
catkin_python_setup()
catkin_package()

catkin_install_python(PROGRAMS scripts/locale_lab scripts/lab_bench.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # The cross-checks against scikit-learn and NumPy and the lab command, in the workspace's environment.
  add_test(NAME locale_lab_python
           COMMAND ${CATKIN_ENV} /usr/bin/python3 -m unittest discover -v -s ${CMAKE_CURRENT_SOURCE_DIR}/test -p "test_*.py")
endif()
