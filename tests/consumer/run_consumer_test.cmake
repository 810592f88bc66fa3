# Installs BUILD_DIR into WORK_DIR/prefix, moves the prefix to WORK_DIR/moved (an installed copy
# stands alone: nothing may lead it back to the build or source tree, or to the prefix it was
# installed into), then from there runs the `multigoal` command, the Python module (when PYTHON
# names the interpreter it was built for) and two consumer projects built against the package:
# one of every library, and one of the goal-set component alone with every other dependency
# disabled. Each must read the data of the moved prefix.
file(REMOVE_RECURSE ${WORK_DIR})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()
# The last output names the data directory of the moved prefix (as given, or with its links
# resolved).
function(expect_moved_data what)
  get_filename_component(real ${WORK_DIR}/moved/share/multigoal REALPATH)
  string(FIND "${last_output}" "data: ${WORK_DIR}/moved/share/multigoal\n" at)
  string(FIND "${last_output}" "data: ${real}\n" at_real)
  if(at EQUAL -1 AND at_real EQUAL -1)
    message(FATAL_ERROR "${what} did not read the moved prefix's data:\n${last_output}")
  endif()
  message("${what}: ${last_output}")
endfunction()
set(no_data_dir ${CMAKE_COMMAND} -E env --unset=MULTIGOAL_DATA_DIR --unset=MULTIGOAL_VIEWER_JS)

run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix)
file(RENAME ${WORK_DIR}/prefix ${WORK_DIR}/moved)
set(prefix ${WORK_DIR}/moved)

# The command line.
run(${no_data_dir} ${prefix}/bin/multigoal --version)
expect_moved_data("multigoal --version")
run(${no_data_dir} ${prefix}/bin/multigoal goals --robot ur5 --profile cubicle
    --pose 0.45 0.25 0.35 0.5 0.5 0.5 0.5)

# Python: the module from the moved prefix, its data and (VIEWER ON) the 3D page's viewer.
if(PYTHON)
  run(${no_data_dir} PYTHONPATH=${prefix}/${PYTHON_SITE} ${PYTHON} -c
      "import multigoal as mg, os, sys\n\
assert os.path.dirname(mg.__file__) == sys.argv[1], mg.__file__\n\
t = mg.Task('cubicle')\n\
r = mg.plan(t, 0, planner='RRTConnect', goals='32', iterations=2000, seed=1)\n\
assert r['solved'], r['reason']\n\
if sys.argv[3] == 'ON': assert mg.view(t, 0, [r['path']], sys.argv[2]) == []\n\
print('python: version', mg.__version__)\n\
print('data:', mg.data_directory())\n"
      ${prefix}/${PYTHON_SITE} ${WORK_DIR}/page.html ${VIEWER})
  expect_moved_data("python")
endif()

# A sanitized build's libraries need the consumer compiled and linked the same way, by the
# same compiler.
string(REPLACE ";" " " flags "${CONSUMER_FLAGS}")
set(configure -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_CXX_COMPILER=${CONSUMER_CXX} "-DCMAKE_CXX_FLAGS=${flags}"
    "-DCMAKE_EXE_LINKER_FLAGS=${flags}")
run(${CMAKE_COMMAND} -S ${CONSUMER_SOURCE_DIR} -B ${WORK_DIR}/build ${configure}
    -DMULTIGOAL_README=${CONSUMER_SOURCE_DIR}/../../README.md)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run(${no_data_dir} ${WORK_DIR}/build/readme_example)
message("README: ${last_output}")
run(${no_data_dir} ${WORK_DIR}/build/consumer)
expect_moved_data("consumer")
# A library user's stdout is the program's own: OMPL's messages go to stderr, warnings and up.
if(last_output MATCHES "Debug:|Info:")
  message(FATAL_ERROR "OMPL's messages reached the consumer's stdout:\n${last_output}")
endif()

# The goal-set component needs none of the planners' dependencies.
set(disabled "")
foreach(package fcl hwy urdfdom assimp OpenSSL ompl Boost NLopt Ceres nlohmann_json PkgConfig)
  list(APPEND disabled -DCMAKE_DISABLE_FIND_PACKAGE_${package}=ON)
endforeach()
run(${CMAKE_COMMAND} -S ${CONSUMER_SOURCE_DIR}/goalsets -B ${WORK_DIR}/goalsets ${configure}
    ${disabled})
run(${CMAKE_COMMAND} --build ${WORK_DIR}/goalsets)
run(${no_data_dir} ${WORK_DIR}/goalsets/goalsets_consumer)
expect_moved_data("goalsets consumer")
# A component that does not exist is refused by name.
execute_process(COMMAND ${CMAKE_COMMAND} -S ${CONSUMER_SOURCE_DIR}/goalsets
                        -B ${WORK_DIR}/nosuch ${configure} -DCOMPONENT=nosuch
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(FIND "${err}" "no component 'nosuch'" at)
if(rc EQUAL 0 OR at EQUAL -1)
  message(FATAL_ERROR "find_package(multigoal COMPONENTS nosuch) was not refused by name "
                      "(${rc}):\n${out}\n${err}")
endif()
# Without its data, an installed copy says so: nothing leads it back to the build machine's
# trees, whose data would hide the broken install.
file(RENAME ${prefix}/share/multigoal/robots ${prefix}/share/multigoal/robots.away)
execute_process(COMMAND ${no_data_dir} ${prefix}/bin/multigoal ik --robot ur5
                        --pose -0.4 0.3 0.45 0 1 0 0
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(RENAME ${prefix}/share/multigoal/robots.away ${prefix}/share/multigoal/robots)
set(expected "no multigoal data directory: looked in ${prefix}/share/multigoal (no robots/ in it)")
string(FIND "${err}" "${expected}" at)
if(NOT rc EQUAL 3 OR at EQUAL -1 OR NOT out STREQUAL "")
  message(FATAL_ERROR "an installed copy without its data did not say so (${rc}):\n${out}\n${err}")
endif()

message("consumer test: every check passed")
