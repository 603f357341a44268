# qmap-compare: image comparison and tone curves (OpenImageIO).
add_library(qmap_compare_core STATIC
  image_stats.cpp
  lowfreq.cpp
  tone_curve.cpp
  tone_plot.cpp
  compare_args.cpp)
target_include_directories(qmap_compare_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(qmap_compare_core PUBLIC qmap_tool_common OpenImageIO::OpenImageIO)
target_compile_options(qmap_compare_core PRIVATE ${QMAP_TOOLS_WARNINGS})

add_executable(qmap-compare main.cpp)
target_link_libraries(qmap-compare PRIVATE qmap_compare_core)
target_compile_options(qmap-compare PRIVATE ${QMAP_TOOLS_WARNINGS})
set_target_properties(qmap-compare PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${QMAP_TOOLS_BIN_DIR})
install(TARGETS qmap-compare RUNTIME DESTINATION bin COMPONENT tools)

if(QMAP_BUILD_TESTS)
  add_executable(qmap_compare_tests
    image_stats_test.cpp
    lowfreq_test.cpp
    tone_curve_test.cpp
    tone_plot_test.cpp
    compare_args_test.cpp
    test_images.cpp)
  target_link_libraries(qmap_compare_tests PRIVATE qmap_compare_core GTest::gtest_main)
  target_compile_options(qmap_compare_tests PRIVATE ${QMAP_TOOLS_WARNINGS})
  gtest_discover_tests(qmap_compare_tests TEST_PREFIX "tools.qmap-compare." PROPERTIES LABELS unit)

  # Synthetic images with known answers for the CLI tests.
  add_executable(qmap-compare-testdata testdata_main.cpp test_images.cpp)
  target_link_libraries(qmap-compare-testdata PRIVATE qmap_compare_core)
  qmap_add_cli_tests(PREFIX tools.qmap-compare.cli PROGRAM qmap-compare
    TESTDATA qmap-compare-testdata SCRIPT compare_cli_test.cmake
    CASES identical identical_formats small_diff_exact small_diff_within big_diff grey_vs_rgb
          alpha size_mismatch region region_errors lowfreq unreadable missing usage outputs
          unwritable_output)
endif()
