cmake_minimum_required(VERSION 3.16)
project(locale_integration_tests)

find_package(catkin REQUIRED)
catkin_package()

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest(mapper_grid_values.test)
  add_rostest(mapper_bad_readings.test)
  add_rostest(mapper_services.test)
  add_rostest(mapper_bad_config.test)
endif()
