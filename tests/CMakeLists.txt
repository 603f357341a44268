# Render and end-to-end tests (libqmap's unit tests live beside its code).
if(QMAP_BUILD_POVRAY AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()
