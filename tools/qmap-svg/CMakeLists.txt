# qmap-svg: povray-qmap's AOV layers (OpenEXR, OpenImageIO) to an SVG drawing for pen plotters.
add_library(qmap_svg_core STATIC
  aov.cpp
  trace.cpp
  paths.cpp
  drawing.cpp
  svg_args.cpp
  convert.cpp)
target_include_directories(qmap_svg_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(qmap_svg_core PUBLIC qmap_tool_common OpenImageIO::OpenImageIO)
target_compile_options(qmap_svg_core PRIVATE ${QMAP_TOOLS_WARNINGS})

add_executable(qmap-svg main.cpp)
target_link_libraries(qmap-svg PRIVATE qmap_svg_core)
target_compile_options(qmap-svg PRIVATE ${QMAP_TOOLS_WARNINGS})
set_target_properties(qmap-svg PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${QMAP_TOOLS_BIN_DIR})
install(TARGETS qmap-svg RUNTIME DESTINATION bin COMPONENT tools)

# Synthetic AOV layers (a hatched sphere, test_aov.h) for the tests and bench/svg.sh.
add_library(qmap_svg_testdata STATIC test_aov.cpp)
target_link_libraries(qmap_svg_testdata PUBLIC qmap_svg_core)
add_executable(qmap-svg-testdata testdata_main.cpp)
target_link_libraries(qmap-svg-testdata PRIVATE qmap_svg_testdata)
set_target_properties(qmap-svg-testdata PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${QMAP_TOOLS_BIN_DIR})

if(QMAP_BUILD_TESTS)
  add_executable(qmap_svg_tests svg_unit_test.cpp)
  target_link_libraries(qmap_svg_tests PRIVATE qmap_svg_testdata GTest::gtest_main)
  target_compile_options(qmap_svg_tests PRIVATE ${QMAP_TOOLS_WARNINGS})
  gtest_discover_tests(qmap_svg_tests TEST_PREFIX "tools.qmap-svg." PROPERTIES LABELS unit)

  # The real program on synthetic layers, its SVG rasterised by rsvg-convert (Debian's
  # librsvg2-bin, scripts/setup.sh): "Not Run" without it.
  find_program(QMAP_RSVG_CONVERT rsvg-convert)
  if(NOT QMAP_RSVG_CONVERT)
    set(QMAP_RSVG_CONVERT /usr/bin/rsvg-convert)
  endif()
  add_executable(qmap_svg_cli_tests svg_cli_test.cpp)
  target_link_libraries(qmap_svg_cli_tests PRIVATE qmap_svg_testdata GTest::gtest_main)
  target_compile_definitions(qmap_svg_cli_tests PRIVATE
    QMAP_SVG_EXE="$<TARGET_FILE:qmap-svg>"
    QMAP_SVG_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/cli-work"
    QMAP_RSVG_CONVERT="${QMAP_RSVG_CONVERT}"
    QMAP_PROJECT_VERSION="${PROJECT_VERSION}")
  target_compile_options(qmap_svg_cli_tests PRIVATE ${QMAP_TOOLS_WARNINGS})
  add_dependencies(qmap_svg_cli_tests qmap-svg)
  gtest_discover_tests(qmap_svg_cli_tests TEST_PREFIX "tools.qmap-svg.cli."
    PROPERTIES LABELS unit REQUIRED_FILES ${QMAP_RSVG_CONVERT})

  # Real renders with their AOV layers (povray-qmap +QAV): the demo, a mesh and an
  # isosurface scene (fig14_bunny_mesh.pov needs bunny.inc, which the build's ALL makes). "Not Run" while povray-qmap does not exist; each test skips while the
  # povray-qmap it runs writes no AOV layers.
  if(NOT QMAP_POVRAY_EXECUTABLE)
    set(QMAP_POVRAY_EXECUTABLE ${QMAP_TOOLS_BIN_DIR}/povray-qmap)
  endif()
  get_filename_component(_qmap_top ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
  add_executable(qmap_svg_render_tests svg_render_test.cpp)
  target_link_libraries(qmap_svg_render_tests PRIVATE qmap_svg_testdata GTest::gtest_main)
  target_compile_definitions(qmap_svg_render_tests PRIVATE
    QMAP_SVG_EXE="$<TARGET_FILE:qmap-svg>"
    QMAP_SVG_RENDER_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/render-work"
    QMAP_RSVG_CONVERT="${QMAP_RSVG_CONVERT}"
    QMAP_POVRAY="${QMAP_POVRAY_EXECUTABLE}"
    QMAP_SCENE_DIR="${_qmap_top}/scenes"
    QMAP_INCLUDE_DIR="${_qmap_top}/include_files")
  target_compile_options(qmap_svg_render_tests PRIVATE ${QMAP_TOOLS_WARNINGS})
  add_dependencies(qmap_svg_render_tests qmap-svg)
  if(TARGET povray-qmap)
    add_dependencies(qmap_svg_render_tests povray-qmap)
  endif()
  gtest_discover_tests(qmap_svg_render_tests TEST_PREFIX "tools.qmap-svg."
    PROPERTIES LABELS render ENVIRONMENT "HOME=${QMAP_POVRAY_HOME}"
    REQUIRED_FILES "${QMAP_POVRAY_EXECUTABLE};${QMAP_RSVG_CONVERT}")
endif()
