# Render-farm tests (issue 8): qmap-farm renders animations as a Slurm job array on a
# single-node Slurm cluster that it brings up on localhost (own munged, private ports).
#
# Tests (label "farm"), run in this order by fixtures:
#   farm.cluster.start   qmap-farm local-cluster start            (FIXTURES_SETUP farm_cluster)
#   farm.direct          both animations rendered directly, for reference (farm_direct)
#   farm.render          scenes/fig01_style_animation (.ini, 24 frames, 96x72) through the
#                        cluster, 2 frames per task: the same file names and pixel-identical
#                        frames (qmap-compare) as the direct render; a rerun submits nothing;
#                        an --frames subset of the .ini keeps its frame numbers and clock
#   farm.kill_rerun      farm_anim.pov, --frames 0-11: one task scancel'ed and another's
#                        povray killed mid-frame are reported with their logs and leave no
#                        partial frame; a damaged frame is noticed; the rerun renders only
#                        those 3 frames and the set is complete and identical to the direct one
#   farm.sheet           contact sheet (oiiotool); video with ffmpeg, or its clear absence
#   farm.cluster.stop    qmap-farm local-cluster stop; no daemon left (FIXTURES_CLEANUP)
# The cluster is stopped by farm.cluster.stop even when a test fails.
#
# Needs root and Debian's slurm-wlm and munge, oiiotool (openimageio-tools), the patched
# binary (QMAP_POVRAY_EXECUTABLE) and qmap-compare. Also configures on its own:
#   cmake -S tests/farm -B build-farm-tests -DQMAP_POVRAY_EXECUTABLE=/path/povray-qmap \
#         -DQMAP_COMPARE_EXECUTABLE=/path/qmap-compare
#   ctest --test-dir build-farm-tests -L farm
cmake_minimum_required(VERSION 3.18)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(povray_qmap_farm_tests NONE)
endif()
include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/QMapTestDirectory.cmake)
if(NOT QMAP_COMPARE_EXECUTABLE)
  if(TARGET qmap-compare)
    set(QMAP_COMPARE_EXECUTABLE $<TARGET_FILE:qmap-compare>)
  else()
    set(QMAP_COMPARE_EXECUTABLE ${CMAKE_BINARY_DIR}/bin/qmap-compare)
  endif()
endif()
set(QMAP_FARM_MESH_SAMPLES_DIR /usr/share/doc/povray/examples/camera/mesh_camera CACHE PATH
    "POV-Ray sample directory holding vase1.inc (Debian package povray-examples)")

set(_work ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${_work})
# munge's socket path must stay short (< 108 bytes): the cluster's state lives in /tmp,
# in a folder named after this build folder so that two build trees never share one.
string(MD5 _hash "${CMAKE_CURRENT_BINARY_DIR}")
string(SUBSTRING "${_hash}" 0 10 _hash)
set(_state /tmp/qmap-farm-ctest-${_hash})

# the copy in bin/ (tools/qmap-farm/CMakeLists.txt) when it is built, else the source script
if(TARGET qmap-farm AND QMAP_FARM_EXECUTABLE)
  set(_farm ${QMAP_FARM_EXECUTABLE})
else()
  set(_farm ${QMAP_TOP_DIR}/tools/qmap-farm/qmap-farm)
endif()
set(_env
  QMAP_FARM=${_farm}
  QMAP_POVRAY=${QMAP_POVRAY_EXECUTABLE}
  QMAP_COMPARE=${QMAP_COMPARE_EXECUTABLE}
  FARM_STATE=${_state}
  FARM_WORK=${_work}
  FARM_SCENES=${QMAP_TOP_DIR}/scenes
  FARM_TESTS=${CMAKE_CURRENT_SOURCE_DIR}
  FARM_MESH_DIR=${QMAP_FARM_MESH_SAMPLES_DIR})
set(_run bash ${CMAKE_CURRENT_SOURCE_DIR}/farm_test.sh)

function(qmap_farm_test name case)
  add_test(NAME farm.${name} COMMAND ${_run} ${case})
  set_tests_properties(farm.${name} PROPERTIES LABELS "farm" ENVIRONMENT "${_env}")
endfunction()

qmap_farm_test(cluster.start start)
qmap_farm_test(direct direct)
qmap_farm_test(render render)
qmap_farm_test(kill_rerun kill-rerun)
qmap_farm_test(sheet sheet)
qmap_farm_test(cluster.stop stop)
set_tests_properties(farm.cluster.start PROPERTIES FIXTURES_SETUP farm_cluster TIMEOUT 120)
set_tests_properties(farm.direct PROPERTIES FIXTURES_SETUP farm_direct TIMEOUT 300
                     REQUIRED_FILES "${QMAP_POVRAY_EXECUTABLE}")
set_tests_properties(farm.render PROPERTIES FIXTURES_REQUIRED "farm_cluster;farm_direct"
                     FIXTURES_SETUP farm_frames TIMEOUT 900)
set_tests_properties(farm.kill_rerun PROPERTIES FIXTURES_REQUIRED "farm_cluster;farm_direct"
                     TIMEOUT 900)
set_tests_properties(farm.sheet PROPERTIES FIXTURES_REQUIRED farm_frames TIMEOUT 120)
set_tests_properties(farm.cluster.stop PROPERTIES FIXTURES_CLEANUP farm_cluster TIMEOUT 120)

qmap_povray_home_tests()  # cmake/QMapPovrayHome.cmake
