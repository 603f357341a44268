# Meshes for the scenes, converted at build time by qmap-mesh from CGAL's CC0
# sample meshes (Debian package libcgal-demo). Scenes that use them are
# rendered with +L${QMAP_SCENE_MESH_DIR} (build/scenes/meshes).
set(QMAP_CGAL_DATA /usr/share/doc/libcgal-dev/data.tar.gz CACHE FILEPATH
    "CGAL's sample data (Debian package libcgal-demo)")
set(QMAP_SCENE_MESH_DIR ${CMAKE_CURRENT_BINARY_DIR}/meshes CACHE INTERNAL
    "Folder of the mesh2 includes generated for the scenes")

if(NOT EXISTS ${QMAP_CGAL_DATA})
  message(FATAL_ERROR "scenes need ${QMAP_CGAL_DATA}: run scripts/setup.sh (libcgal-demo)")
endif()

# The bunny, seen from fig14_bunny_mesh.pov's camera (--eye is that camera's location).
set(_off ${QMAP_SCENE_MESH_DIR}/bunny00.off)
set(_inc ${QMAP_SCENE_MESH_DIR}/bunny.inc)
add_custom_command(
  OUTPUT ${_off}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${QMAP_SCENE_MESH_DIR}
  COMMAND tar -xzf ${QMAP_CGAL_DATA} -C ${QMAP_SCENE_MESH_DIR} --strip-components=2
          data/meshes/bunny00.off
  DEPENDS ${QMAP_CGAL_DATA}
  COMMENT "Extracting bunny00.off from CGAL's sample data"
  VERBATIM)
add_custom_command(
  OUTPUT ${_inc}
  COMMAND qmap-mesh ${_off} -o ${_inc} --name Bunny --crease 40 --edges
          --eye -1.5,0.6,-1.7 --radius 0.004
  DEPENDS qmap-mesh ${_off}
  COMMENT "qmap-mesh: bunny00.off -> bunny.inc (mesh2 + profile edges)"
  VERBATIM)

# The skull CT (64^3 float voxels, CC0), voxel by voxel for fig05_voxel_slabs.pov: the boundary
# faces of the voxels at or above 2.9 (the iso value CGAL's file is named after).
set(_inr ${QMAP_SCENE_MESH_DIR}/skull_2.9.inr)
set(_vox ${QMAP_SCENE_MESH_DIR}/skull_voxels.inc)
add_custom_command(
  OUTPUT ${_inr}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${QMAP_SCENE_MESH_DIR}
  COMMAND tar -xzf ${QMAP_CGAL_DATA} -C ${QMAP_SCENE_MESH_DIR} --strip-components=2
          data/images/skull_2.9.inr
  DEPENDS ${QMAP_CGAL_DATA}
  COMMENT "Extracting skull_2.9.inr from CGAL's sample data"
  VERBATIM)
add_custom_command(
  OUTPUT ${_vox}
  COMMAND qmap-mesh --volume ${_inr} --iso 2.9 -o ${_vox} --name Skull_Voxels
  DEPENDS qmap-mesh ${_inr}
  COMMENT "qmap-mesh: skull_2.9.inr -> skull_voxels.inc (cuberille, iso 2.9)"
  VERBATIM)
add_custom_target(scene-meshes ALL DEPENDS ${_inc} ${_vox})
