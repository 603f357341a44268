# cmake/QMapCliTest.cmake: the command-line tests of the tools (qmap-compare, qmap-mesh), one
# CTest test per CASE of a CMake script that runs the real binary on files a test-data writer
# made, and checks exit codes, messages and outputs.
#
# In a CMakeLists.txt (include this file, then):
#   qmap_add_cli_tests(PREFIX tools.qmap-compare.cli PROGRAM qmap-compare
#                      TESTDATA qmap-compare-testdata SCRIPT compare_cli_test.cmake
#                      CASES identical usage ... [DEFINES POVRAY=/usr/bin/povray ...])
#   registers PREFIX.testdata (runs `TESTDATA DIR`, a fixture) and PREFIX.<case> for each
#   case, label "unit". Each case runs
#     cmake -DCASE=<case> -DPROGRAM=<file of PROGRAM> -DDATA=<DIR> -DWORK=<empty dir>
#           -D<each of DEFINES> -P SCRIPT
#
# In such a SCRIPT (include this file first): WORK is emptied, and
#   run(<expected exit code> ARGS...)   runs PROGRAM ARGS; fails unless it exits so; sets OUT
#                                       (stdout, stripped) and ERR (stderr) in the caller
#   expect_match(TEXT REGEX)            fails unless TEXT matches REGEX
#   expect_only_files([NAME...])        fails unless WORK holds exactly these files
if(CMAKE_SCRIPT_MODE_FILE)
  foreach(_qmap_var CASE PROGRAM DATA WORK)
    if(NOT DEFINED ${_qmap_var})
      message(FATAL_ERROR "${CMAKE_SCRIPT_MODE_FILE}: -D${_qmap_var}=... is missing")
    endif()
  endforeach()
  file(REMOVE_RECURSE "${WORK}")
  file(MAKE_DIRECTORY "${WORK}")

  function(run expected)
    execute_process(COMMAND "${PROGRAM}" ${ARGN}
      RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc STREQUAL "${expected}")
      get_filename_component(name "${PROGRAM}" NAME)
      message(FATAL_ERROR "${name} ${ARGN}\nexit ${rc}, expected ${expected}\nstdout: ${out}\nstderr: ${err}")
    endif()
    string(STRIP "${out}" out)
    set(OUT "${out}" PARENT_SCOPE)
    set(ERR "${err}" PARENT_SCOPE)
  endfunction()

  function(expect_match text regex)
    if(NOT text MATCHES "${regex}")
      message(FATAL_ERROR "expected to match '${regex}':\n${text}")
    endif()
  endfunction()

  function(expect_only_files)
    file(GLOB left RELATIVE "${WORK}" "${WORK}/*" "${WORK}/.*")
    list(SORT left)
    set(want ${ARGN})
    list(SORT want)
    if(NOT "${left}" STREQUAL "${want}")
      message(FATAL_ERROR "files in ${WORK}: '${left}', expected '${want}'")
    endif()
  endfunction()
else()
  function(qmap_add_cli_tests)
    cmake_parse_arguments(PARSE_ARGV 0 arg "" "PREFIX;PROGRAM;TESTDATA;SCRIPT" "CASES;DEFINES")
    set(data ${CMAKE_CURRENT_BINARY_DIR}/cli-data)
    add_test(NAME ${arg_PREFIX}.testdata COMMAND ${arg_TESTDATA} ${data})
    set_tests_properties(${arg_PREFIX}.testdata PROPERTIES
      FIXTURES_SETUP ${arg_PREFIX}.data LABELS unit)
    set(defines "")
    foreach(d IN LISTS arg_DEFINES)
      list(APPEND defines -D${d})
    endforeach()
    get_filename_component(script ${arg_SCRIPT} ABSOLUTE)
    foreach(c IN LISTS arg_CASES)
      add_test(NAME ${arg_PREFIX}.${c}
        COMMAND ${CMAKE_COMMAND}
          -DCASE=${c}
          -DPROGRAM=$<TARGET_FILE:${arg_PROGRAM}>
          -DDATA=${data}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli-work/${c}
          ${defines}
          -P ${script})
      set_tests_properties(${arg_PREFIX}.${c} PROPERTIES
        FIXTURES_REQUIRED ${arg_PREFIX}.data LABELS unit)
    endforeach()
  endfunction()
endif()
