cmake_minimum_required(VERSION 3.16)
project(locale_features)

# Free of roscpp, like locale_core.
find_package(catkin REQUIRED COMPONENTS locale_core)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(Threads REQUIRED)
# FFTW: the map matcher's transforms (a third of OpenCV's dft time for them, measured in features_bench).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
# The lab (locale_classify): its worker loop here, its classifiers in the Python module.
find_package(locale_classify REQUIRED)

catkin_package(INCLUDE_DIRS include LIBRARIES locale_features CATKIN_DEPENDS locale_core)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

add_library(locale_features src/moments.cpp src/features.cpp src/shape.cpp src/map_matching.cpp)
target_include_directories(locale_features PUBLIC include ${catkin_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(locale_features PUBLIC ${catkin_LIBRARIES} ${OpenCV_LIBS} Threads::Threads PRIVATE PkgConfig::FFTW3)
target_include_directories(locale_features PRIVATE ${locale_classify_INCLUDE_DIRS})  # parallel.h only

add_executable(dataset_features tools/dataset_features.cpp)
target_link_libraries(dataset_features locale_features)
add_executable(figure41 tools/figure41.cpp)
target_link_libraries(figure41 locale_features)

# Python access: the same code as a module in the workspace's Python path (import locale_features_py).
find_package(pybind11 CONFIG REQUIRED)
# The lab (locale_classify) is in the same module, so Python users import one thing.
pybind11_add_module(locale_features_py src/python_binding.cpp src/python_lab.cpp)
target_include_directories(locale_features_py PRIVATE ${locale_classify_INCLUDE_DIRS})
target_link_libraries(locale_features_py PRIVATE locale_features ${locale_classify_LIBRARIES})
set_target_properties(locale_features_py PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_PYTHON_DESTINATION})
install(TARGETS locale_features_py LIBRARY DESTINATION ${CATKIN_GLOBAL_PYTHON_DESTINATION})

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
    test/test_map_matching.cpp)
  target_link_libraries(locale_features_tests locale_features ${OpenCV_LIBS} ${GTEST_MAIN_LIBRARIES})
  target_compile_definitions(locale_features_tests PRIVATE LOCALE_FEATURES_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/test/data")
  # The binding's test, in the workspace's environment (it imports the built module).
  add_test(NAME locale_features_python
           COMMAND ${CATKIN_ENV} /usr/bin/python3 -m unittest discover -v -s ${CMAKE_CURRENT_SOURCE_DIR}/test -p "test_*.py")
endif()
