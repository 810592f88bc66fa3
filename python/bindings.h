#pragma once
/// \file
/// \brief The Python module's definitions, one function an area, each adding its functions and
/// classes to the module. module.cpp calls them in this order: a binding that takes a class
/// (Scene, Task) comes after that class's, so that its signature names the class.

#include <pybind11/pybind11.h>

namespace multigoal::python {

/// ik and forward_kinematics.
void bindKinematics(pybind11::module_& m);

/// The Scene class: scene objects from a file or added from Python.
void bindScene(pybind11::module_& m);

/// The Task class: from a task file, built from its parts or from a MoveIt request.
void bindTask(pybind11::module_& m);

/// plan, optimise, planners and planner_table.
void bindPlanning(pybind11::module_& m);

/// view: the 3D page of a query and paths.
void bindView(pybind11::module_& m);

/// time_parameterise: the time-optimal trajectory along a path.
void bindTrajectory(pybind11::module_& m);

}  // namespace multigoal::python
