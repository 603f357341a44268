# Benchmark scripts kept from rotting: bench/aa.sh (issue 10) in its smoke mode, 32x24,
# one run. The test checks that the table is written and well-formed, never the timings.
find_program(QMAP_PYTHON3 python3)
if(NOT QMAP_PYTHON3)
  message(STATUS "python3 not found: bench.aa.smoke is not registered")
  return()
endif()

add_test(NAME bench.aa.smoke
  COMMAND ${QMAP_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/aa_smoke_check.py
          --aa ${PROJECT_SOURCE_DIR}/bench/aa.sh
          --build ${CMAKE_BINARY_DIR}
          --out ${CMAKE_CURRENT_BINARY_DIR}/aa-smoke)
set_tests_properties(bench.aa.smoke PROPERTIES
  LABELS render
  REQUIRED_FILES "${QMAP_POVRAY_EXECUTABLE};${CMAKE_BINARY_DIR}/bin/qmap-compare"
  TIMEOUT 300)

qmap_povray_home_tests()  # cmake/QMapPovrayHome.cmake
