find_package(GTest REQUIRED)
include(GoogleTest)

# multigoal_add_test(<name> <source> LIBS ...)
function(multigoal_add_test name source)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main multigoal_warnings)
  target_compile_definitions(${name} PRIVATE
    MULTIGOAL_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    MULTIGOAL_TEST_FIXTURES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fixtures"
    $<$<BOOL:${MULTIGOAL_SANITIZE}>:MULTIGOAL_TEST_SANITIZED>)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "MULTIGOAL_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
endfunction()

multigoal_add_test(test_number_parsing core/test_number_parsing.cpp LIBS multigoal::core)
multigoal_add_test(test_yaml_reader core/test_yaml_reader.cpp LIBS multigoal::core)
multigoal_add_test(test_atomic_file core/test_atomic_file.cpp LIBS multigoal::core)
multigoal_add_test(test_directory_lock core/test_directory_lock.cpp LIBS multigoal::core)
multigoal_add_test(test_random core/test_random.cpp LIBS multigoal::core)
multigoal_add_test(test_ur_model kinematics/test_ur_model.cpp LIBS multigoal::kinematics)
multigoal_add_test(test_forward_kinematics kinematics/test_forward_kinematics.cpp
                   LIBS multigoal::kinematics)
multigoal_add_test(test_pose kinematics/test_pose.cpp LIBS multigoal::kinematics)
multigoal_add_test(test_ur_ik kinematics/test_ur_ik.cpp LIBS multigoal::kinematics)
multigoal_add_test(test_equivalent_configurations goalsets/test_equivalent_configurations.cpp
                   LIBS multigoal::goalsets)
multigoal_add_test(test_goal_set goalsets/test_goal_set.cpp LIBS multigoal::goalsets)
multigoal_add_test(test_goal_region goalsets/test_goal_region.cpp LIBS multigoal::goalsets)
multigoal_add_test(test_cli cli/test_cli.cpp LIBS multigoal::kinematics)
target_compile_definitions(test_cli PRIVATE MULTIGOAL_EXE="$<TARGET_FILE:multigoal>"
                           MULTIGOAL_VIEWER_BUILT=$<BOOL:${MULTIGOAL_VIEWER_BUILT}>)
add_dependencies(test_cli multigoal)
multigoal_add_test(test_full_disk cli/test_full_disk.cpp)
target_compile_definitions(test_full_disk PRIVATE MULTIGOAL_EXE="$<TARGET_FILE:multigoal>")
add_dependencies(test_full_disk multigoal)

# The installed package stands alone: install this build into a temporary prefix, move it, then
# run the command and the Python module from there, and build and run two consumer projects
# against it (find_package(multigoal), and its goal-set component alone).
add_test(NAME consumer_find_package
         COMMAND ${CMAKE_COMMAND}
                 -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_work
                 "-DCONSUMER_FLAGS=$<$<BOOL:${MULTIGOAL_SANITIZE}>:${MULTIGOAL_SANITIZE_FLAGS}>"
                 -DCONSUMER_CXX=${CMAKE_CXX_COMPILER}
                 "-DPYTHON=$<$<BOOL:${MULTIGOAL_PYTHON}>:${Python3_EXECUTABLE}>"
                 -DPYTHON_SITE=${MULTIGOAL_PYTHON_SITE}
                 -DVIEWER=${MULTIGOAL_VIEWER_BUILT}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
# Its exit status decides (every check in the script is a FATAL_ERROR).
set_tests_properties(consumer_find_package PROPERTIES TIMEOUT 600)

multigoal_add_test(test_scene collision/test_scene.cpp LIBS multigoal::collision)
multigoal_add_test(test_robot_geometry collision/test_robot_geometry.cpp LIBS multigoal::collision)
target_compile_definitions(test_robot_geometry PRIVATE MULTIGOAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
multigoal_add_test(test_collision_world collision/test_collision_world.cpp LIBS multigoal::collision)
multigoal_add_test(test_sphere_checker collision/test_sphere_checker.cpp LIBS multigoal::tasks)
multigoal_add_test(test_checked_trajectory collision/test_checked_trajectory.cpp
                   LIBS multigoal::planners multigoal::tasks)
multigoal_add_test(test_tasks tasks/test_tasks.cpp LIBS multigoal::tasks multigoal::planners)
# Published problems, unpacked as they are (tests/fixtures/published/README.md).
set(MULTIGOAL_PUBLISHED_ARCHIVE ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/published/ur5_box_cage.tar.bz2)
set(MULTIGOAL_PUBLISHED_DIR ${CMAKE_CURRENT_BINARY_DIR}/published/ur5_box_cage)
file(REMOVE_RECURSE ${MULTIGOAL_PUBLISHED_DIR})
file(MAKE_DIRECTORY ${MULTIGOAL_PUBLISHED_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} -E tar xjf ${MULTIGOAL_PUBLISHED_ARCHIVE}
                WORKING_DIRECTORY ${MULTIGOAL_PUBLISHED_DIR} RESULT_VARIABLE MULTIGOAL_UNPACKED)
if(NOT MULTIGOAL_UNPACKED EQUAL 0)
  message(FATAL_ERROR "cannot unpack ${MULTIGOAL_PUBLISHED_ARCHIVE}: ${MULTIGOAL_UNPACKED}")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${MULTIGOAL_PUBLISHED_ARCHIVE})
multigoal_add_test(test_published_problems tasks/test_published_problems.cpp
                   LIBS multigoal::tasks multigoal::planners)
file(SHA256 ${MULTIGOAL_PUBLISHED_ARCHIVE} MULTIGOAL_PUBLISHED_SHA256)
target_compile_definitions(test_published_problems PRIVATE
                           MULTIGOAL_PUBLISHED_DIR="${MULTIGOAL_PUBLISHED_DIR}"
                           MULTIGOAL_PUBLISHED_SHA256="${MULTIGOAL_PUBLISHED_SHA256}")
# The robots' published meshes and the UR5 + Robotiq URDF, as they are: the URDF beside the
# meshes it names (meshes/... and package://meshes/... both resolve in robots/ur5/).
set(MULTIGOAL_ROBOTS_DIR ${CMAKE_CURRENT_BINARY_DIR}/published/robots)
file(REMOVE_RECURSE ${MULTIGOAL_ROBOTS_DIR})
file(MAKE_DIRECTORY ${MULTIGOAL_ROBOTS_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} -E tar xjf
                        ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/published/collision_meshes.tar.bz2
                WORKING_DIRECTORY ${MULTIGOAL_ROBOTS_DIR} RESULT_VARIABLE MULTIGOAL_UNPACKED)
if(NOT MULTIGOAL_UNPACKED EQUAL 0)
  message(FATAL_ERROR "cannot unpack collision_meshes.tar.bz2: ${MULTIGOAL_UNPACKED}")
endif()
configure_file(fixtures/published/ur5_robotiq85.urdf ${MULTIGOAL_ROBOTS_DIR}/ur5/ur5_robotiq85.urdf
               COPYONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/published/collision_meshes.tar.bz2)
file(SHA256 ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/published/collision_meshes.tar.bz2
     MULTIGOAL_MESHES_SHA256)
file(SHA256 ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/published/ur5_robotiq85.urdf
     MULTIGOAL_URDF_SHA256)
multigoal_add_test(test_urdf_fragment collision/test_urdf_fragment.cpp
                   LIBS multigoal::tasks multigoal::planners)
target_compile_definitions(test_urdf_fragment PRIVATE
                           MULTIGOAL_ROBOTS_DIR="${MULTIGOAL_ROBOTS_DIR}"
                           MULTIGOAL_PUBLISHED_DIR="${MULTIGOAL_PUBLISHED_DIR}"
                           MULTIGOAL_MESHES_SHA256="${MULTIGOAL_MESHES_SHA256}"
                           MULTIGOAL_URDF_SHA256="${MULTIGOAL_URDF_SHA256}")
multigoal_add_test(test_moveit_request tasks/test_moveit_request.cpp LIBS multigoal::tasks)
multigoal_add_test(test_task_digest tasks/test_task_digest.cpp LIBS multigoal::tasks)
multigoal_add_test(test_time_optimal trajectory/test_time_optimal.cpp LIBS multigoal::trajectory)
multigoal_add_test(test_joint_trajectory trajectory/test_joint_trajectory.cpp
                   LIBS multigoal::trajectory)
multigoal_add_test(test_rrt_connect_star sampling/test_rrt_connect_star.cpp LIBS multigoal::planners multigoal::tasks)
multigoal_add_test(test_paths_to_goals sampling/test_paths_to_goals.cpp LIBS multigoal::sampling multigoal::tasks)
multigoal_add_test(test_joint_nearest sampling/test_joint_nearest.cpp LIBS multigoal::sampling)
# The index is private to the sampling library: its header from the source, nanoflann's beside.
target_include_directories(test_joint_nearest PRIVATE ${PROJECT_SOURCE_DIR}/sampling/src)
target_include_directories(test_joint_nearest SYSTEM PRIVATE ${MULTIGOAL_NANOFLANN_INCLUDE_DIR})
multigoal_add_test(test_goal_set_optimiser optimisation/test_goal_set_optimiser.cpp LIBS multigoal::optimisation multigoal::tasks)
multigoal_add_test(test_trajectory_problem optimisation/test_trajectory_problem.cpp LIBS multigoal::optimisation multigoal::tasks)
multigoal_add_test(test_optimiser_planner planners/test_optimiser_planner.cpp LIBS multigoal::planners multigoal::tasks)
multigoal_add_test(test_registry planners/test_registry.cpp LIBS multigoal::planners multigoal::tasks)
multigoal_add_test(test_plan planners/test_plan.cpp LIBS multigoal::planners multigoal::tasks)
multigoal_add_test(test_query planners/test_query.cpp LIBS multigoal::planners multigoal::tasks)
multigoal_add_test(test_hybrid_planner planners/test_hybrid_planner.cpp LIBS multigoal::planners multigoal::tasks)
find_package(fcl REQUIRED)
multigoal_add_test(test_distance_field collision/test_distance_field.cpp LIBS multigoal::collision fcl)
multigoal_add_test(test_statistics comparison/test_statistics.cpp LIBS multigoal::comparison)
multigoal_add_test(test_spec comparison/test_spec.cpp LIBS multigoal::comparison)
multigoal_add_test(test_runs_file comparison/test_runs_file.cpp LIBS multigoal::comparison)
# The comparison's sweeps are shared by its cases, so the binary runs as one ctest case (one
# set of reference sweeps) rather than one process per case.
add_executable(test_compare comparison/test_compare.cpp)
target_link_libraries(test_compare PRIVATE GTest::gtest_main multigoal_warnings)
target_compile_definitions(test_compare PRIVATE MULTIGOAL_EXE="$<TARGET_FILE:multigoal>")
target_include_directories(test_compare PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(test_compare multigoal)
add_test(NAME comparison_sweeps COMMAND test_compare)
set_tests_properties(comparison_sweeps PROPERTIES TIMEOUT 600
                     ENVIRONMENT "MULTIGOAL_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
add_subdirectory(cluster)

# Under the sanitizers (scripts/test-sanitizers) comparison_sweeps is left out: instrumented, its
# sweeps take over ten minutes. This one sweep runs both families through the forked workers,
# the CSV and the report, from an empty directory each time; any sanitizer report fails it.
if(MULTIGOAL_SANITIZE)
  set(sanitized_sweep_dir ${CMAKE_CURRENT_BINARY_DIR}/sanitized_sweep)
  add_test(NAME sanitized_sweep_clean
           COMMAND ${CMAKE_COMMAND} -E remove_directory ${sanitized_sweep_dir})
  add_test(NAME sanitized_sweep
           COMMAND multigoal compare --task cubicle --query-list 3
                   --planners RRTConnect*+S,optimiser-discrete --goals 1,3
                   --select closest,random --iterations 200 --jobs 2 --out ${sanitized_sweep_dir})
  set_tests_properties(sanitized_sweep_clean PROPERTIES FIXTURES_SETUP sanitized_sweep)
  set_tests_properties(sanitized_sweep PROPERTIES FIXTURES_REQUIRED sanitized_sweep TIMEOUT 600
                       ENVIRONMENT "MULTIGOAL_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
endif()

# The Python module, by pytest, from the build tree.
if(TARGET multigoal_python)
  add_test(NAME python_module
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/python/test_multigoal.py)
  set_tests_properties(python_module PROPERTIES
                       ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:multigoal_python>;MULTIGOAL_VIEWER_BUILT=$<BOOL:${MULTIGOAL_VIEWER_BUILT}>;MULTIGOAL_EXE=$<TARGET_FILE:multigoal>")
endif()

# `pip install .` into a fresh virtual environment, from this build tree (pyproject.toml).
if(TARGET multigoal_python)
  add_test(NAME python_pip_install
           COMMAND ${CMAKE_COMMAND} -DPYTHON=${Python3_EXECUTABLE} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/pip_work
                   -DVIEWER=${MULTIGOAL_VIEWER_BUILT}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/python/run_pip_install_test.cmake)
  set_tests_properties(python_pip_install PROPERTIES TIMEOUT 600)
endif()

if(MULTIGOAL_VIEWER_BUILT)
  multigoal_add_test(test_view_page view/test_view_page.cpp LIBS multigoal::view)
endif()

# The 3D page in headless chromium (puppeteer-core from view/web's npm lock). Left out of the
# sanitizer build: the browser is not ours to sanitize, and the pages come from the same code.
find_program(MULTIGOAL_CHROMIUM chromium)
if(MULTIGOAL_VIEWER_BUILT AND MULTIGOAL_CHROMIUM AND NOT MULTIGOAL_SANITIZE)
  add_test(NAME view_page_in_browser
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/view/test_view_page.sh $<TARGET_FILE:multigoal>
                   ${PROJECT_SOURCE_DIR}/view/web ${CMAKE_CURRENT_BINARY_DIR}/view_page)
  set_tests_properties(view_page_in_browser PROPERTIES TIMEOUT 300
                       ENVIRONMENT "MULTIGOAL_DATA_DIR=${PROJECT_SOURCE_DIR}/data;MULTIGOAL_CHROMIUM=${MULTIGOAL_CHROMIUM}")
endif()
