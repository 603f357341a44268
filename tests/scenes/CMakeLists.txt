# Scene and style tests (issue 4): every style of include_files/qmap_styles.inc is
# rendered on the reference sphere (style_sphere.inc) and must differ visibly from the
# photoreal style and from every other style; every scenes/fig*.pov and the contact
# sheet must parse and render (tiny) without error.
#
# Tests (label "render"):
#   scenes.style.<Name>        render QMap_F_<Name> on the reference sphere, 96x96
#   scenes.styles_distinct     styles_distinct.cpp (OpenImageIO): each pair of style renders
#                              differs in more than QMAP_STYLE_MIN_DIFF_PERCENT % of the
#                              pixels (a pixel differs when a channel differs by > 0.1)
#   scenes.styles_list         QMap_Styles_Count / QMap_Styles[] list every QMap_F_ style
#   scenes.fig.<file>          parse + render scenes/<file>.pov at 64x48
#   scenes.gallery.contact_sheet  the same for scenes/gallery/contact_sheet.pov
#   scenes.gallery.pattern_styles the same for scenes/gallery/pattern_styles.pov
#   scenes.gallery.screen_stable  the same for scenes/gallery/screen_stable.pov
#
# Uses QMAP_POVRAY_EXECUTABLE (the patched binary) and OpenImageIO. Also
# configures on its own:
#   cmake -S tests/scenes -B build-scenes -DQMAP_POVRAY_EXECUTABLE=/work/devbin/povray-qmap
#   cmake --build build-scenes && ctest --test-dir build-scenes -j2
cmake_minimum_required(VERSION 3.18)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(povray_qmap_scene_tests LANGUAGES CXX)
endif()
include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/QMapTestDirectory.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/QMapOpenImageIO.cmake)
add_executable(qmap_styles_distinct styles_distinct.cpp)
target_link_libraries(qmap_styles_distinct PRIVATE OpenImageIO::OpenImageIO)
set(QMAP_MESH_SAMPLES_DIR /usr/share/doc/povray/examples/camera/mesh_camera CACHE PATH
    "POV-Ray sample directory holding vase1.inc (Debian package povray-examples)")
set(QMAP_STYLE_MIN_DIFF_PERCENT 5 CACHE STRING
    "Minimum percentage of pixels (of 96x96) by which two style renders must differ")

set(_inc ${QMAP_TOP_DIR}/include_files)
set(_work ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${_work})
# POV-Ray's restricted I/O lets it write only below "." (and /tmp): run in ${_work}.
set(_pov ${QMAP_POVRAY_EXECUTABLE} -D -V +WT2 +L${_inc} +L${CMAKE_CURRENT_SOURCE_DIR}
    +L${QMAP_MESH_SAMPLES_DIR})
# Meshes that qmap-mesh generates for the scenes (scenes/CMakeLists.txt), in the superbuild.
if(QMAP_SCENE_MESH_DIR)
  list(APPEND _pov +L${QMAP_SCENE_MESH_DIR})
endif()

# ---- styles: one render per QMap_F_<Name> declared in qmap_styles.inc -------------------
file(STRINGS ${_inc}/qmap_styles.inc _decls REGEX "^#declare QMap_F_[A-Za-z0-9_]+ *=")
set(_styles "")
foreach(_d IN LISTS _decls)
  string(REGEX REPLACE "^#declare QMap_F_([A-Za-z0-9_]+).*" "\\1" _name "${_d}")
  list(APPEND _styles ${_name})
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_inc}/qmap_styles.inc)
list(LENGTH _styles _n_styles)

foreach(_name IN LISTS _styles)
  file(WRITE ${_work}/style_${_name}.pov
       "#include \"qmap_styles.inc\"\n#declare Style_Finish = QMap_F_${_name};\n#include \"style_sphere.inc\"\n")
  add_test(NAME scenes.style.${_name}
           COMMAND ${_pov} +Istyle_${_name}.pov +Ostyle_${_name}.png +W96 +H96 -A
           WORKING_DIRECTORY ${_work})
  set_tests_properties(scenes.style.${_name} PROPERTIES LABELS render
                       FIXTURES_SETUP scenes_styles)
endforeach()

add_test(NAME scenes.styles_distinct
         COMMAND qmap_styles_distinct ${_work} ${QMAP_STYLE_MIN_DIFF_PERCENT} ${_styles})
set_tests_properties(scenes.styles_distinct PROPERTIES LABELS render
                     FIXTURES_REQUIRED scenes_styles)

# the style arrays of qmap_styles.inc (used by the contact sheet) must list every style
file(WRITE ${_work}/styles_list.pov
     "#include \"qmap_styles.inc\"\n#if (QMap_Styles_Count != ${_n_styles})\n"
     "#error concat(\"QMap_Styles_Count is \", str(QMap_Styles_Count, 0, 0), \" but qmap_styles.inc declares ${_n_styles} QMap_F_ styles\\n\")\n#end\n")
foreach(_name IN LISTS _styles)
  file(APPEND ${_work}/styles_list.pov
       "#declare Found = 0;\n#for (I, 0, QMap_Styles_Count - 1)\n"
       "#if (!strcmp(QMap_Style_Names[I], \"${_name}\")) #declare Found = 1; #end\n#end\n"
       "#if (!Found) #error \"QMap_Style_Names[] lacks ${_name}\\n\" #end\n")
endforeach()
file(APPEND ${_work}/styles_list.pov "camera { location -z look_at 0 } sphere { z, 0.1 pigment { rgb 1 } }\n")
add_test(NAME scenes.styles_list
         COMMAND ${_pov} +Istyles_list.pov +Ostyles_list.png +W8 +H8 -A
         WORKING_DIRECTORY ${_work})
set_tests_properties(scenes.styles_list PROPERTIES LABELS render)

# ---- figure scenes and the contact sheet: parse + tiny render ---------------------------
file(GLOB _figs ${QMAP_TOP_DIR}/scenes/fig*.pov)
foreach(_fig IN LISTS _figs ITEMS ${QMAP_TOP_DIR}/scenes/gallery/contact_sheet.pov
                                   ${QMAP_TOP_DIR}/scenes/gallery/pattern_styles.pov
                                   ${QMAP_TOP_DIR}/scenes/gallery/screen_stable.pov)
  get_filename_component(_stem ${_fig} NAME_WE)
  if(_stem MATCHES "_mesh$" AND NOT QMAP_SCENE_MESH_DIR)
    continue()  # its mesh (bunny.inc, head.inc) is made by the superbuild's qmap-mesh step
  endif()
  get_filename_component(_dir ${_fig} DIRECTORY)
  if(_dir MATCHES "/gallery$")
    set(_test scenes.gallery.${_stem})
  else()
    set(_test scenes.fig.${_stem})
  endif()
  add_test(NAME ${_test}
           COMMAND ${_pov} +L${_dir} +I${_fig} +Ofig_${_stem}.png +W64 +H48 -A +K0.5
           WORKING_DIRECTORY ${_work})
  set_tests_properties(${_test} PROPERTIES LABELS render TIMEOUT 60)
endforeach()

qmap_povray_home_tests()  # cmake/QMapPovrayHome.cmake
