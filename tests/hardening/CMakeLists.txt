# Hardening tests (issue 6): sanitizers, resource bounds, I/O restrictions, and
# the fuzz corpora replayed as regressions. See fuzz/README.md.
#
#   hardening.asan_ubsan_unit   libqmap + its unit tests + the fuzz corpus replay, built
#                               with -fsanitize=address,undefined in a sub-build
#                               (labels unit;hardening: CI runs it; ~2 min cold, ccache warm ~30 s)
#   hardening.libfuzzer         fuzz/run.sh --params: the libFuzzer harness built with clang,
#                               the corpus replayed, 20 s of fuzzing (unit; 77 without clang)
#   hardening.tsan_verdict      sanitize.sh --tsan-render's verdict on synthetic reports (unit)
#   hardening.qmap_memory       bytes per Q-map against the paper's 41 + |H| numbers (unit)
#   hardening.many_qmaps        a 10,000-Q-map scene parses and renders (render)
#   hardening.quiet_console     a plain render's console: no missing user povray.conf, one line
#                               without a display (render)
#   hardening.io_restrictions   povray.conf I/O restrictions: povray-qmap == stock (render)
#   hardening.parser_corpus     fuzz/corpus/parser through povray-qmap: no signal, hang, NaN (render)
# The TSan runs (libqmap's threaded tests; a TSan POV-Ray with +WT2) are in
# scripts/sanitize.sh, not here: they cost a build each.
get_filename_component(QMAP_HARDENING_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

add_test(NAME hardening.asan_ubsan_unit
  COMMAND ${CMAKE_COMMAND}
    -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/sanitize
    -DBIN=${CMAKE_CURRENT_BINARY_DIR}/asan-ubsan
    -DSANITIZE=address,undefined
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX=${CMAKE_CXX_COMPILER}
    -DROOT=${QMAP_HARDENING_ROOT}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/sanitize_test.cmake)
set_tests_properties(hardening.asan_ubsan_unit PROPERTIES LABELS "unit;hardening" TIMEOUT 1200)

# scripts/sanitize.sh --tsan-render's verdict, on synthetic TSan reports (unit)
add_test(NAME hardening.tsan_verdict
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tsan_verdict_test.sh ${QMAP_HARDENING_ROOT}/scripts/tsan-verdict.sh
          ${CMAKE_CURRENT_BINARY_DIR}/tsan_verdict)
set_tests_properties(hardening.tsan_verdict PROPERTIES LABELS "unit;hardening")

# The libqmap fuzzer itself (libFuzzer, clang): built from libqmap's own source list by
# fuzz/run.sh, then run on the corpus (every input replayed) and for 20 s beyond it, with
# ASan + UBSan. Skipped (77) where clang++ is not installed.
add_test(NAME hardening.libfuzzer
  COMMAND ${CMAKE_COMMAND} -E env QMAP_BUILD_DIR=${CMAKE_CURRENT_BINARY_DIR}/libfuzzer FUZZ_SEED=1
          ${QMAP_HARDENING_ROOT}/fuzz/run.sh 20 --params)
set_tests_properties(hardening.libfuzzer PROPERTIES LABELS "unit;hardening" TIMEOUT 900 SKIP_RETURN_CODE 77)

add_executable(qmap_memory qmap_memory.cpp)
target_link_libraries(qmap_memory PRIVATE qmap::qmap)
target_include_directories(qmap_memory PRIVATE ${PROJECT_SOURCE_DIR}/libqmap/src)
add_test(NAME hardening.qmap_memory COMMAND qmap_memory)
set_tests_properties(hardening.qmap_memory PROPERTIES LABELS "unit;hardening")

if(QMAP_BUILD_POVRAY)
  set(_povray ${CMAKE_BINARY_DIR}/bin/povray-qmap)
  add_test(NAME hardening.many_qmaps
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/many_qmaps.sh ${_povray} ${CMAKE_CURRENT_BINARY_DIR}/many_qmaps 10000)
  set_tests_properties(hardening.many_qmaps PROPERTIES
    LABELS "render;hardening" REQUIRED_FILES ${_povray} TIMEOUT 600)

  add_test(NAME hardening.quiet_console
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/quiet_console.sh ${_povray} /usr/bin/povray ${CMAKE_CURRENT_BINARY_DIR}/quiet_console)
  set_tests_properties(hardening.quiet_console PROPERTIES
    LABELS "render;hardening" REQUIRED_FILES "${_povray};/usr/bin/povray" TIMEOUT 300)

  add_test(NAME hardening.io_restrictions
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/io_restrictions.sh /usr/bin/povray ${_povray}
            ${QMAP_HARDENING_ROOT}/include_files ${CMAKE_CURRENT_BINARY_DIR}/io_restrictions)
  set_tests_properties(hardening.io_restrictions PROPERTIES
    LABELS "render;hardening" REQUIRED_FILES "${_povray};/usr/bin/povray" TIMEOUT 300)

  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND)
    add_test(NAME hardening.parser_corpus
      COMMAND ${Python3_EXECUTABLE} ${QMAP_HARDENING_ROOT}/fuzz/parser_fuzz.py --povray ${_povray}
              --replay ${QMAP_HARDENING_ROOT}/fuzz/corpus/parser ${CMAKE_CURRENT_SOURCE_DIR}/scenes)
    set_tests_properties(hardening.parser_corpus PROPERTIES
      LABELS "render;hardening" REQUIRED_FILES ${_povray} TIMEOUT 600)
  endif()
endif()

qmap_povray_home_tests()  # cmake/QMapPovrayHome.cmake
