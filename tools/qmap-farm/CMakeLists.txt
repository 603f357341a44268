# qmap-farm: renders a POV-Ray animation as a Slurm job array (a Python 3 script, no build
# step; see README.md). It is copied into the tools' bin folder, beside povray-qmap, which it
# then uses by default. Needs add_subdirectory(qmap-farm) in tools/CMakeLists.txt.
if(NOT QMAP_TOOLS_BIN_DIR)
  set(QMAP_TOOLS_BIN_DIR ${CMAKE_BINARY_DIR}/bin)
endif()
add_custom_command(
  OUTPUT ${QMAP_TOOLS_BIN_DIR}/qmap-farm
  COMMAND ${CMAKE_COMMAND} -E make_directory ${QMAP_TOOLS_BIN_DIR}
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/qmap-farm
          ${QMAP_TOOLS_BIN_DIR}/qmap-farm
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/qmap-farm
  COMMENT "qmap-farm -> ${QMAP_TOOLS_BIN_DIR}")
add_custom_target(qmap-farm ALL DEPENDS ${QMAP_TOOLS_BIN_DIR}/qmap-farm)
set(QMAP_FARM_EXECUTABLE ${QMAP_TOOLS_BIN_DIR}/qmap-farm CACHE INTERNAL
    "qmap-farm, copied beside povray-qmap (used by tests/farm)")
