cmake_minimum_required(VERSION 3.16)
project(locale_downstream_example)

# Nothing but what the two packages export: no find_package of OpenCV, Eigen or MRPT here.
find_package(catkin REQUIRED COMPONENTS locale_core locale_features)
catkin_package()

set(CMAKE_CXX_STANDARD 17)
add_executable(grid_moments src/grid_moments.cpp)
target_include_directories(grid_moments PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(grid_moments ${catkin_LIBRARIES})
