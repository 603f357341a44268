# Render tests: povray-qmap against Debian's stock POV-Ray, compared pixel by pixel
# (OpenImageIO), and the scene-language contract's error cases.
#
# Every test renders with the binary named by QMAP_POVRAY_EXECUTABLE (the patched
# povray-qmap, from cmake/povray.cmake) and, for comparisons, QMAP_STOCK_POVRAY
# (/usr/bin/povray). ctest reports a test as "Not Run" while the patched binary does
# not exist. Labels: every test has "render"; the all-sample-scenes parse sweep also has
# "slow" (CI runs `ctest -LE slow`).
#
# The directory also configures on its own, to develop the harness against stock
# POV-Ray alone:
#   cmake -S tests/render -B build-render -DQMAP_POVRAY_EXECUTABLE=/usr/bin/povray
cmake_minimum_required(VERSION 3.18)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(povray_qmap_render_tests LANGUAGES CXX)
endif()
include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/QMapTestDirectory.cmake)
if(NOT TARGET qmap_tool_common)  # on its own: running programs, files (tools/common)
  add_subdirectory(${QMAP_TOP_DIR}/tools/common ${CMAKE_CURRENT_BINARY_DIR}/tools-common)
endif()
set(QMAP_STOCK_POVRAY /usr/bin/povray CACHE FILEPATH
    "Stock POV-Ray 3.7 the render tests compare povray-qmap against")
set(QMAP_POV_EXAMPLES_DIR /usr/share/doc/povray/examples CACHE PATH
    "POV-Ray's sample scenes (Debian package povray-examples)")

find_package(GTest CONFIG REQUIRED)
include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/QMapOpenImageIO.cmake)

add_executable(qmap_render_test
  povray_runner.cpp
  image_compare.cpp
  sample_scenes_test.cpp
  hatch_test.cpp
  filter_test.cpp
  coherence_test.cpp
  threads_test.cpp
  isa_test.cpp
  parse_errors_test.cpp
  qmap_inc_test.cpp
  operator_bands_test.cpp
  frame_adaptation_test.cpp
  figures_test.cpp
  screen_test.cpp
  pattern_test.cpp
  tone_test.cpp
  blend_test.cpp
)
target_link_libraries(qmap_render_test PRIVATE qmap_tool_common GTest::gtest_main
                      OpenImageIO::OpenImageIO)
target_compile_definitions(qmap_render_test PRIVATE
  QMAP_POVRAY_DEFAULT="${QMAP_POVRAY_EXECUTABLE}"
  QMAP_POVRAY_STOCK_DEFAULT="${QMAP_STOCK_POVRAY}"
  QMAP_INCLUDE_DIR_DEFAULT="${QMAP_TOP_DIR}/include_files"
  QMAP_POV_EXAMPLES_DIR_DEFAULT="${QMAP_POV_EXAMPLES_DIR}"
  QMAP_RENDER_SCENE_DIR_DEFAULT="${CMAKE_CURRENT_SOURCE_DIR}/scenes"
  QMAP_RENDER_WORK_DIR_DEFAULT="${CMAKE_CURRENT_BINARY_DIR}/work"
  QMAP_FIGURE_SCENE_DIR_DEFAULT="${QMAP_TOP_DIR}/scenes"
  QMAP_SCENE_MESH_DIR_DEFAULT="${QMAP_SCENE_MESH_DIR}"
)
if(TARGET povray-qmap)
  add_dependencies(qmap_render_test povray-qmap)  # build the binary before its tests
endif()
if(TARGET scene-meshes)
  add_dependencies(qmap_render_test scene-meshes)  # Fig. 5 reads the skull and its voxels
endif()

include(GoogleTest)
# Discovery only lists the tests (--gtest_list_tests); it needs no POV-Ray.
gtest_discover_tests(qmap_render_test
  TEST_FILTER "-Slow*"
  DISCOVERY_TIMEOUT 30
  PROPERTIES
    LABELS render
    ENVIRONMENT "HOME=${QMAP_POVRAY_HOME}"
    REQUIRED_FILES "${QMAP_POVRAY_EXECUTABLE}"
    TIMEOUT 600
)
# The slow sweep is one test, registered by hand (gtest_discover_tests flattens a
# list-valued LABELS property).
add_test(NAME SlowReservedWords.EverySampleSceneParsesAlike
         COMMAND qmap_render_test --gtest_filter=SlowReservedWords.*)
set_tests_properties(SlowReservedWords.EverySampleSceneParsesAlike PROPERTIES
  LABELS "render;slow"
  REQUIRED_FILES "${QMAP_POVRAY_EXECUTABLE}"
  TIMEOUT 3600
)

qmap_povray_home_tests()  # cmake/QMapPovrayHome.cmake

# Feature lines (issue 16): lines_test.cpp measures the lines in the picture (scenes/lines.pov).
target_sources(qmap_render_test PRIVATE lines_test.cpp)

# Ray differentials through refraction (issue 29): differentials_test.cpp measures the
# footprint behind a glass ball (scenes/lens.pov, libqmap's QMAP_TEST_FOOTPRINT hook) and
# the width of a line seen through it.
target_sources(qmap_render_test PRIVATE differentials_test.cpp)

# Figures in motion (issue 17): Fig. 3's face, Fig. 14's falling bottle and marble Venus, and
# the mesh scenes rendered from any folder with +I alone (figures_motion_test.cpp).
target_sources(qmap_render_test PRIVATE figures_motion_test.cpp)
# Binary textures (pattern_test.cpp): the shipped stroke texture is what its generator writes.
add_test(NAME scripts.stroke_texture
         COMMAND python3 ${QMAP_TOP_DIR}/scripts/gen-stroke-texture.py --check
                 ${QMAP_TOP_DIR}/include_files/qmap_strokes.png)
set_tests_properties(scripts.stroke_texture PROPERTIES LABELS unit)

# AOV output (issue 32): aov_test.cpp reads the OpenEXR layers of scenes/aov.pov (OpenImageIO).
target_sources(qmap_render_test PRIVATE aov_test.cpp)
