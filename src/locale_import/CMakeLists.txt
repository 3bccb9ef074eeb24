cmake_minimum_required(VERSION 3.16)
project(locale_import)

# Free of roscpp, like locale_core: logs are replayed through the same sensor models the nodes run.
find_package(catkin REQUIRED COMPONENTS locale_core locale_world)
find_package(mrpt-obs REQUIRED)  # rawlogs: MRPT's own reader and observation classes
find_package(yaml-cpp REQUIRED)  # the locales of a drive
find_package(locale_features REQUIRED)  # the revisit benchmark's matchers (not the library's)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs features2d calib3d)  # keypoints; the bench's plot

catkin_package(INCLUDE_DIRS include LIBRARIES locale_import CATKIN_DEPENDS locale_core locale_world)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

add_library(locale_import src/carmen_log.cpp src/scan_replay.cpp src/rawlog_replay.cpp src/trajectory_file.cpp
            src/visits.cpp src/revisits.cpp src/scan_keypoints.cpp)
target_include_directories(locale_import PUBLIC include ${catkin_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(locale_import PUBLIC ${catkin_LIBRARIES} mrpt::obs yaml-cpp ${OpenCV_LIBS})

add_executable(log_to_maps src/log_to_maps.cpp)
target_link_libraries(log_to_maps locale_import)

add_executable(revisit_bench bench/revisit_bench.cpp)
target_include_directories(revisit_bench PRIVATE ${locale_features_INCLUDE_DIRS})
target_link_libraries(revisit_bench locale_import ${locale_features_LIBRARIES} ${OpenCV_LIBS})

install(TARGETS locale_import log_to_maps revisit_bench
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(locale_import_tests test/test_carmen_log.cpp test/test_scan_replay.cpp
    test/test_rawlog_replay.cpp test/test_visits.cpp test/test_revisits.cpp test/test_scan_keypoints.cpp)
  target_link_libraries(locale_import_tests locale_import ${GTEST_MAIN_LIBRARIES})
  target_compile_definitions(locale_import_tests PRIVATE
    LOCALE_IMPORT_TEST_WORLD="${CMAKE_CURRENT_SOURCE_DIR}/../locale_bringup/maps/eb_floor3.world.yaml"
    LOCALE_IMPORT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/test/data")
  # The command end to end (ctest runs it with the gtests).
  add_test(NAME log_to_maps_command
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test/test_log_to_maps.sh $<TARGET_FILE:log_to_maps>
            ${CMAKE_CURRENT_SOURCE_DIR}/test/data)
endif()
