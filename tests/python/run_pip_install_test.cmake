# `pip install .` into a fresh virtual environment (Debian's Python with its numpy through
# --system-site-packages; --no-build-isolation and --no-index: Debian's setuptools, no network),
# reusing this build tree; then, from outside the source tree and with no MULTIGOAL_ variable
# set, the environment's module plans, times and views a query with the data pip installed.
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                  WORKING_DIRECTORY ${WORK_DIR})
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()
set(clean_env ${CMAKE_COMMAND} -E env --unset=MULTIGOAL_DATA_DIR --unset=MULTIGOAL_VIEWER_JS
    --unset=PYTHONPATH --unset=PIP_INDEX_URL)

run(${PYTHON} -m venv --system-site-packages ${WORK_DIR}/venv)
run(${clean_env} MULTIGOAL_CMAKE_BUILD_DIR=${BUILD_DIR} ${WORK_DIR}/venv/bin/pip install
    --no-build-isolation --no-index --quiet ${SOURCE_DIR})
run(${clean_env} ${WORK_DIR}/venv/bin/python -c
    "import multigoal as mg, os, sys\n\
venv = os.path.realpath(sys.argv[1])\n\
assert os.path.realpath(mg.__file__).startswith(venv + '/lib/'), mg.__file__\n\
assert os.path.realpath(mg.data_directory()) == venv + '/share/multigoal', mg.data_directory()\n\
t = mg.Task('cubicle')\n\
r = mg.plan(t, 0, planner='RRTConnect*+S', goals='32', iterations=2000, seed=1)\n\
assert r['solved'], r['reason']\n\
duration, *_ = mg.time_parameterise(r['path'], task=t, query=0)\n\
assert duration > 0, duration\n\
if sys.argv[3] == 'ON': assert mg.view(t, 0, [r['path']], sys.argv[2]) == []\n\
print('pip: version', mg.__version__, 'data:', mg.data_directory())\n"
    ${WORK_DIR}/venv ${WORK_DIR}/page.html ${VIEWER})
message("${last_output}")
