# cmake/QMapPackage.cmake: the Debian package povray-qmap, made by CPack's DEB generator over
# the install rules (cmake/QMapInstall.cmake):
#   cd build && cpack -G DEB        ->  build/povray-qmap_3.7.0.10-<n>qmap<version>_amd64.deb
# One package with the components povray, tools and docs, installed under /usr:
# /usr/bin/povray-qmap (beside the stock /usr/bin/povray, which it leaves alone), the
# include files on its default library path (/usr/share/povray-qmap/include), the tools,
# man pages and docs. libqmap (component qmap) is not in it. It depends on Debian's povray
# for POV-Ray's own include files and povray.ini; its own povray.conf is a conffile; dpkg-shlibdeps adds the
# shared libraries. tests/install/package_test.sh builds and checks it (ctest install.deb).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME povray-qmap)
set(CPACK_PACKAGE_VENDOR "povray-qmap developers")
set(CPACK_PACKAGE_CONTACT "povray-qmap developers <dev@povray-qmap.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "POV-Ray 3.7 with Q-mapping non-photorealistic rendering")
set(CPACK_PACKAGE_DESCRIPTION
"povray-qmap is Debian's POV-Ray 3.7.0.10 with P. Hall's Q-mapping (Computer
Graphics Forum 18(1), 1999) built in: a qmap block inside a finish turns the
light POV-Ray computes at a surface into marks: cross-hatching, half-tone dots,
pen-and-ink, ink wash. A scene without a qmap renders as stock POV-Ray renders
it. The package installs /usr/bin/povray-qmap beside the stock povray, the
include files qmap.inc, qmap_styles.inc, qmap_objects.inc and qmap_image.inc,
and the tools qmap-compare, qmap-mesh, qmap-video and qmap-farm.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_GROUPING ALL_COMPONENTS_IN_ONE)
set(CPACK_COMPONENTS_ALL povray tools docs)
set(CPACK_DEBIAN_ENABLE_COMPONENT_DEPENDS OFF)
set(CPACK_DEBIAN_PACKAGE_NAME povray-qmap)
# the POV-Ray it is built from, then the project's version as Debian revision
set(CPACK_DEBIAN_PACKAGE_VERSION 3.7.0.10)
set(CPACK_DEBIAN_PACKAGE_RELEASE "1qmap${PROJECT_VERSION}")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "povray (>= 1:3.7.0.10), python3")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "openimageio-tools, ffmpeg")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "slurm-wlm")
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://povray-qmap.invalid/")
set(CPACK_STRIP_FILES ON)
# the conffile /etc/povray-qmap/3.7/povray.conf (pov_patch/unix-qmap-system-conf.patch)
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA ${PROJECT_SOURCE_DIR}/packaging/conffiles)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
# Debian's /usr/share/doc/PACKAGE/copyright and changelog.Debian.gz (docs component)
configure_file(${PROJECT_SOURCE_DIR}/packaging/changelog.Debian.in
               ${CMAKE_BINARY_DIR}/packaging/changelog.Debian @ONLY)
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/packaging/changelog.Debian.gz
  COMMAND gzip -9nkf ${CMAKE_BINARY_DIR}/packaging/changelog.Debian
  DEPENDS ${CMAKE_BINARY_DIR}/packaging/changelog.Debian VERBATIM)
add_custom_target(qmap-deb-changelog ALL DEPENDS ${CMAKE_BINARY_DIR}/packaging/changelog.Debian.gz)
install(FILES ${PROJECT_SOURCE_DIR}/packaging/copyright
              ${CMAKE_BINARY_DIR}/packaging/changelog.Debian.gz
        DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/povray-qmap COMPONENT docs)
include(CPack)
