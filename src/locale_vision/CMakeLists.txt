cmake_minimum_required(VERSION 3.16)
project(locale_vision)

# Free of roscpp, like locale_core.
find_package(catkin REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)

catkin_package(INCLUDE_DIRS include LIBRARIES locale_vision)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

add_library(locale_vision src/epi.cpp)
target_include_directories(locale_vision PUBLIC include)

install(TARGETS locale_vision
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(locale_vision_tests test/test_lmv.cpp test/test_fmv.cpp)
  target_link_libraries(locale_vision_tests locale_vision ${GTEST_MAIN_LIBRARIES})
endif()
