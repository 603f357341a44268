# cmake/QMapPackage.cmake: the Debian packages, made by CPack's DEB generator over the
# install rules (cmake/QMapInstall.cmake), one per component group, installed under /usr:
#   cd build && cpack -G DEB     ->  build/<package>_3.7.0.10-<n>qmap<version>_amd64.deb
#   povray-qmap        components povray and docs: /usr/bin/povray-qmap (beside the stock
#                      /usr/bin/povray, which it leaves alone), the include files on its
#                      default library path (/usr/share/povray-qmap/include), its own
#                      povray.conf (the conffile /etc/povray-qmap/3.7/povray.conf), the man
#                      page povray-qmap(1), the reference manual and the demo scene
#   povray-qmap-tools  component tools: qmap-compare, qmap-mesh, qmap-video, qmap-svg,
#                      qmap-farm and their man pages
#   libqmap-dev        component qmap: libqmap's headers, libqmap.a, its CMake package and
#                      qmap.pc
# povray-qmap depends on Debian's povray for POV-Ray's own include files and povray.ini;
# dpkg-shlibdeps adds the shared libraries. Every package has its copyright and
# changelog.Debian.gz. tests/install/package_test.sh builds and checks them, lintian
# included (ctest install.deb); tests/install/dpkg_test.sh installs and removes them
# (ctest install.dpkg, as root).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME povray-qmap)
set(CPACK_PACKAGE_VENDOR "povray-qmap developers")
set(CPACK_PACKAGE_CONTACT "povray-qmap developers <dev@povray-qmap.invalid>")
# no CPACK_PACKAGE_DESCRIPTION_SUMMARY: CPack would put it before each package's own summary
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_GROUPING ONE_PER_GROUP)
set(CPACK_COMPONENTS_ALL povray docs tools qmap)
set(CPACK_DEBIAN_ENABLE_COMPONENT_DEPENDS OFF)
# the POV-Ray it is built from, then the project's version as Debian revision
set(CPACK_DEBIAN_PACKAGE_VERSION 3.7.0.10)
set(CPACK_DEBIAN_PACKAGE_RELEASE "1qmap${PROJECT_VERSION}")
set(QMAP_DEB_VERSION "${CPACK_DEBIAN_PACKAGE_VERSION}-${CPACK_DEBIAN_PACKAGE_RELEASE}")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://povray-qmap.invalid/")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_STRIP_FILES ON)

include(CPackComponent)
cpack_add_component_group(main)
cpack_add_component(povray GROUP main)
cpack_add_component(docs GROUP main)
cpack_add_component(tools)
cpack_add_component(qmap)

# povray-qmap (the group main)
set(CPACK_DEBIAN_MAIN_PACKAGE_NAME povray-qmap)
set(CPACK_DEBIAN_MAIN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_MAIN_PACKAGE_DEPENDS "povray (>= 1:3.7.0.10)")
set(CPACK_DEBIAN_MAIN_PACKAGE_SUGGESTS "povray-qmap-tools, povray-examples")
set(CPACK_DEBIAN_MAIN_DESCRIPTION
"POV-Ray 3.7 with Q-mapping non-photorealistic rendering
povray-qmap is Debian's POV-Ray 3.7.0.10 with P. Hall's Q-mapping (Computer
Graphics Forum 18(1), 1999) built in: a qmap block inside a finish turns the
light POV-Ray computes at a surface into marks: cross-hatching, half-tone dots,
pen-and-ink, ink wash. A scene without a qmap renders as stock POV-Ray renders
it. The package installs /usr/bin/povray-qmap beside the stock povray, its
povray.conf, and the include files qmap.inc, qmap_styles.inc, qmap_objects.inc
and qmap_image.inc.")
set(CPACK_DEBIAN_MAIN_PACKAGE_CONTROL_EXTRA ${PROJECT_SOURCE_DIR}/packaging/conffiles)

# povray-qmap-tools
set(CPACK_DEBIAN_TOOLS_PACKAGE_NAME povray-qmap-tools)
set(CPACK_DEBIAN_TOOLS_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_TOOLS_PACKAGE_DEPENDS "povray-qmap (= ${QMAP_DEB_VERSION}), python3")
set(CPACK_DEBIAN_TOOLS_PACKAGE_RECOMMENDS "openimageio-tools")
# ffmpeg only for qmap-video's clips (--mp4, video inputs): 33 packages, 154 MB; qmap-video
# says how to install it where a step needs it.
set(CPACK_DEBIAN_TOOLS_PACKAGE_SUGGESTS "ffmpeg, slurm-wlm")
set(CPACK_DEBIAN_TOOLS_DESCRIPTION
"tools for povray-qmap: image comparison, meshes, video, plotters, render farms
The command-line tools of povray-qmap (POV-Ray 3.7 with Q-mapping):
qmap-compare compares two images (RMSE, PSNR, a difference image), qmap-mesh
turns meshes and CT volumes into POV-Ray mesh2 include files, qmap-video
renders frame sequences with temporally coherent marks and encodes them,
qmap-svg turns a render's AOV layers into SVG strokes for pen plotters, and
qmap-farm renders an animation on a Slurm cluster and checks every frame.")

# libqmap-dev
set(CPACK_DEBIAN_QMAP_PACKAGE_NAME libqmap-dev)
set(CPACK_DEBIAN_QMAP_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_QMAP_PACKAGE_DEPENDS "libglm-dev")
set(CPACK_DEBIAN_QMAP_PACKAGE_SHLIBDEPS OFF)
set(CPACK_DEBIAN_QMAP_DESCRIPTION
"Q-mapping library (development files)
libqmap implements P. Hall's Q-mapping (Nonphotorealistic Rendering by
Q-mapping, Computer Graphics Forum 18(1), 1999): it maps the light at a surface
point to marks. This package has its C++17 headers, the static library
libqmap.a, its CMake package (find_package(qmap)) and qmap.pc for pkg-config.")

# Debian's /usr/share/doc/PACKAGE/copyright and changelog.Debian.gz, in every package
configure_file(${PROJECT_SOURCE_DIR}/packaging/changelog.Debian.in
               ${CMAKE_BINARY_DIR}/packaging/changelog.Debian @ONLY)
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/packaging/changelog.Debian.gz
  COMMAND gzip -9nkf ${CMAKE_BINARY_DIR}/packaging/changelog.Debian
  DEPENDS ${CMAKE_BINARY_DIR}/packaging/changelog.Debian VERBATIM)
add_custom_target(qmap-deb-changelog ALL DEPENDS ${CMAKE_BINARY_DIR}/packaging/changelog.Debian.gz)
foreach(_pair IN ITEMS povray-qmap:docs povray-qmap-tools:tools libqmap-dev:qmap)
  string(REPLACE ":" ";" _pair "${_pair}")
  list(GET _pair 0 _package)
  list(GET _pair 1 _component)
  install(FILES ${PROJECT_SOURCE_DIR}/packaging/copyright
                ${CMAKE_BINARY_DIR}/packaging/changelog.Debian.gz
          DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/${_package} COMPONENT ${_component})
endforeach()
# lintian: what it says that is not so (each override says why)
foreach(_pair IN ITEMS povray-qmap-tools:tools)
  string(REPLACE ":" ";" _pair "${_pair}")
  list(GET _pair 0 _package)
  list(GET _pair 1 _component)
  install(FILES ${PROJECT_SOURCE_DIR}/packaging/${_package}.lintian-overrides
          DESTINATION ${CMAKE_INSTALL_DATADIR}/lintian/overrides RENAME ${_package}
          COMPONENT ${_component})
endforeach()
include(CPack)
