# povray-qmap superbuild: libqmap, then the patched POV-Ray, then tools and tests.
cmake_minimum_required(VERSION 3.18)
project(povray_qmap VERSION 0.1.0 LANGUAGES CXX)

include(libqmap/cmake/QMapProjectDefaults.cmake)  # C++17, Release unless chosen

option(QMAP_BUILD_POVRAY "Build the patched povray-qmap binary" ON)
option(QMAP_BUILD_TESTS "Build the unit and render tests" ON)
option(QMAP_BUILD_BENCH "Build the Google Benchmark programs" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

if(QMAP_BUILD_TESTS)
  enable_testing()
endif()

add_subdirectory(libqmap)

if(QMAP_BUILD_POVRAY)
  include(cmake/povray.cmake)
endif()
include(cmake/QMapPovrayHome.cmake)  # HOME and povray.conf for the project's POV-Ray runs

add_subdirectory(tools)
include(cmake/QMapInstall.cmake)   # cmake --install: everything, relocatable
include(cmake/QMapPackage.cmake)   # cpack -G DEB: the povray-qmap Debian package
add_subdirectory(scenes)   # meshes generated for the scenes by qmap-mesh

if(QMAP_BUILD_TESTS)
  add_subdirectory(tests)
endif()
