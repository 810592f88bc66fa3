# The Python module `multigoal` (pybind11, numpy): importable from this build directory
# (PYTHONPATH=build/python), installed by `cmake --install` into the Python site path under the
# install prefix (PREFIX/lib/pythonX.Y/dist-packages, on Debian's sys.path for /usr/local).
# NO_EXTRAS: no link-time optimisation (its serial-LTRANS note is a warning) and no strip.
pybind11_add_module(multigoal_python NO_EXTRAS module.cpp arguments.cpp loaded_task.cpp
                    bind_kinematics.cpp bind_scene.cpp bind_task.cpp bind_planning.cpp
                    bind_view.cpp bind_trajectory.cpp)
set_target_properties(multigoal_python PROPERTIES OUTPUT_NAME multigoal
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(multigoal_python PRIVATE multigoal::planners multigoal::tasks
                      multigoal::trajectory multigoal::view multigoal_warnings)
# The libraries' symbols stay inside the module: calls between them bind directly, as in the
# multigoal executable, not through the PLT (a shared object's default, which made planning
# about 5% slower than the CLI's on the same path; issue 33).
target_link_options(multigoal_python PRIVATE -Wl,--exclude-libs,ALL -Wl,-Bsymbolic)
install(TARGETS multigoal_python LIBRARY DESTINATION ${MULTIGOAL_PYTHON_SITE})
