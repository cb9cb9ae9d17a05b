# Configures tests/package/embedding (ails added with add_subdirectory) in a fresh folder.
file(REMOVE_RECURSE ${WORK}/embedding)
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SRC}/tests/package/embedding -B ${WORK}/embedding -G ${GENERATOR}
                        -DAILS_SOURCE_DIR=${SRC} -DAILS_WITH_JIT=${HAVE_JIT} -DAILS_WITH_MPI=OFF
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "embedding checks passed")
  message(FATAL_ERROR "configuring a project that adds ails failed (${rc}):\n${out}\n${err}")
endif()
