# editors.generated: editors/ is what scripts/gen-editor-support.py writes from the parser's
# keyword list (pov_patch/), lists every keyword, and Vim highlights each one (unit).
get_filename_component(_root ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
add_test(NAME editors.generated
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/editors_test.sh ${_root} ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(editors.generated PROPERTIES LABELS unit)
