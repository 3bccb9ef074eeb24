cmake_minimum_required(VERSION 3.16)
project(locale_sim)

# Like locale_core, free of roscpp: catkin only exports it.
find_package(catkin REQUIRED COMPONENTS locale_core locale_world locale_vision)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(yaml-cpp REQUIRED)
find_package(mrpt-maps REQUIRED)
find_package(mrpt-obs REQUIRED)  # sim_drive_logs writes rawlogs

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES locale_sim
  CATKIN_DEPENDS locale_core locale_world locale_vision
)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

add_library(locale_sim
  src/robot_description.cpp
  src/simulator.cpp
  src/exploration.cpp
  src/dataset.cpp
)
target_include_directories(locale_sim PUBLIC include ${catkin_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(locale_sim PUBLIC ${catkin_LIBRARIES} ${OpenCV_LIBS} yaml-cpp pthread)

add_executable(build_dataset tools/build_dataset.cpp)
target_link_libraries(build_dataset locale_sim)
# A simulated drive written as a CARMEN log and an MRPT rawlog, for the import tests.
add_executable(sim_drive_logs tools/sim_drive_logs.cpp)
target_link_libraries(sim_drive_logs locale_sim mrpt::obs)

# Benchmark (make bench), not a test.
add_executable(sim_bench bench/sim_bench.cpp)
target_link_libraries(sim_bench locale_sim mrpt::maps)
add_executable(vision_bench bench/vision_bench.cpp)
target_link_libraries(vision_bench locale_sim ${OpenCV_LIBS})

install(TARGETS locale_sim build_dataset sim_drive_logs sim_bench vision_bench
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(locale_sim_tests
    test/test_default_world.cpp
    test/test_sensors.cpp
    test/test_motion.cpp
    test/test_dataset.cpp
    test/test_laser_and_visits.cpp
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/test)
  target_link_libraries(locale_sim_tests locale_sim ${GTEST_MAIN_LIBRARIES})
  # The small worlds built in code (world_fixtures.h) are locale_world's test fixtures.
  target_include_directories(locale_sim_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../locale_world/test)
  # Issue 5's check of the features on simulated maps: locale_features is a test dependency only.
  find_package(locale_features REQUIRED)
  catkin_add_gtest(locale_sim_feature_tests test/test_features_on_simulated_maps.cpp)
  target_include_directories(locale_sim_feature_tests PRIVATE ${locale_features_INCLUDE_DIRS})
  target_link_libraries(locale_sim_feature_tests locale_sim ${locale_features_LIBRARIES} ${OpenCV_LIBS}
                        ${GTEST_MAIN_LIBRARIES})
  target_compile_definitions(locale_sim_feature_tests PRIVATE
    LOCALE_SIM_MAPS="${CMAKE_CURRENT_SOURCE_DIR}/../locale_bringup/maps")
  target_compile_definitions(locale_sim_tests PRIVATE
    LOCALE_SIM_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/config"
    LOCALE_SIM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/test/data"
    LOCALE_SIM_MAPS="${CMAKE_CURRENT_SOURCE_DIR}/../locale_bringup/maps")
endif()
