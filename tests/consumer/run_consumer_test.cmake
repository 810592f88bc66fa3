# Installs BUILD_DIR into WORK_DIR/prefix, then builds and runs the consumer project against it.
file(REMOVE_RECURSE ${WORK_DIR})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix)
# A sanitized build's libraries need the consumer compiled and linked the same way, by the
# same compiler.
string(REPLACE ";" " " flags "${CONSUMER_FLAGS}")
run(${CMAKE_COMMAND} -S ${CONSUMER_SOURCE_DIR} -B ${WORK_DIR}/build
    -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_CXX_COMPILER=${CONSUMER_CXX}
    "-DCMAKE_CXX_FLAGS=${flags}" "-DCMAKE_EXE_LINKER_FLAGS=${flags}")
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
# Data is found in the install prefix: run with no MULTIGOAL_DATA_DIR pointing elsewhere.
run(${CMAKE_COMMAND} -E env --unset=MULTIGOAL_DATA_DIR
    MULTIGOAL_DATA_DIR=${WORK_DIR}/prefix/share/multigoal ${WORK_DIR}/build/consumer)
message("${last_output}")
# A library user's stdout is the program's own: OMPL's messages go to stderr, warnings and up.
if(last_output MATCHES "Debug:|Info:")
  message(FATAL_ERROR "OMPL's messages reached the consumer's stdout:\n${last_output}")
endif()
