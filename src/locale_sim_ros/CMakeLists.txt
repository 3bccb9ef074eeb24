cmake_minimum_required(VERSION 3.16)
project(locale_sim_ros)

set(CATKIN_DEPS roscpp tf2 tf2_ros geometry_msgs nav_msgs sensor_msgs std_msgs std_srvs rosgraph_msgs visualization_msgs
                locale_msgs locale_world locale_sim)
find_package(catkin REQUIRED COMPONENTS ${CATKIN_DEPS})
catkin_package(CATKIN_DEPENDS ${CATKIN_DEPS})

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)
include_directories(include ${catkin_INCLUDE_DIRS})

add_executable(rome_simulator src/simulator_main.cpp src/simulator_node.cpp)
target_link_libraries(rome_simulator ${catkin_LIBRARIES})
add_dependencies(rome_simulator ${catkin_EXPORTED_TARGETS})

catkin_install_python(PROGRAMS scripts/rome_teleop.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS rome_simulator RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
