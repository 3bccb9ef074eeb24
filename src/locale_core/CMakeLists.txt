cmake_minimum_required(VERSION 3.16)
project(locale_core)

# The core stays free of roscpp: catkin only exports it to the other packages.
find_package(catkin REQUIRED)
# What packages built against it find (OpenCV, Eigen, MRPT, yaml-cpp) and the LOCALE_SANITIZE option.
include(cmake/locale_core-extras.cmake)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES locale_core
  CFG_EXTRAS locale_core-extras.cmake  # OpenCV, Eigen, MRPT and yaml-cpp for packages built against it
)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

add_library(locale_core
  src/himm_grid.cpp
  src/sensor_models.cpp
  src/reading_checks.cpp
  src/occupancy_values.cpp
  src/atomic_file.cpp
  src/csv.cpp
  src/dataset_index.cpp
  src/locale_map_io.cpp
  src/grid_builder.cpp
  src/himm_metric_map.cpp
)
target_include_directories(locale_core PUBLIC include ${EIGEN3_INCLUDE_DIR} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(locale_core PUBLIC mrpt::maps mrpt::obs ${OpenCV_LIBS} yaml-cpp)
# The MRPT map registry is filled by a static initialiser in this library: keep it linked even
# where a program names no symbol of it.
target_link_options(locale_core INTERFACE "LINKER:--no-as-needed")

# Benchmark (make bench), not a test.
add_executable(himm_insert_bench bench/himm_insert_bench.cpp)
target_link_libraries(himm_insert_bench locale_core mrpt::maps)

install(TARGETS locale_core himm_insert_bench
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(locale_core_tests
    test/test_himm_grid.cpp
    test/test_sensor_models.cpp
    test/test_reading_checks.cpp
    test/test_occupancy_values.cpp
    test/test_locale_map_io.cpp
    test/test_himm_metric_map.cpp
    test/test_grid_builder.cpp
    test/test_csv.cpp
    test/test_pose2d.cpp
    test/test_atomic_file.cpp
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/test)
  target_link_libraries(locale_core_tests locale_core ${GTEST_MAIN_LIBRARIES})
  target_compile_definitions(locale_core_tests PRIVATE LOCALE_CORE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/test/data")
endif()
