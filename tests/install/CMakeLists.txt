# Installing and packaging (issue 21):
#   install.relocatable   cmake --install into a scratch prefix, moved, then povray-qmap
#                         renders a qmap.inc scene and the tools find each other (render)
#   install.deb           cpack -G DEB: the three packages' fields and files (dpkg-deb -I/-c),
#                         dpkg -x into a scratch root, the demo rendered with the extracted
#                         binary, which reads the root's own povray.conf (render)
#   install.lintian       lintian on the three packages: no E: line; skipped without lintian
#   install.man_options   the tools' man pages name every option of their --help, and no other
#   install.dpkg          as root: dpkg -i, the demo rendered by /usr/bin/povray-qmap from an
#                         unrelated folder, the stock povray untouched and rendering, dpkg -r
#                         and --purge leave nothing; skipped when not root or when povray-qmap
#                         is on the machine already (render, root)
add_test(NAME install.man_options
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/man_options_test.sh $<TARGET_FILE_DIR:qmap-compare>
          ${PROJECT_SOURCE_DIR}/docs/man)
set_tests_properties(install.man_options PROPERTIES LABELS install)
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
  add_test(NAME install.dpkg
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dpkg_test.sh ${CMAKE_BINARY_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/dpkg ${PROJECT_SOURCE_DIR})
  set_tests_properties(install.relocatable install.deb install.lintian install.dpkg PROPERTIES
    LABELS "render;install" TIMEOUT 600 REQUIRED_FILES ${QMAP_POVRAY_EXECUTABLE})
  set_tests_properties(install.lintian install.dpkg PROPERTIES SKIP_RETURN_CODE 77)
  # install.dpkg changes the machine (/usr/bin/povray-qmap for a moment): one at a time
  set_tests_properties(install.dpkg PROPERTIES LABELS "render;install;root" RESOURCE_LOCK dpkg)
endif()
