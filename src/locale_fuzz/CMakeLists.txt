cmake_minimum_required(VERSION 3.16)
project(locale_fuzz)

# -DLOCALE_FUZZ=ON (with clang and -DLOCALE_SANITIZE=ON, as `make fuzz` configures its own build
# directory): one libFuzzer target per loader. Off, the package builds nothing.
option(LOCALE_FUZZ "libFuzzer targets of the loaders (clang)" OFF)
find_package(catkin REQUIRED COMPONENTS locale_core locale_world locale_topology locale_import locale_mapping
             locale_sim)
catkin_package()

if(LOCALE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "LOCALE_FUZZ needs clang (libFuzzer): CMAKE_CXX_COMPILER=clang++-14")
  endif()
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  foreach(loader world robot dataset_index map_manifest map_image database mapper_config carmen trajectory rawlog)
    add_executable(fuzz_${loader} fuzz/fuzz_${loader}.cpp)
    target_include_directories(fuzz_${loader} PRIVATE ${catkin_INCLUDE_DIRS})
    target_link_libraries(fuzz_${loader} ${catkin_LIBRARIES})
    target_compile_options(fuzz_${loader} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${loader} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzz_${loader} ${catkin_EXPORTED_TARGETS})
    list(APPEND fuzz_targets fuzz_${loader})
  endforeach()
  target_compile_definitions(fuzz_map_manifest PRIVATE
                             LOCALE_FUZZ_MAP_FIXTURES="${locale_core_SOURCE_PREFIX}/test/data")
  target_compile_definitions(fuzz_map_image PRIVATE LOCALE_FUZZ_MAP_FIXTURES="${locale_core_SOURCE_PREFIX}/test/data")
  add_custom_target(fuzz_targets DEPENDS ${fuzz_targets})
endif()
