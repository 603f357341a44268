# qmap-mesh: OFF/OBJ/PLY/STL -> POV-Ray mesh2 (+ profile / inner edges).
# CGAL is confined to mesh_io.cpp (about 40 s and 1.4 GB to compile).
add_library(qmap_mesh_core STATIC
  mesh_topology.cpp
  crease_normals.cpp
  mesh_edges.cpp
  pov_writer.cpp
  mesh_args.cpp
  mesh_convert.cpp
  volume.cpp)
target_include_directories(qmap_mesh_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(qmap_mesh_core PUBLIC qmap_tool_common)
target_compile_options(qmap_mesh_core PRIVATE ${QMAP_TOOLS_WARNINGS})

add_library(qmap_mesh_io STATIC mesh_io.cpp)
target_include_directories(qmap_mesh_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(qmap_mesh_io PRIVATE CGAL::CGAL)
target_compile_options(qmap_mesh_io PRIVATE ${QMAP_TOOLS_WARNINGS})

add_executable(qmap-mesh main.cpp)
target_link_libraries(qmap-mesh PRIVATE qmap_mesh_core qmap_mesh_io)
target_compile_options(qmap-mesh PRIVATE ${QMAP_TOOLS_WARNINGS})
set_target_properties(qmap-mesh PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${QMAP_TOOLS_BIN_DIR})
install(TARGETS qmap-mesh RUNTIME DESTINATION bin COMPONENT tools)

if(QMAP_BUILD_TESTS)
  add_library(qmap_mesh_testmeshes STATIC test_meshes.cpp)
  target_link_libraries(qmap_mesh_testmeshes PUBLIC qmap_mesh_core)

  add_executable(qmap_mesh_tests mesh_test.cpp volume_test.cpp)
  target_link_libraries(qmap_mesh_tests PRIVATE qmap_mesh_testmeshes GTest::gtest_main)
  target_compile_options(qmap_mesh_tests PRIVATE ${QMAP_TOOLS_WARNINGS})
  gtest_discover_tests(qmap_mesh_tests TEST_PREFIX "tools.qmap-mesh." PROPERTIES LABELS unit)

  add_executable(qmap-mesh-testdata testdata_main.cpp)
  target_link_libraries(qmap-mesh-testdata PRIVATE qmap_mesh_testmeshes)

  find_program(QMAP_STOCK_POVRAY povray PATHS /usr/bin NO_DEFAULT_PATH)
  set(_cases off_cube obj_quads ply_ico stl_tetra inverted open_square crease_flags
             bad_garbage bad_empty bad_index bad_truncated bad_missing bad_extension
             bad_usage keep_existing_on_failure overwrite_existing bad_output_dir
             volume_box volume_bad_header volume_empty volume_usage volume_overwrite)
  if(QMAP_STOCK_POVRAY)
    list(APPEND _cases povray_cube povray_ico povray_empty_edges povray_volume)
  endif()
  qmap_add_cli_tests(PREFIX tools.qmap-mesh.cli PROGRAM qmap-mesh
    TESTDATA qmap-mesh-testdata SCRIPT mesh_cli_test.cmake
    CASES ${_cases} DEFINES POVRAY=${QMAP_STOCK_POVRAY})
endif()

qmap_povray_home_tests()  # cmake/QMapPovrayHome.cmake
