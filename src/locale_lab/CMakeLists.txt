cmake_minimum_required(VERSION 3.16)
project(locale_lab)

find_package(catkin REQUIRED COMPONENTS locale_core locale_features locale_classify)
find_package(pybind11 CONFIG REQUIRED)
catkin_python_setup()
catkin_package()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

# The lab's C++ core as a Python module in the workspace's Python path (import locale_lab_py): features
# (locale_features), map sets and dataset indexes (locale_core), classifiers (locale_classify).
pybind11_add_module(locale_lab_py src/binding/python_binding.cpp src/binding/python_lab.cpp)
target_include_directories(locale_lab_py PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(locale_lab_py PRIVATE ${catkin_LIBRARIES})
set_target_properties(locale_lab_py PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_PYTHON_DESTINATION})
install(TARGETS locale_lab_py LIBRARY DESTINATION ${CATKIN_GLOBAL_PYTHON_DESTINATION})

catkin_install_python(PROGRAMS scripts/locale_lab scripts/lab_bench.py scripts/lab_results_bench.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # The binding, the cross-checks against scikit-learn and NumPy and the lab command, in the workspace's
  # environment (they import the built module).
  add_test(NAME locale_lab_python
           COMMAND ${CATKIN_ENV} /usr/bin/python3 -m unittest discover -v -s ${CMAKE_CURRENT_SOURCE_DIR}/test -p "test_*.py")
endif()
