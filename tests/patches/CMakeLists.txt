# The patch series' rules (issue 28): tests/patches/series_check.sh pushes pov_patch/ one
# patch at a time onto Debian's pristine povray source, the one scripts/build-povray.sh
# fetched into the build directory (.povray-fetch/*.dsc, or $POVRAY_DSC; failing that, the
# build tree's quilt backups), and fails on a patch that removes or rewrites a line an
# earlier patch added, on a series that does not list exactly the folder's patches, on a
# DEP-3 header without a Changes list that names each touched file, and on trace.cpp in more
# than three patches. Skipped (77) where no pristine source is at hand (no POV-Ray build).
# Skipped, too, without quilt (scripts/setup.sh installs it).
# TraceRay keeps FindIntersection inline (trace_ray_inlining.sh): what the lines add to
# trace.cpp can make GCC call it out of line, a cost to every ray of every render.
if(QMAP_BUILD_POVRAY)
  add_test(NAME patches.trace_ray_inlining
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/trace_ray_inlining.sh ${CMAKE_BINARY_DIR}/bin/povray-qmap)
  set_tests_properties(patches.trace_ray_inlining PROPERTIES
    LABELS unit SKIP_RETURN_CODE 77 TIMEOUT 60
    REQUIRED_FILES ${CMAKE_BINARY_DIR}/bin/povray-qmap)
endif()

find_program(QMAP_SERIES_PYTHON3 python3)
if(NOT QMAP_SERIES_PYTHON3)
  message(STATUS "python3 not found: patches.series_check is not registered")
  return()
endif()
add_test(NAME patches.series_check
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/series_check.sh
          --patches ${PROJECT_SOURCE_DIR}/pov_patch
          --build ${CMAKE_BINARY_DIR}
          --work ${CMAKE_CURRENT_BINARY_DIR}/series_check)
set_tests_properties(patches.series_check PROPERTIES
  LABELS unit SKIP_RETURN_CODE 77 TIMEOUT 300)
