cmake_minimum_required(VERSION 3.16)
project(locale_integration_tests)

find_package(catkin REQUIRED)
catkin_package()

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # The rostests drive the simulator at a multiple of real time: each runs alone (RUN_SERIAL) when ctest
  # runs the other tests two at a time (make test: ctest -j2).
  foreach(t sim_doorway_mapping sim_node_matches_dataset sim_teleop sim_laser_mapping sim_bad_config
            import_bag_matches_log locale_manager localizer_recognition sim_kidnapped_robot delivery_three_rooms
            teach_building)
    add_rostest(${t}.test)
    set_tests_properties(_ctest_locale_integration_tests_rostest_${t}.test PROPERTIES RUN_SERIAL TRUE)
  endforeach()
  # Every package.xml key resolves on Debian 12 and every imported Python module is declared; no master.
  add_test(NAME rosdep_keys
           COMMAND ${CATKIN_ENV} /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/rosdep_keys_check.py -v)
  # A package of another workspace builds against locale_core and locale_features (test/downstream_example).
  add_test(NAME downstream_build
           COMMAND ${CATKIN_ENV} /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/downstream_build_check.py -v)
  # Every command-line tool answers --help with its usage and exit code 0.
  add_test(NAME tools_help
           COMMAND ${CATKIN_ENV} /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/tools_help_check.py -v)
  # catkin_make install, then roslaunch from the install space in a clean environment.
  add_test(NAME install_space
           COMMAND ${CATKIN_ENV} /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/install_space_check.py
                   ${CMAKE_BINARY_DIR} ${CMAKE_INSTALL_PREFIX} -v)
  # A building's locales file and a log's visits become a database without a world; no master.
  add_test(NAME database_from_log
           COMMAND ${CATKIN_ENV} /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/database_from_log_check.py -v)
  # make floorplans (scripts/run_floorplans.py) end to end on a plan the test draws; no master needed.
  add_test(NAME floorplans_command
           COMMAND ${CATKIN_ENV} /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/floorplans_command_check.py -v)
endif()
