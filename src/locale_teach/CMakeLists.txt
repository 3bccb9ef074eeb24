cmake_minimum_required(VERSION 3.16)
project(locale_teach)

find_package(catkin REQUIRED)
catkin_python_setup()
catkin_package()

catkin_install_python(PROGRAMS scripts/locale_teacher scripts/teach DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # The teaching geometry, free of ROS; the node with a real master: locale_integration_tests' teach_building.test.
  add_test(NAME locale_teach_python
           COMMAND ${CATKIN_ENV} /usr/bin/python3 -m unittest discover -v -s ${CMAKE_CURRENT_SOURCE_DIR}/test -p "test_*.py")
endif()
