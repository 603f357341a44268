# Installing and packaging (issue 21):
#   install.relocatable   cmake --install into a scratch prefix, moved, then povray-qmap
#                         renders a qmap.inc scene and the tools find each other (render)
if(QMAP_BUILD_POVRAY)
  add_test(NAME install.relocatable
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/relocatable ${PROJECT_VERSION})
  set_tests_properties(install.relocatable PROPERTIES
    LABELS "render;install" TIMEOUT 600 REQUIRED_FILES ${QMAP_POVRAY_EXECUTABLE})
endif()
