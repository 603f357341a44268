# A sanitizer build of libqmap, its unit tests and the fuzz harness's corpus
# replay (tests/hardening, scripts/sanitize.sh). Configured on its own:
#   cmake -S tests/hardening/sanitize -B build-asan -DQMAP_SANITIZE=address,undefined
#   cmake -S tests/hardening/sanitize -B build-tsan -DQMAP_SANITIZE=thread
# then build/libqmap/qmap_tests and build/qmap_params_replay fuzz/corpus/params.
cmake_minimum_required(VERSION 3.18)
project(qmap_sanitize LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
get_filename_component(QMAP_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../../.. ABSOLUTE)

set(QMAP_SANITIZE "address,undefined" CACHE STRING "-fsanitize= list (address,undefined | thread)")
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()
set(_san -fsanitize=${QMAP_SANITIZE})
if(QMAP_SANITIZE MATCHES "undefined")
  # GCC leaves float-cast-overflow out of "undefined" (Clang includes it):
  # a NaN or huge double cast to an integer is the hot path's likeliest UB.
  list(APPEND _san -fsanitize=float-cast-overflow -fno-sanitize-recover=all)
endif()
add_compile_options(${_san} -fno-omit-frame-pointer -O1 -g1)  # -g1: line tables for the reports
add_link_options(${_san})

set(QMAP_BUILD_TESTS ON)
set(QMAP_BUILD_BENCH OFF)
enable_testing()
add_subdirectory(${QMAP_ROOT}/libqmap libqmap)

add_executable(qmap_params_replay ${QMAP_ROOT}/fuzz/qmap_params_fuzz.cpp ${QMAP_ROOT}/fuzz/replay_main.cpp)
target_link_libraries(qmap_params_replay PRIVATE qmap::qmap)
