cmake_minimum_required(VERSION 3.16)
project(locale_features)

# Free of roscpp, like locale_core.
find_package(catkin REQUIRED COMPONENTS locale_core)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(Threads REQUIRED)
# FFTW: the map matcher's transforms (a third of OpenCV's dft time for them, measured in features_bench).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)

catkin_package(INCLUDE_DIRS include LIBRARIES locale_features CATKIN_DEPENDS locale_core)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

add_library(locale_features src/moments.cpp src/features.cpp src/shape.cpp src/map_matching.cpp
  src/locale_model.cpp)
target_include_directories(locale_features PUBLIC include ${catkin_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(locale_features PUBLIC ${catkin_LIBRARIES} ${OpenCV_LIBS} Threads::Threads PRIVATE PkgConfig::FFTW3)

add_executable(dataset_features tools/dataset_features.cpp)
target_link_libraries(dataset_features locale_features)
add_executable(figure41 tools/figure41.cpp)
target_link_libraries(figure41 locale_features)

# Benchmark (make bench), not a test.
add_executable(features_bench bench/features_bench.cpp)
target_link_libraries(features_bench locale_features ${OpenCV_LIBS})

install(TARGETS locale_features dataset_features figure41 features_bench
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(locale_features_tests test/test_moments.cpp test/test_features.cpp test/test_shape.cpp
    test/test_map_matching.cpp test/test_locale_model.cpp)
  target_link_libraries(locale_features_tests locale_features ${OpenCV_LIBS} ${GTEST_MAIN_LIBRARIES})
  target_compile_definitions(locale_features_tests PRIVATE LOCALE_FEATURES_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/test/data")
endif()
