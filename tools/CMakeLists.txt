# Command-line tools: qmap-compare (image comparison, OpenImageIO) and
# qmap-mesh (mesh -> POV-Ray mesh2 with crease normals and edges, CGAL).
# Used as add_subdirectory(tools) of the superbuild; needs C++17 and, for the
# tests, enable_testing() and QMAP_BUILD_TESTS.
cmake_minimum_required(VERSION 3.18)

if(NOT DEFINED QMAP_BUILD_TESTS)
  option(QMAP_BUILD_TESTS "Build the unit tests" ON)
endif()

if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(QMAP_TOOLS_WARNINGS -Wall -Wextra -Wpedantic)
endif()
# Both tools land in build/bin, next to povray-qmap (cmake/povray.cmake).
if(CMAKE_RUNTIME_OUTPUT_DIRECTORY)
  set(QMAP_TOOLS_BIN_DIR ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
else()
  set(QMAP_TOOLS_BIN_DIR ${CMAKE_BINARY_DIR}/bin)
endif()

find_package(OpenImageIO CONFIG REQUIRED)
# Debian 12's exported target lists /usr/include/opencv4, which does not
# exist unless OpenCV is installed; CMake's generate step fails on it.
foreach(_oiio_target OpenImageIO::OpenImageIO OpenImageIO::OpenImageIO_Util)
  if(TARGET ${_oiio_target})
    get_target_property(_dirs ${_oiio_target} INTERFACE_INCLUDE_DIRECTORIES)
    if(_dirs)
      set(_kept "")
      foreach(_d IN LISTS _dirs)
        if(_d MATCHES "^\\$<" OR EXISTS "${_d}")
          list(APPEND _kept "${_d}")
        endif()
      endforeach()
      set_target_properties(${_oiio_target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_kept}")
    endif()
  endif()
endforeach()

find_package(CGAL CONFIG REQUIRED)

if(QMAP_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

add_subdirectory(qmap-compare)
add_subdirectory(qmap-mesh)
