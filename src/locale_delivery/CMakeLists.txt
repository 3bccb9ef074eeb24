cmake_minimum_required(VERSION 3.16)
project(locale_delivery)

find_package(catkin REQUIRED)
catkin_python_setup()
catkin_package()

catkin_install_python(PROGRAMS scripts/delivery_planner scripts/deliver scripts/delivery_bench.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # The corridor tracker, doorway detector, route geometry and room loop, free of ROS.
  add_test(NAME locale_delivery_python
           COMMAND ${CATKIN_ENV} /usr/bin/python3 -m unittest discover -v -s ${CMAKE_CURRENT_SOURCE_DIR}/test -p "test_*.py")
endif()
