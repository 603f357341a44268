# Meshes for the scenes, converted at build time by qmap-mesh from CGAL's CC0
# sample meshes (Debian package libcgal-demo), into build/scenes/meshes. That folder
# is on povray-qmap's compiled-in library path (cmake/povray.cmake passes it to
# scripts/build-povray.sh), and the meshes are installed beside the include files
# (share/povray-qmap/include), so a mesh scene renders with +Ifile alone.
set(QMAP_CGAL_DATA /usr/share/doc/libcgal-dev/data.tar.gz CACHE FILEPATH
    "CGAL's sample data (Debian package libcgal-demo)")
set(QMAP_SCENE_MESH_DIR ${CMAKE_CURRENT_BINARY_DIR}/meshes CACHE INTERNAL
    "Folder of the mesh2 includes generated for the scenes")

if(NOT EXISTS ${QMAP_CGAL_DATA})
  message(FATAL_ERROR "scenes need ${QMAP_CGAL_DATA}: run scripts/setup.sh (libcgal-demo)")
endif()

# qmap_scene_mesh(NAME DATA_PATH OUTPUT.inc QMAP_MESH_ARGS...): extracts DATA_PATH from
# CGAL's sample data into the mesh folder and converts it with qmap-mesh into OUTPUT.inc
# (the input file goes in as the first argument, or after --volume when the arguments
# start with it).
function(qmap_scene_mesh name data inc)
  get_filename_component(_file ${data} NAME)
  set(_in ${QMAP_SCENE_MESH_DIR}/${_file})
  add_custom_command(
    OUTPUT ${_in}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${QMAP_SCENE_MESH_DIR}
    COMMAND tar -xzf ${QMAP_CGAL_DATA} -C ${QMAP_SCENE_MESH_DIR} --strip-components=2 ${data}
    DEPENDS ${QMAP_CGAL_DATA}
    COMMENT "Extracting ${_file} from CGAL's sample data"
    VERBATIM)
  if(ARGV3 STREQUAL "--volume")
    list(SUBLIST ARGN 1 -1 _args)
    set(_input --volume ${_in})
  else()
    set(_args ${ARGN})
    set(_input ${_in})
  endif()
  add_custom_command(
    OUTPUT ${QMAP_SCENE_MESH_DIR}/${inc}
    COMMAND qmap-mesh ${_input} -o ${QMAP_SCENE_MESH_DIR}/${inc} ${_args}
    DEPENDS qmap-mesh ${_in}
    COMMENT "qmap-mesh: ${_file} -> ${inc} (${name})"
    VERBATIM)
  set_property(GLOBAL APPEND PROPERTY QMAP_SCENE_MESHES ${QMAP_SCENE_MESH_DIR}/${inc})
endfunction()

# The bunny, seen from fig14_bunny_mesh.pov's camera (--eye is that camera's location).
qmap_scene_mesh("mesh2 + profile edges" data/meshes/bunny00.off bunny.inc
                --name Bunny --crease 40 --edges --eye -1.5,0.6,-1.7 --radius 0.004)
# The head of Fig. 14's face in a red hat (CGAL's head.off), with flat facets (--crease 0:
# a normal per face), so that its feature lines' crease angle decides which facet edges are
# drawn (fig14_face_mesh.pov).
qmap_scene_mesh("mesh2, flat facets" data/meshes/head.off head.inc --name Head_Mesh --crease 0)
# Nefertiti's face (CGAL's nefertiti.off, 299 vertices), smooth, for the marble bust of
# fig14_venus_mesh.pov.
qmap_scene_mesh("mesh2, smooth" data/meshes/nefertiti.off nefertiti.inc --name Nefertiti --crease 60)
# The skull CT (64^3 float voxels), voxel by voxel for fig05_voxel_slabs.pov: the boundary
# faces of the voxels at or above 2.9 (the iso value CGAL's file is named after).
qmap_scene_mesh("cuberille, iso 2.9" data/images/skull_2.9.inr skull_voxels.inc
                --volume --iso 2.9 --name Skull_Voxels)
get_property(_meshes GLOBAL PROPERTY QMAP_SCENE_MESHES)
add_custom_target(scene-meshes ALL DEPENDS ${_meshes})
install(FILES ${_meshes} DESTINATION ${QMAP_INSTALL_DATADIR}/include COMPONENT povray)
