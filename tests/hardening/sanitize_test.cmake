# ctest driver: configure and build tests/hardening/sanitize with one
# -fsanitize= list in a build directory of its own, then run libqmap's unit
# tests (optionally a gtest filter) and replay the fuzz corpus under it.
#   cmake -DSRC=.. -DBIN=.. -DSANITIZE=address,undefined -DGENERATOR=Ninja
#         -DCXX=c++ -DROOT=<repo> [-DFILTER=*Thread*] -P sanitize_test.cmake
foreach(v SRC BIN SANITIZE GENERATOR CXX ROOT)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "sanitize_test.cmake: ${v} not set")
  endif()
endforeach()
string(TIMESTAMP t0 "%s")
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    list(JOIN ARGN " " cmd)
    message(FATAL_ERROR "failed (${rc}): ${cmd}")
  endif()
endfunction()
run(${CMAKE_COMMAND} -S ${SRC} -B ${BIN} -G ${GENERATOR} -DCMAKE_CXX_COMPILER=${CXX}
    -DQMAP_SANITIZE=${SANITIZE})
if(NOT DEFINED JOBS)
  set(JOBS 2)
endif()
# The sub-build compiles with -g1: ccache then keys on the build directory
# unless told not to, so that a fresh BIN still hits the cache.
set(ENV{CCACHE_NOHASHDIR} "1")
run(${CMAKE_COMMAND} --build ${BIN} -j ${JOBS})
string(TIMESTAMP t1 "%s")
set(ENV{ASAN_OPTIONS} "detect_leaks=1:abort_on_error=0:halt_on_error=1")
set(ENV{UBSAN_OPTIONS} "print_stacktrace=1:halt_on_error=1")
set(ENV{TSAN_OPTIONS} "halt_on_error=1:second_deadlock_stack=1")
if(DEFINED FILTER)
  run(${BIN}/libqmap/qmap_tests --gtest_brief=1 --gtest_filter=${FILTER})
else()
  run(${BIN}/libqmap/qmap_tests --gtest_brief=1)
endif()
if(NOT SANITIZE MATCHES "thread")
  run(${BIN}/qmap_params_replay ${ROOT}/fuzz/corpus/params)
endif()
string(TIMESTAMP t2 "%s")
math(EXPR build_s "${t1} - ${t0}")
math(EXPR run_s "${t2} - ${t1}")
message(STATUS "sanitize (${SANITIZE}): build ${build_s} s, tests ${run_s} s")
