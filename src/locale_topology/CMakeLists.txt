cmake_minimum_required(VERSION 3.16)
project(locale_topology)

# Free of roscpp, like locale_core.
find_package(catkin REQUIRED COMPONENTS locale_core)
find_package(yaml-cpp REQUIRED)

catkin_package(INCLUDE_DIRS include LIBRARIES locale_topology CATKIN_DEPENDS locale_core)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

add_library(locale_topology src/locale_database.cpp src/database_file.cpp src/belief_filter.cpp src/route_planner.cpp)
target_include_directories(locale_topology PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(locale_topology PUBLIC ${catkin_LIBRARIES} yaml-cpp)

install(TARGETS locale_topology
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(locale_topology_tests test/test_locale_database.cpp test/test_database_file.cpp test/test_belief_filter.cpp
    test/test_route_planner.cpp)
  target_link_libraries(locale_topology_tests locale_topology ${GTEST_MAIN_LIBRARIES})
endif()
