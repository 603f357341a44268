# Installing and packaging (issue 21):
#   install.relocatable   cmake --install into a scratch prefix, moved, then povray-qmap
#                         renders a qmap.inc scene and the tools find each other (render)
#   install.deb           cpack -G DEB: the three packages' fields and files (dpkg-deb -I/-c),
#                         dpkg -x into a scratch root, the demo rendered with the extracted
#                         binary, which reads the root's own povray.conf (render)
#   install.lintian       lintian on the three packages: no E: line; skipped without lintian
if(QMAP_BUILD_POVRAY)
  add_test(NAME install.relocatable
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/relocatable ${PROJECT_VERSION})
  add_test(NAME install.deb
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${CMAKE_BINARY_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/deb ${PROJECT_SOURCE_DIR})
  add_test(NAME install.lintian
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lintian_test.sh ${CMAKE_BINARY_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/lintian)
  set_tests_properties(install.relocatable install.deb install.lintian PROPERTIES
    LABELS "render;install" TIMEOUT 600 REQUIRED_FILES ${QMAP_POVRAY_EXECUTABLE})
  set_tests_properties(install.lintian PROPERTIES SKIP_RETURN_CODE 77)
endif()
