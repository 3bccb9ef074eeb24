cmake_minimum_required(VERSION 3.16)
project(locale_manager)

set(CATKIN_DEPS roscpp std_srvs visualization_msgs geometry_msgs locale_msgs locale_topology locale_world locale_import)
find_package(catkin REQUIRED COMPONENTS ${CATKIN_DEPS})

catkin_package(INCLUDE_DIRS include LIBRARIES locale_manager_conversions CATKIN_DEPENDS ${CATKIN_DEPS})

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)
include_directories(include ${catkin_INCLUDE_DIRS})

# Message conversions and markers, shared with the localization node.
add_library(locale_manager_conversions src/conversions.cpp)
target_link_libraries(locale_manager_conversions ${catkin_LIBRARIES})
add_dependencies(locale_manager_conversions ${catkin_EXPORTED_TARGETS})

add_executable(locale_manager src/manager_main.cpp src/manager_node.cpp)
target_link_libraries(locale_manager locale_manager_conversions ${catkin_LIBRARIES})

add_executable(build_locale_database tools/build_locale_database.cpp)
target_link_libraries(build_locale_database ${catkin_LIBRARIES})

install(TARGETS locale_manager_conversions locale_manager build_locale_database
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
