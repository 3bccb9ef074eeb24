cmake_minimum_required(VERSION 3.16)
project(locale_mapping)

set(CATKIN_DEPS roscpp pluginlib tf2 tf2_ros tf2_msgs geometry_msgs nav_msgs sensor_msgs cv_bridge image_transport
                diagnostic_updater dynamic_reconfigure std_srvs locale_msgs locale_core locale_vision locale_features rosbag roslib)
find_package(catkin REQUIRED COMPONENTS ${CATKIN_DEPS})
find_package(yaml-cpp REQUIRED)
# The thresholds a user tunes live (dynamic_reconfigure): MapperTimingConfig.h, RangeLimitsConfig.h.
generate_dynamic_reconfigure_options(cfg/MapperTiming.cfg cfg/RangeLimits.cfg)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES locale_mapping
  CATKIN_DEPENDS ${CATKIN_DEPS}
)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)
include_directories(include ${catkin_INCLUDE_DIRS})

# The configuration, message conversion, the plugin base and the mapper class: the node, the plugins and
# bag_to_maps share it.
add_library(locale_mapping src/mapper_config.cpp src/msg_conversion.cpp src/sensor_plugin.cpp src/camera_stream.cpp
                           src/sensor_health.cpp src/stamp_order.cpp src/himm_mapper.cpp)
target_link_libraries(locale_mapping ${catkin_LIBRARIES} yaml-cpp)
add_dependencies(locale_mapping ${catkin_EXPORTED_TARGETS} ${PROJECT_NAME}_gencfg)

add_library(locale_mapping_plugins src/sonar_plugin.cpp src/infrared_plugin.cpp src/bumper_plugin.cpp
                                   src/vision_plugin.cpp src/laser_plugin.cpp)
target_link_libraries(locale_mapping_plugins locale_mapping ${catkin_LIBRARIES})

add_executable(himm_mapper_node src/himm_mapper_node.cpp)
set_target_properties(himm_mapper_node PROPERTIES OUTPUT_NAME himm_mapper)
target_link_libraries(himm_mapper_node locale_mapping ${catkin_LIBRARIES})

# Bags offline: the plugins' conversions and models without a master.
# and, with --locales, cut into visits by locale_import's one visit finder and dataset writer.
find_package(locale_import REQUIRED)
add_executable(bag_to_maps tools/bag_to_maps.cpp)
target_include_directories(bag_to_maps PRIVATE ${locale_import_INCLUDE_DIRS})
target_link_libraries(bag_to_maps locale_mapping ${locale_import_LIBRARIES} ${catkin_LIBRARIES})

add_executable(locale_map_publisher_node src/locale_map_publisher_node.cpp)
set_target_properties(locale_map_publisher_node PROPERTIES OUTPUT_NAME locale_map_publisher)
target_link_libraries(locale_map_publisher_node locale_mapping ${catkin_LIBRARIES})

catkin_install_python(PROGRAMS scripts/mapping_summary.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS locale_mapping locale_mapping_plugins himm_mapper_node locale_map_publisher_node bag_to_maps
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES sensor_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY launch config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(locale_mapping_tests test/test_msg_conversion.cpp test/test_mapper_config.cpp
                   test/test_sensor_health.cpp test/test_stamp_order.cpp)
  target_link_libraries(locale_mapping_tests locale_mapping ${GTEST_MAIN_LIBRARIES})
  target_compile_definitions(locale_mapping_tests PRIVATE LOCALE_MAPPING_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/config")
  # The node with a real master: messages and tf in, grids, status and saved maps out.
  find_package(rostest REQUIRED)
  foreach(t grid_values bad_readings services bad_config vision_images laser_scans clock_jump)
    add_rostest(test/mapper_${t}.test)
    # Timed against a master and tf: alone when ctest runs other tests two at a time (make test).
    set_tests_properties(_ctest_locale_mapping_rostest_test_mapper_${t}.test PROPERTIES RUN_SERIAL TRUE)
  endforeach()
endif()
