# ctest libqmap.consumer: install the qmap component into a scratch prefix,
# then build the consumer under tests/consumer (a) with find_package(qmap
# CONFIG) and (b) with `pkg-config qmap` flags, and run both.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}")
  endif()
endfunction()

file(REMOVE_RECURSE ${QMAP_PREFIX} ${QMAP_CONSUMER_BUILD})
run(${CMAKE_COMMAND} --install ${QMAP_BUILD_DIR} --component qmap --prefix ${QMAP_PREFIX})

# (a) CMake package.
run(${CMAKE_COMMAND} -S ${QMAP_CONSUMER_SRC} -B ${QMAP_CONSUMER_BUILD} -G ${QMAP_GENERATOR}
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${QMAP_PREFIX} -DCMAKE_CXX_COMPILER=${QMAP_CXX})
run(${CMAKE_COMMAND} --build ${QMAP_CONSUMER_BUILD})
run(${QMAP_CONSUMER_BUILD}/qmap_consumer)

# (b) pkg-config, as the autotools POV-Ray build consumes it.
find_program(PKG_CONFIG pkg-config)
if(PKG_CONFIG)
  file(GLOB_RECURSE pc_files ${QMAP_PREFIX}/*/qmap.pc)
  list(GET pc_files 0 pc_file)
  get_filename_component(pc_dir ${pc_file} DIRECTORY)
  set(ENV{PKG_CONFIG_PATH} ${pc_dir})
  execute_process(COMMAND ${PKG_CONFIG} --cflags qmap OUTPUT_VARIABLE cflags
                  OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc1)
  execute_process(COMMAND ${PKG_CONFIG} --libs qmap OUTPUT_VARIABLE libs
                  OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc2)
  if(NOT rc1 EQUAL 0 OR NOT rc2 EQUAL 0)
    message(FATAL_ERROR "pkg-config qmap failed")
  endif()
  message(STATUS "pkg-config qmap: ${cflags} ${libs}")
  separate_arguments(cflags UNIX_COMMAND "${cflags}")
  separate_arguments(libs UNIX_COMMAND "${libs}")
  run(${QMAP_CXX} -std=c++17 ${cflags} ${QMAP_CONSUMER_SRC}/main.cpp -o ${QMAP_CONSUMER_BUILD}/qmap_consumer_pc ${libs})
  run(${QMAP_CONSUMER_BUILD}/qmap_consumer_pc)
endif()
