# For packages that build against locale_core: its headers include OpenCV, Eigen and MRPT (the grid as
# an MRPT metric map), and its library links them. catkin's DEPENDS exports only variables, and MRPT 2
# gives imported targets instead, so they are found and added here.
find_package(Eigen3 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs)
find_package(mrpt-maps REQUIRED)
find_package(mrpt-obs REQUIRED)
find_package(yaml-cpp REQUIRED)
list(APPEND locale_core_INCLUDE_DIRS ${EIGEN3_INCLUDE_DIR} ${OpenCV_INCLUDE_DIRS})
list(APPEND locale_core_LIBRARIES mrpt::maps mrpt::obs ${OpenCV_LIBS} yaml-cpp)

# -DLOCALE_SANITIZE=ON: every package built against locale_core (and locale_core) with AddressSanitizer
# and UndefinedBehaviorSanitizer, and with clang libFuzzer's coverage (`make fuzz`'s build directory).
if(LOCALE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_compile_options(-fsanitize=fuzzer-no-link)
  endif()
endif()
