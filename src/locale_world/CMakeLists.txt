cmake_minimum_required(VERSION 3.16)
project(locale_world)

# The world model alone, free of roscpp: the simulator, the log import and the locale manager read worlds
# through it.
find_package(catkin REQUIRED COMPONENTS locale_core)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(yaml-cpp REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES locale_world
  CATKIN_DEPENDS locale_core
  DEPENDS OpenCV
)
catkin_python_setup()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

add_library(locale_world src/world.cpp src/world_yaml.cpp src/world_image.cpp src/door_graph.cpp)
target_include_directories(locale_world PUBLIC include ${catkin_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(locale_world PUBLIC ${catkin_LIBRARIES} ${OpenCV_LIBS} yaml-cpp)

add_executable(image_to_world tools/image_to_world.cpp)
target_link_libraries(image_to_world locale_world)

install(TARGETS locale_world image_to_world
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(locale_world_tests test/test_world.cpp WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/test)
  target_link_libraries(locale_world_tests locale_world ${GTEST_MAIN_LIBRARIES})
  # The Python reader against the C++ one on the same files.
  add_test(NAME locale_world_python
           COMMAND ${CATKIN_ENV} /usr/bin/python3 -m unittest discover -v -s ${CMAKE_CURRENT_SOURCE_DIR}/test -p "test_*.py")
endif()
