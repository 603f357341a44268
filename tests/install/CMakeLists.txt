# Installing and packaging (issue 21):
#   install.relocatable   cmake --install into a scratch prefix, moved, then povray-qmap
#                         renders a qmap.inc scene and the tools find each other (render)
#   install.deb           cpack -G DEB, dpkg-deb -I/-c, dpkg -x into a scratch root, the demo
#                         rendered with the extracted binary, lintian if installed (render)
if(QMAP_BUILD_POVRAY)
  add_test(NAME install.relocatable
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/relocatable ${PROJECT_VERSION})
  add_test(NAME install.deb
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${CMAKE_BINARY_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/deb ${PROJECT_SOURCE_DIR})
  set_tests_properties(install.relocatable install.deb PROPERTIES
    LABELS "render;install" TIMEOUT 600 REQUIRED_FILES ${QMAP_POVRAY_EXECUTABLE})
endif()
