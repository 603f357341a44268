# qmap-farm: renders a POV-Ray animation as a Slurm job array (Python 3, no build step; see
# README.md). The entry point qmap-farm and its package qmap_farm/ (modules and the task
# script template task.sh, read at run time) are copied into the tools' bin folder, beside
# povray-qmap, which it then uses by default. Needs add_subdirectory(qmap-farm) in
# tools/CMakeLists.txt. The unit tests (tests/test_*.py, unittest) are ctest's farm.unit.*.
if(NOT QMAP_TOOLS_BIN_DIR)
  set(QMAP_TOOLS_BIN_DIR ${CMAKE_BINARY_DIR}/bin)
endif()
set(_farm_package_files
  __init__.py animation.py cli.py common.py frames.py local_cluster.py media.py render.py
  slurm.py task.sh)
set(_farm_sources ${CMAKE_CURRENT_SOURCE_DIR}/qmap-farm)
set(_farm_copies ${QMAP_TOOLS_BIN_DIR}/qmap-farm)
foreach(_f IN LISTS _farm_package_files)
  list(APPEND _farm_sources ${CMAKE_CURRENT_SOURCE_DIR}/qmap_farm/${_f})
  list(APPEND _farm_copies ${QMAP_TOOLS_BIN_DIR}/qmap_farm/${_f})
endforeach()
list(SUBLIST _farm_sources 1 -1 _farm_package_sources)
add_custom_command(
  OUTPUT ${_farm_copies}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${QMAP_TOOLS_BIN_DIR}/qmap_farm
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/qmap-farm
          ${QMAP_TOOLS_BIN_DIR}/qmap-farm
  COMMAND ${CMAKE_COMMAND} -E copy ${_farm_package_sources} ${QMAP_TOOLS_BIN_DIR}/qmap_farm
  DEPENDS ${_farm_sources}
  COMMENT "qmap-farm and qmap_farm/ -> ${QMAP_TOOLS_BIN_DIR}")
add_custom_target(qmap-farm ALL DEPENDS ${_farm_copies})
# qmap_farm/_version.py: the project version for `qmap-farm --version` (absent in the source
# tree, where it says "unknown"); installed by cmake/QMapInstall.cmake
set(QMAP_FARM_VERSION_FILE ${QMAP_TOOLS_BIN_DIR}/qmap_farm/_version.py CACHE INTERNAL
    "qmap_farm/_version.py, written at configure time")
file(CONFIGURE OUTPUT ${QMAP_FARM_VERSION_FILE}
     CONTENT "VERSION = \"${PROJECT_VERSION}\"  # written by tools/qmap-farm/CMakeLists.txt\n")
set(QMAP_FARM_EXECUTABLE ${QMAP_TOOLS_BIN_DIR}/qmap-farm CACHE INTERNAL
    "qmap-farm, copied beside povray-qmap (used by tests/farm)")

if(QMAP_BUILD_TESTS)
  # Debian's python3, the interpreter of qmap-farm's #! line (not whatever python3 is on PATH)
  set(QMAP_FARM_PYTHON /usr/bin/python3 CACHE FILEPATH "Python 3 that runs the qmap-farm unit tests")
  foreach(_t animation frames slurm render media local_cluster cli)
    add_test(NAME farm.unit.${_t}
             COMMAND ${QMAP_FARM_PYTHON} -B -m unittest -v test_${_t}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(farm.unit.${_t} PROPERTIES LABELS unit TIMEOUT 120
      ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR};QMAP_FARM=${QMAP_TOOLS_BIN_DIR}/qmap-farm")
  endforeach()
endif()
