# cmake/povray.cmake: the patched POV-Ray (povray-qmap), built by
# scripts/build-povray.sh from Debian's povray source package and pov_patch/.
#
# Target `povray-qmap` (in ALL) produces ${CMAKE_BINARY_DIR}/bin/povray-qmap,
# also given as QMAP_POVRAY_EXECUTABLE. It depends on target `qmap`: the
# qmap component (headers, libqmap.a, qmap.pc) is staged with
#   cmake --install ${CMAKE_BINARY_DIR} --component qmap --prefix <stage>
# and the script consumes it through pkg-config. The step re-runs when
# libqmap, its headers, the patch series or the script change; the script is
# incremental, so a libqmap change costs one relink and one patch change
# recompiles only the files that patch touches.

set(QMAP_POVRAY_EXECUTABLE "${CMAKE_BINARY_DIR}/bin/povray-qmap"
    CACHE INTERNAL "The patched POV-Ray binary (povray-qmap)")
set(QMAP_POVRAY_STAGE "${CMAKE_BINARY_DIR}/stage")
set(QMAP_POVRAY_SCRIPT "${PROJECT_SOURCE_DIR}/scripts/build-povray.sh")

find_program(QMAP_QUILT quilt)
find_program(QMAP_PKG_CONFIG pkg-config)
foreach(tool QMAP_QUILT QMAP_PKG_CONFIG)
  if(NOT ${tool})
    message(FATAL_ERROR "povray-qmap needs ${tool}: run scripts/setup.sh")
  endif()
endforeach()

file(GLOB QMAP_POVRAY_PATCHES CONFIGURE_DEPENDS
     "${PROJECT_SOURCE_DIR}/pov_patch/*.patch")
file(GLOB_RECURSE QMAP_POVRAY_QMAP_HEADERS CONFIGURE_DEPENDS
     "${PROJECT_SOURCE_DIR}/libqmap/include/*.h")

add_custom_command(
  OUTPUT "${QMAP_POVRAY_EXECUTABLE}"
  # a fresh stage: nothing left from an earlier layout (lib/ before lib/<triplet>)
  COMMAND "${CMAKE_COMMAND}" -E rm -rf "${QMAP_POVRAY_STAGE}"
  COMMAND "${CMAKE_COMMAND}" --install "${CMAKE_BINARY_DIR}"
          --component qmap --prefix "${QMAP_POVRAY_STAGE}"
  # the library path compiled in: the include files, then the meshes made for the
  # scenes (scenes/CMakeLists.txt: QMAP_SCENE_MESH_DIR), so mesh scenes need no +L
  COMMAND "${QMAP_POVRAY_SCRIPT}" "${CMAKE_BINARY_DIR}" "${QMAP_POVRAY_STAGE}"
          "${CMAKE_BINARY_DIR}/scenes/meshes"
  # the script leaves an unchanged binary alone; mark the step done
  COMMAND "${CMAKE_COMMAND}" -E touch "${QMAP_POVRAY_EXECUTABLE}"
  # qmap-deb-changelog: the component's install rules include libqmap-dev's changelog
  DEPENDS qmap qmap-deb-changelog
          "${QMAP_POVRAY_SCRIPT}"
          "${PROJECT_SOURCE_DIR}/pov_patch/series"
          ${QMAP_POVRAY_PATCHES}
          ${QMAP_POVRAY_QMAP_HEADERS}
  WORKING_DIRECTORY "${CMAKE_BINARY_DIR}"
  COMMENT "Building povray-qmap (patched POV-Ray 3.7.0.10)"
  USES_TERMINAL
  VERBATIM)

add_custom_target(povray-qmap ALL DEPENDS "${QMAP_POVRAY_EXECUTABLE}")
