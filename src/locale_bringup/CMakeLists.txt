cmake_minimum_required(VERSION 3.16)
project(locale_bringup)

find_package(catkin REQUIRED)
catkin_package()

install(DIRECTORY launch rviz maps DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
# Tested from the install space: test/scripts/install_space_check.py (ctest install_space).
