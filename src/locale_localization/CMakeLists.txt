cmake_minimum_required(VERSION 3.16)
project(locale_localization)

set(CATKIN_DEPS roscpp tf2 tf2_ros diagnostic_updater dynamic_reconfigure geometry_msgs nav_msgs sensor_msgs std_srvs visualization_msgs locale_msgs
    locale_core locale_features locale_topology locale_manager locale_mapping locale_classify)
find_package(catkin REQUIRED COMPONENTS ${CATKIN_DEPS})
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
# The candidate stage's k-d tree: nanoflann, header-only, installed with MRPT (libmrpt-math-dev).
find_package(nanoflann REQUIRED)
# The thresholds a user tunes live (dynamic_reconfigure): LocalizerConfig.h.
generate_dynamic_reconfigure_options(cfg/Localizer.cfg)

catkin_package(INCLUDE_DIRS include LIBRARIES locale_recogniser locale_localizer_node CATKIN_DEPENDS ${CATKIN_DEPS})

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

# The recogniser is ROS-free: it links the cores only.
add_library(locale_recogniser src/recogniser.cpp src/candidate_index.cpp)
target_include_directories(locale_recogniser PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(locale_recogniser PUBLIC ${locale_features_LIBRARIES} ${locale_topology_LIBRARIES}
                      ${locale_classify_LIBRARIES} ${locale_core_LIBRARIES} ${OpenCV_LIBS})
target_link_libraries(locale_recogniser PRIVATE nanoflann::nanoflann)

# The node's class and its belief view, and a thin main.
add_library(locale_localizer_node src/localizer_node.cpp src/belief_view.cpp)
target_link_libraries(locale_localizer_node locale_recogniser ${catkin_LIBRARIES} ${OpenCV_LIBS})
add_dependencies(locale_localizer_node ${catkin_EXPORTED_TARGETS} ${PROJECT_NAME}_gencfg)
add_executable(locale_localizer src/localizer_main.cpp)
target_link_libraries(locale_localizer locale_localizer_node)

# Benchmark (make bench), not a test: recognition along routes with and without the topological priors.
add_executable(route_bench bench/route_bench.cpp)
target_link_libraries(route_bench locale_recogniser)
# Benchmark: time per recognition and accuracy with the candidate stage and exhaustive, databases of
# growing size pooled from several datasets.
add_executable(scale_bench bench/scale_bench.cpp)
target_link_libraries(scale_bench locale_recogniser)

install(TARGETS locale_recogniser locale_localizer_node locale_localizer route_bench scale_bench
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(locale_localization_tests test/test_recogniser.cpp)
  target_link_libraries(locale_localization_tests locale_recogniser ${GTEST_MAIN_LIBRARIES})
endif()
