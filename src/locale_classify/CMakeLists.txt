cmake_minimum_required(VERSION 3.16)
project(locale_classify)

# Free of roscpp; locale_core for its worker loop (parallel.h) only.
find_package(catkin REQUIRED COMPONENTS locale_core)
find_package(Eigen3 REQUIRED)
find_package(Threads REQUIRED)

catkin_package(INCLUDE_DIRS include LIBRARIES locale_classify CATKIN_DEPENDS locale_core)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

add_library(locale_classify src/classifiers.cpp src/evaluation.cpp)
target_include_directories(locale_classify PUBLIC include ${EIGEN3_INCLUDE_DIR} ${catkin_INCLUDE_DIRS})
target_link_libraries(locale_classify PUBLIC Threads::Threads)

install(TARGETS locale_classify
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(locale_classify_tests test/test_classifiers.cpp)
  target_link_libraries(locale_classify_tests locale_classify ${GTEST_MAIN_LIBRARIES})
endif()
