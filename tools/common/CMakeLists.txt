# qmap_tool_common: what the command-line tools (and the render tests) share, in namespace
# qmap::tool: the command-line parser (args.h), running a program (process.h), whole files
# as strings (text_file.h), writing a file whole or not at all (atomic_file.h) and the main()
# of the CLI tests' data writers (testdata.h).
# Headers are included as "common/<name>.h". No dependency beyond C++17 and POSIX.
add_library(qmap_tool_common STATIC
  args.cpp
  atomic_file.cpp
  process.cpp
  text_file.cpp
  testdata.cpp)
target_include_directories(qmap_tool_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_options(qmap_tool_common PRIVATE ${QMAP_TOOLS_WARNINGS})
# --version of every tool (usage_exit): the project's version
target_compile_definitions(qmap_tool_common PRIVATE QMAP_PROJECT_VERSION="${PROJECT_VERSION}")

if(QMAP_BUILD_TESTS AND TARGET GTest::gtest_main)
  add_executable(qmap_tool_common_tests
    args_test.cpp
    atomic_file_test.cpp
    process_test.cpp
    text_file_test.cpp
    testdata_test.cpp)
  target_link_libraries(qmap_tool_common_tests PRIVATE qmap_tool_common GTest::gtest_main)
  target_compile_definitions(qmap_tool_common_tests PRIVATE
    QMAP_TOOL_TEST_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/test-work")
  target_compile_options(qmap_tool_common_tests PRIVATE ${QMAP_TOOLS_WARNINGS})
  gtest_discover_tests(qmap_tool_common_tests TEST_PREFIX "tools.common." PROPERTIES LABELS unit)
endif()
