# The language and build defaults of a project that builds libqmap: C++17 without
# extensions, and a Release build unless one is chosen. Included by libqmap/CMakeLists.txt
# when libqmap is the top-level project, and by the povray-qmap superbuild.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
