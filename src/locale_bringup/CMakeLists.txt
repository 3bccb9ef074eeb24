cmake_minimum_required(VERSION 3.16)
project(locale_bringup)

find_package(catkin REQUIRED)
# The command-line tools (log_to_maps, build_locale_database, deliver, teach, ...) on the PATH once a
# workspace's setup.bash is sourced.
catkin_add_env_hooks(50.locale_tools SHELLS sh DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/env-hooks)
catkin_package()

install(DIRECTORY launch rviz maps DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
# Tested from the install space: test/scripts/install_space_check.py (ctest install_space).
