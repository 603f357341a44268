# cmake/QMapPovrayHome.cmake: the HOME that the project's tests run POV-Ray in.
#
# povray-qmap enforces povray.conf's I/O restrictions (pov_patch/
# unix-io-restrictions.patch). Debian's system povray.conf does not let a scene
# read the project's sources or write in its build directory, so the tests run
# with HOME=${QMAP_POVRAY_HOME}, whose .povray/3.7/povray.conf (from
# cmake/povray.conf.in) adds those two paths and is still "restricted".
# hardening.io_restrictions runs with its own HOME and the system file.
#
#   qmap_povray_home_tests()   at the end of a CMakeLists.txt: every test added
#                              so far in that directory gets the HOME
set(QMAP_POVRAY_HOME "${CMAKE_BINARY_DIR}/povray-home" CACHE INTERNAL
    "HOME for the project's POV-Ray runs (its povray.conf permits the source and build trees)")
get_filename_component(QMAP_POVRAY_SOURCE_DIR "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)  # the repository
set(QMAP_POVRAY_BINARY_DIR "${CMAKE_BINARY_DIR}")
configure_file("${CMAKE_CURRENT_LIST_DIR}/povray.conf.in"
               "${QMAP_POVRAY_HOME}/.povray/3.7/povray.conf" @ONLY)

function(qmap_povray_home_tests)
  get_property(_tests DIRECTORY PROPERTY TESTS)
  foreach(_t IN LISTS _tests)
    set_property(TEST "${_t}" APPEND PROPERTY ENVIRONMENT "HOME=${QMAP_POVRAY_HOME}")
  endforeach()
endfunction()
