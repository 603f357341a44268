# The docs' first scenes render as written (tests/docs/first_scenes_test.sh).
add_test(NAME docs.first_scenes
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/first_scenes_test.sh ${QMAP_POVRAY_EXECUTABLE}
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(docs.first_scenes PROPERTIES LABELS render TIMEOUT 120)
qmap_povray_home_tests()  # cmake/QMapPovrayHome.cmake: the build's HOME and povray.conf
# The demo still life carries the tone of its light (tests/docs/still_life_tone_test.sh).
add_test(NAME docs.still_life_tone
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/still_life_tone_test.sh ${QMAP_POVRAY_EXECUTABLE}
                 $<TARGET_FILE:qmap-compare> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/still_life)
set_tests_properties(docs.still_life_tone PROPERTIES LABELS render TIMEOUT 180)
# qmap_styles.inc's index, its one list of styles (QMap_Styles_List(), from which QMap_Styles[]
# and QMap_Style_Names[] are made) and docs/styles.md's table name the same styles, each with
# one name for its identifier and its macro (tests/docs/styles_index_test.py; no POV-Ray).
add_test(NAME docs.styles_index
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/styles_index_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.styles_index PROPERTIES LABELS unit)
# tests/render/README.md has a row for every test of tests/render/*.cpp, by its ctest name,
# and no row for a test that is gone (tests/docs/render_readme_test.py; no POV-Ray).
add_test(NAME docs.render_readme
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/render_readme_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.render_readme PROPERTIES LABELS unit)
