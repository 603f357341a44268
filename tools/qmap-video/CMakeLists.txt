# qmap-video: pictures, image sequences and clips Q-mapped frame by frame by povray-qmap
# (include_files/qmap.inc's QMap_Image_Frame), OpenImageIO for reading and converting.
add_library(qmap_video_core STATIC
  video_args.cpp
  frame_plan.cpp)
target_include_directories(qmap_video_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(qmap_video_core PUBLIC qmap_tool_common)  # args, running programs, files
target_compile_options(qmap_video_core PRIVATE ${QMAP_TOOLS_WARNINGS})

get_filename_component(QMAP_VIDEO_INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../../include_files
                       ABSOLUTE)
add_executable(qmap-video main.cpp)
target_link_libraries(qmap-video PRIVATE qmap_video_core OpenImageIO::OpenImageIO)
target_compile_definitions(qmap-video PRIVATE QMAP_VIDEO_INCLUDE_DIR="${QMAP_VIDEO_INCLUDE_DIR}")
target_compile_options(qmap-video PRIVATE ${QMAP_TOOLS_WARNINGS})
set_target_properties(qmap-video PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${QMAP_TOOLS_BIN_DIR})
install(TARGETS qmap-video RUNTIME DESTINATION bin COMPONENT tools)

if(QMAP_BUILD_TESTS)
  # Pure parts: command line, style catalogue, names, scene text.
  add_executable(qmap_video_unit_tests video_unit_test.cpp)
  target_link_libraries(qmap_video_unit_tests PRIVATE qmap_video_core GTest::gtest_main)
  target_compile_definitions(qmap_video_unit_tests PRIVATE
    QMAP_VIDEO_STYLES_INC="${QMAP_VIDEO_INCLUDE_DIR}/qmap_styles.inc")
  target_compile_options(qmap_video_unit_tests PRIVATE ${QMAP_TOOLS_WARNINGS})
  gtest_discover_tests(qmap_video_unit_tests TEST_PREFIX "video.unit." PROPERTIES LABELS unit)

  # The real tool on synthetic images made by the test (OpenImageIO), rendered by
  # povray-qmap: "Not Run" while that binary does not exist.
  if(NOT QMAP_POVRAY_EXECUTABLE)
    set(QMAP_POVRAY_EXECUTABLE ${QMAP_TOOLS_BIN_DIR}/povray-qmap)
  endif()
  add_executable(qmap_video_render_tests video_render_test.cpp)
  target_link_libraries(qmap_video_render_tests PRIVATE qmap_tool_common GTest::gtest_main
                        OpenImageIO::OpenImageIO)
  target_compile_definitions(qmap_video_render_tests PRIVATE
    QMAP_VIDEO_EXE="$<TARGET_FILE:qmap-video>"
    QMAP_VIDEO_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/render-work")
  target_compile_options(qmap_video_render_tests PRIVATE ${QMAP_TOOLS_WARNINGS})
  add_dependencies(qmap_video_render_tests qmap-video)
  if(TARGET povray-qmap)
    add_dependencies(qmap_video_render_tests povray-qmap)
  endif()
  gtest_discover_tests(qmap_video_render_tests TEST_PREFIX "video."
    PROPERTIES LABELS render ENVIRONMENT "HOME=${QMAP_POVRAY_HOME}" REQUIRED_FILES ${QMAP_POVRAY_EXECUTABLE})
endif()
