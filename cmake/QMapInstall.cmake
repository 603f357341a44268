# cmake/QMapInstall.cmake: what `cmake --install build --prefix P` puts under P, by component.
#   povray  bin/povray-qmap, share/povray-qmap/include/*.inc, man1/povray-qmap.1.gz,
#           its system povray.conf in <etc>/povray-qmap/3.7/ (<etc>: /etc for the prefix
#           /usr or <root>/usr, else <prefix>/etc; pov_patch/unix-qmap-library-path.patch)
#   tools   bin/qmap-compare, qmap-mesh, qmap-video, qmap-svg (their own rules), bin/qmap-farm and its
#           package share/povray-qmap/python/qmap_farm/, their man pages
#   docs    share/doc/povray-qmap/: README.md, docs/ (reference, styles, images),
#           tools/README.md, tools/qmap-farm/README.md, examples/ (scenes/: the demo, the
#           paper's figures and their .ini files, gallery/)
#   qmap    libqmap: headers, libqmap.a, CMake package, qmap.pc (libqmap/CMakeLists.txt)
# The tree is relocatable: povray-qmap finds its include files in ../share/povray-qmap/include
# from its own directory (pov_patch/unix-qmap-library-path.patch), qmap-video
# finds povray-qmap beside itself or on PATH and the include files the same way, qmap-farm
# finds its package in ../share/povray-qmap/python. Include after add_subdirectory(tools).
include(GNUInstallDirs)
set(QMAP_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/povray-qmap)
set(QMAP_INSTALL_DOCDIR ${CMAKE_INSTALL_DATADIR}/doc/povray-qmap)

if(QMAP_BUILD_POVRAY)
  install(PROGRAMS ${QMAP_POVRAY_EXECUTABLE} DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT povray)
endif()
# Stripped as Debian's dh_strip does, when asked (cmake --install --strip, cpack with
# CPACK_STRIP_FILES): install(PROGRAMS) files are not stripped by CMake, and CMake's own
# strip of the tools keeps the .comment section.
foreach(_bin IN ITEMS povray-qmap qmap-compare qmap-mesh qmap-video qmap-svg)
  if(_bin STREQUAL "povray-qmap")
    if(NOT QMAP_BUILD_POVRAY)
      continue()
    endif()
    set(_component povray)
  else()
    set(_component tools)
  endif()
  install(CODE "if(CMAKE_INSTALL_DO_STRIP)
  execute_process(COMMAND \"${CMAKE_STRIP}\" --strip-unneeded --remove-section=.comment
                          --remove-section=.note
                          \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}/${_bin}\"
                  RESULT_VARIABLE _rc)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR \"strip ${_bin} failed\")
  endif()
endif()" COMPONENT ${_component})
endforeach()
# povray-qmap's own system povray.conf, where the installed binary looks for it: /etc for
# the prefix /usr (and <root>/etc for <root>/usr, as CPack stages it), else <prefix>/etc.
install(CODE "set(_qmap_prefix \"\${CMAKE_INSTALL_PREFIX}\")
if(_qmap_prefix MATCHES \"^(.*)/usr/?\$\")
  set(_qmap_etc \"\${CMAKE_MATCH_1}/etc\")
else()
  set(_qmap_etc \"\${_qmap_prefix}/etc\")
endif()
file(INSTALL DESTINATION \"\${_qmap_etc}/povray-qmap/3.7\" TYPE FILE
     FILES \"${PROJECT_SOURCE_DIR}/packaging/povray.conf\")" COMPONENT povray)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include_files/ DESTINATION ${QMAP_INSTALL_DATADIR}/include
        COMPONENT povray FILES_MATCHING PATTERN "*.inc" PATTERN "*.png")  # qmap_strokes.png: QMap_Tonal_Art_Map

# Man pages: docs/man/*.1 with the project version, gzipped (-n: reproducible), as Debian wants.
set(QMAP_MAN_PAGES povray-qmap qmap-compare qmap-mesh qmap-video qmap-svg qmap-farm)
set(_man_out "")
foreach(_page IN LISTS QMAP_MAN_PAGES)
  set(_src ${PROJECT_SOURCE_DIR}/docs/man/${_page}.1)
  set(_roff ${CMAKE_BINARY_DIR}/man/${_page}.1)
  configure_file(${_src} ${_roff} @ONLY)
  add_custom_command(OUTPUT ${_roff}.gz
    COMMAND gzip -9nkf ${_roff}
    DEPENDS ${_src} ${_roff}
    COMMENT "gzip ${_page}.1" VERBATIM)
  list(APPEND _man_out ${_roff}.gz)
  if(_page STREQUAL "povray-qmap")
    set(_component povray)
  else()
    set(_component tools)
  endif()
  install(FILES ${_roff}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT ${_component})
endforeach()
add_custom_target(qmap-man ALL DEPENDS ${_man_out})

# qmap-farm: the entry point in bin/, its package where Debian keeps private modules
install(PROGRAMS ${PROJECT_SOURCE_DIR}/tools/qmap-farm/qmap-farm
        DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT tools)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/tools/qmap-farm/qmap_farm
        DESTINATION ${QMAP_INSTALL_DATADIR}/python COMPONENT tools
        FILES_MATCHING PATTERN "*.py" PATTERN "task.sh" PATTERN "__pycache__" EXCLUDE)
install(FILES ${QMAP_FARM_VERSION_FILE} DESTINATION ${QMAP_INSTALL_DATADIR}/python/qmap_farm
        COMPONENT tools)

install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${QMAP_INSTALL_DOCDIR} COMPONENT docs)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${QMAP_INSTALL_DOCDIR}/docs
        COMPONENT docs PATTERN man EXCLUDE)
install(FILES ${PROJECT_SOURCE_DIR}/tools/README.md DESTINATION ${QMAP_INSTALL_DOCDIR}/tools
        COMPONENT docs)
install(FILES ${PROJECT_SOURCE_DIR}/tools/qmap-farm/README.md
        DESTINATION ${QMAP_INSTALL_DOCDIR}/tools/qmap-farm COMPONENT docs)
# The example scenes: each one's header gives a command line that renders it from any
# folder (the meshes they include are installed beside the include files).
file(GLOB QMAP_EXAMPLE_SCENES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/*.pov ${PROJECT_SOURCE_DIR}/scenes/*.ini)
file(GLOB QMAP_EXAMPLE_GALLERY CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/gallery/*.pov)
install(FILES ${QMAP_EXAMPLE_SCENES} DESTINATION ${QMAP_INSTALL_DOCDIR}/examples COMPONENT docs)
install(FILES ${QMAP_EXAMPLE_GALLERY} DESTINATION ${QMAP_INSTALL_DOCDIR}/examples/gallery COMPONENT docs)
