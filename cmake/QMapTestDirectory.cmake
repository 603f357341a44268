# cmake/QMapTestDirectory.cmake: what every POV-Ray test directory (tests/render,
# tests/scenes, tests/farm) needs, in the superbuild and when it is configured on its own
# (cmake -S tests/<dir> -B ...). Include it right after the directory's
#   cmake_minimum_required(VERSION 3.18)
#   if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
#     project(<name> LANGUAGES CXX)   # a literal project() must stay in the file itself
#   endif()
# It sets
#   QMAP_TOP_DIR            the repository (include_files/, scenes/, tools/ are below it)
#   QMAP_POVRAY_EXECUTABLE  the patched binary, by default <build>/bin/povray-qmap
#   QMAP_POVRAY_HOME, qmap_povray_home_tests()   from cmake/QMapPovrayHome.cmake
# and, on its own, C++17, a Release build by default, and enable_testing().
get_filename_component(QMAP_TOP_DIR ${CMAKE_CURRENT_LIST_DIR}/.. ABSOLUTE)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)  # configured on its own
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
  endif()
  enable_testing()
endif()

if(NOT COMMAND qmap_povray_home_tests)  # on its own: HOME and povray.conf of its own
  include(${CMAKE_CURRENT_LIST_DIR}/QMapPovrayHome.cmake)
endif()
if(NOT QMAP_POVRAY_EXECUTABLE)
  set(QMAP_POVRAY_EXECUTABLE ${CMAKE_BINARY_DIR}/bin/povray-qmap)
endif()
