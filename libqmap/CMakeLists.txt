# libqmap: Q-mapping (P. Hall, CGF 18(1) 1999) as a renderer-independent library.
# Works standalone (cmake -S libqmap) and as add_subdirectory of the superbuild.
cmake_minimum_required(VERSION 3.18)
project(qmap VERSION 0.1.0 LANGUAGES CXX)

set(QMAP_TOP_LEVEL OFF)
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(QMAP_TOP_LEVEL ON)
endif()

if(QMAP_TOP_LEVEL)
  include(cmake/QMapProjectDefaults.cmake)  # C++17, Release unless chosen
  option(QMAP_BUILD_TESTS "Build the unit tests" ON)
  option(QMAP_BUILD_BENCH "Build the Google Benchmark programs" ON)
  if(QMAP_BUILD_TESTS)
    enable_testing()
  endif()
endif()

# Debian's multi-arch layout (lib/<triplet>) for libqmap.a, its CMake package and qmap.pc,
# whatever the prefix: the compiler's, find_package's and pkg-config's default paths hold
# <prefix>/lib/<triplet> for /usr and /usr/local alike (GNUInstallDirs itself picks it
# only for the prefix /usr, and CPack packages for /usr from a /usr/local build).
if(CMAKE_LIBRARY_ARCHITECTURE AND NOT DEFINED CACHE{CMAKE_INSTALL_LIBDIR})
  set(CMAKE_INSTALL_LIBDIR "lib/${CMAKE_LIBRARY_ARCHITECTURE}" CACHE PATH
      "Object code libraries (lib/<multi-arch triplet>)")
endif()
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(glm CONFIG REQUIRED)

# ---- the library ------------------------------------------------------------
set(QMAP_SOURCES
  src/format.cpp
  src/transform.cpp
  src/adaptation.cpp
  src/noise_box.cpp
  src/squiggle.cpp
  src/fracture.cpp
  src/slab_set.cpp
  src/marks.cpp
  src/composite.cpp
  src/validate.cpp
  src/band_table.cpp
  src/qmap.cpp
  src/reader.cpp
  src/shade_path.cpp
  src/stack.cpp
  src/lines.cpp
  src/line_cells.cpp
  src/lines_reader.cpp
  src/screen.cpp
  src/tone.cpp
  src/blend.cpp
  src/aov.cpp
  src/version.cpp
)
add_library(qmap STATIC ${QMAP_SOURCES})
add_library(qmap::qmap ALIAS qmap)
target_compile_features(qmap PUBLIC cxx_std_17)
target_include_directories(qmap PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(qmap PUBLIC glm::glm)
# qmap/version.h: libqmap's version, and the enclosing project's (the top-level
# project() of a superbuild, CMAKE_PROJECT_VERSION; libqmap's own when alone).
set(QMAP_ENCLOSING_VERSION "${CMAKE_PROJECT_VERSION}")
if(NOT QMAP_ENCLOSING_VERSION)
  set(QMAP_ENCLOSING_VERSION "${PROJECT_VERSION}")
endif()
set_source_files_properties(src/version.cpp PROPERTIES COMPILE_DEFINITIONS
  "QMAP_LIBRARY_VERSION=\"${PROJECT_VERSION}\";QMAP_ENCLOSING_PROJECT_VERSION=\"${QMAP_ENCLOSING_VERSION}\"")
# Each source its own translation unit: the hot path's inlining does not
# depend on the build's layout. src/shade_path.cpp holds the whole data path
# of a shading point (Stack::shade, QMap::coverage, inside and composite,
# the slab kernel, the squiggle, the noise boxes, the fracture and the
# compositing) and includes the headers of its inline code, so that each
# path's entry (flattened) compiles into one function.
set_target_properties(qmap PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(QMAP_WARNINGS -Wall -Wextra -Wpedantic)
endif()
# -fno-math-errno: sqrt need not set errno (no value changes). -ffp-contract=off:
# no product fused into a sum where the flags allow FMA (-march=native), so that
# both paths (include/qmap/isa.h) keep the same bits.
target_compile_options(qmap PRIVATE ${QMAP_WARNINGS} $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-math-errno -ffp-contract=off>)

# ---- the AVX2 path (include/qmap/isa.h, src/isa_path.h) --------------------
# src/shade_path.cpp once more, with -mavx2 (FMA off, -ffp-contract=off as
# for the baseline) and QMAP_ISA_NS=avx2: its functions are those of
# namespace qmap::detail::avx2, and the hot classes' member templates for
# its tag qmap::detail::avx2::Isa, so that none of them can stand in for
# the baseline's (tests/isa_paths.sh checks its symbols). stack.cpp takes
# its entry on a CPU with AVX2. x86-64 with GCC or Clang only.
option(QMAP_AVX2_PATH "Build libqmap's AVX2 path, taken at run time on a CPU with AVX2" ON)
set(QMAP_HAS_AVX2 OFF)
if(QMAP_AVX2_PATH AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(QMAP_HAS_AVX2 ON)
endif()
if(QMAP_HAS_AVX2)
  add_library(qmap_avx2_path OBJECT src/shade_path.cpp)
  target_include_directories(qmap_avx2_path PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(qmap_avx2_path PRIVATE glm::glm)
  target_compile_features(qmap_avx2_path PRIVATE cxx_std_17)
  set_target_properties(qmap_avx2_path PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_definitions(qmap_avx2_path PRIVATE QMAP_ISA_NS=avx2 QMAP_ISA_BASELINE=0 QMAP_HAS_AVX2_PATH=1)
  target_compile_options(qmap_avx2_path PRIVATE ${QMAP_WARNINGS} -fno-math-errno -ffp-contract=off -mavx2 -mno-fma)
  target_sources(qmap PRIVATE $<TARGET_OBJECTS:qmap_avx2_path>)
  target_compile_definitions(qmap PRIVATE QMAP_HAS_AVX2_PATH=1)
endif()

# ---- install: headers, libqmap.a, CMake package, pkg-config -------------------
set(QMAP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/qmap)
install(TARGETS qmap EXPORT qmapTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT qmap
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/qmap DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT qmap)
install(EXPORT qmapTargets NAMESPACE qmap:: DESTINATION ${QMAP_CMAKE_DIR} COMPONENT qmap)
configure_package_config_file(cmake/qmapConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/qmapConfig.cmake
  INSTALL_DESTINATION ${QMAP_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/qmapConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/qmapConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/qmapConfigVersion.cmake
  DESTINATION ${QMAP_CMAKE_DIR} COMPONENT qmap)

# The .pc file finds its prefix from its own location, so it stays right
# wherever the component is installed (cmake --install --prefix X).
set(QMAP_PC_DIR ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
file(RELATIVE_PATH QMAP_PC_TO_PREFIX /${QMAP_PC_DIR} /)
string(REGEX REPLACE "/$" "" QMAP_PC_TO_PREFIX "${QMAP_PC_TO_PREFIX}")
find_package(PkgConfig QUIET)
set(QMAP_PC_REQUIRES "")
if(PKG_CONFIG_FOUND)
  pkg_check_modules(QMAP_GLM_PC QUIET glm)
  if(QMAP_GLM_PC_FOUND)
    set(QMAP_PC_REQUIRES "glm")
  endif()
endif()
configure_file(cmake/qmap.pc.in ${CMAKE_CURRENT_BINARY_DIR}/qmap.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/qmap.pc DESTINATION ${QMAP_PC_DIR} COMPONENT qmap)

# ---- tests ---------------------------------------------------------------------
if(QMAP_BUILD_TESTS)
  find_package(GTest REQUIRED)
  find_package(Threads REQUIRED)
  include(GoogleTest)
  add_executable(qmap_tests
    src/transform_test.cpp
    src/adaptation_test.cpp
    src/noise_box_test.cpp
    src/fastmath_test.cpp
    src/squiggle_test.cpp
    src/fracture_test.cpp
    src/slab_set_test.cpp
    src/marks_test.cpp
    src/composite_test.cpp
    src/validate_test.cpp
    src/qmap_test.cpp
    src/reader_test.cpp
    src/filter_test.cpp
    src/lines_test.cpp
    src/line_cells_test.cpp
    src/lines_reader_test.cpp
    src/screen_test.cpp
    src/pattern_test.cpp
    src/frame_adaptation_test.cpp
    src/isa_test.cpp
    src/tone_test.cpp
    src/blend_test.cpp
    src/aov_test.cpp
  )
  target_link_libraries(qmap_tests PRIVATE qmap::qmap GTest::gtest_main Threads::Threads)
  target_compile_definitions(qmap_tests PRIVATE QMAP_TEST_LIBRARY_VERSION="${PROJECT_VERSION}"
                             QMAP_TEST_PROJECT_VERSION="${QMAP_ENCLOSING_VERSION}")
  target_include_directories(qmap_tests PRIVATE src)
  target_compile_options(qmap_tests PRIVATE ${QMAP_WARNINGS})
  gtest_discover_tests(qmap_tests TEST_PREFIX "libqmap." PROPERTIES LABELS unit)

  # Install the qmap component into a scratch prefix, then build and run a
  # consumer through find_package(qmap CONFIG) and through pkg-config.
  add_test(NAME libqmap.consumer
    COMMAND ${CMAKE_COMMAND}
      -DQMAP_BUILD_DIR=${PROJECT_BINARY_DIR}
      -DQMAP_PREFIX=${CMAKE_CURRENT_BINARY_DIR}/consumer-prefix
      -DQMAP_CONSUMER_SRC=${CMAKE_CURRENT_SOURCE_DIR}/tests/consumer
      -DQMAP_CONSUMER_BUILD=${CMAKE_CURRENT_BINARY_DIR}/consumer-build
      -DQMAP_GENERATOR=${CMAKE_GENERATOR}
      -DQMAP_CXX=${CMAKE_CXX_COMPILER}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/consumer_test.cmake)
  set_tests_properties(libqmap.consumer PROPERTIES LABELS unit)
endif()

# ---- benchmark -------------------------------------------------------------------
if(QMAP_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(qmap_bench bench/qmap_bench.cpp)
  target_link_libraries(qmap_bench PRIVATE qmap::qmap benchmark::benchmark)
  target_compile_options(qmap_bench PRIVATE ${QMAP_WARNINGS})
  target_include_directories(qmap_bench PRIVATE src)
  # A fixed number of points through one case, for callgrind (bench/run.sh).
  add_executable(qmap_points bench/qmap_points.cpp)
  target_link_libraries(qmap_points PRIVATE qmap::qmap)
  target_compile_options(qmap_points PRIVATE ${QMAP_WARNINGS})
  target_include_directories(qmap_points PRIVATE src)
  # Screen-stable marks: the dolly's surface-point measure (bench/screen.sh).
  add_executable(qmap_screen bench/qmap_screen.cpp)
  target_link_libraries(qmap_screen PRIVATE qmap::qmap)
  target_compile_options(qmap_screen PRIVATE ${QMAP_WARNINGS})
  # Hashes of results over random Q-maps and inputs, to diff before/after.
  add_executable(qmap_hashes bench/qmap_hashes.cpp)
  target_link_libraries(qmap_hashes PRIVATE qmap::qmap)
  target_compile_options(qmap_hashes PRIVATE ${QMAP_WARNINGS})
  target_include_directories(qmap_hashes PRIVATE src)
endif()

# Both paths of Stack::shade, the same bits (include/qmap/isa.h).
if(QMAP_BUILD_TESTS AND QMAP_BUILD_BENCH)
  set(QMAP_AVX2_OBJECT_ARG "")
  if(QMAP_HAS_AVX2)
    set(QMAP_AVX2_OBJECT_ARG $<TARGET_OBJECTS:qmap_avx2_path>)
  endif()
  add_test(NAME libqmap.isa_paths
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/isa_paths.sh $<TARGET_FILE:qmap_hashes> $<TARGET_FILE:qmap_points>
            ${CMAKE_CURRENT_SOURCE_DIR}/include $<TARGET_FILE:qmap> ${QMAP_AVX2_OBJECT_ARG})
  set_tests_properties(libqmap.isa_paths PROPERTIES LABELS unit SKIP_RETURN_CODE 77)
endif()
