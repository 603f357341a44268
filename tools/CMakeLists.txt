# Command-line tools: qmap-compare (image comparison, OpenImageIO),
# qmap-mesh (mesh -> POV-Ray mesh2 with crease normals and edges, CGAL) and
# qmap-video (pictures and clips Q-mapped by povray-qmap), on the shared
# qmap_tool_common (common/: command line, running programs, files).
# Used as add_subdirectory(tools) of the superbuild; needs C++17 and, for the
# tests, enable_testing() and QMAP_BUILD_TESTS.
cmake_minimum_required(VERSION 3.18)

if(NOT DEFINED QMAP_BUILD_TESTS)
  option(QMAP_BUILD_TESTS "Build the unit tests" ON)
endif()

if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(QMAP_TOOLS_WARNINGS -Wall -Wextra -Wpedantic)
endif()
# Debian's hardening (dpkg-buildflags; debian/rules builds povray with hardening=+all), as the
# packaged tools need it (lintian: hardening-no-fortify-functions, hardening-no-bindnow):
# fortified libc calls in optimised builds, and a read-only GOT resolved at load time.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND CMAKE_SYSTEM_NAME STREQUAL "Linux")
  add_compile_definitions($<$<NOT:$<CONFIG:Debug>>:_FORTIFY_SOURCE=2>)
  add_link_options(LINKER:-z,relro LINKER:-z,now)
endif()
# The tools land in build/bin, next to povray-qmap (cmake/povray.cmake).
if(CMAKE_RUNTIME_OUTPUT_DIRECTORY)
  set(QMAP_TOOLS_BIN_DIR ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
else()
  set(QMAP_TOOLS_BIN_DIR ${CMAKE_BINARY_DIR}/bin)
endif()

include(${CMAKE_CURRENT_LIST_DIR}/../cmake/QMapOpenImageIO.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/../cmake/QMapCliTest.cmake)  # qmap_add_cli_tests()

find_package(CGAL CONFIG REQUIRED)

if(QMAP_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

add_subdirectory(common)
add_subdirectory(qmap-compare)
add_subdirectory(qmap-mesh)
add_subdirectory(qmap-video)
add_subdirectory(qmap-svg)
add_subdirectory(qmap-farm)
