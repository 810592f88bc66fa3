#pragma once
/// \file
/// \brief The Python module's argument and conversion helpers. Arguments are taken as Python
/// objects and checked here, so that a wrong type or a value out of range is one ValueError
/// naming the argument (pybind's own conversion would raise TypeError with every signature of
/// the function), with the command line's limits: each checker throws InvalidArgument (the
/// module's ValueError) whose text starts with the argument's name.

// Every file of the module includes this one, so that each sees the same type conversions
// (Eigen, numpy, the STL's), as pybind11 requires.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <string>

#include "multigoal/goalsets/goal_set.h"
#include "multigoal/kinematics/types.h"

namespace multigoal::python {

namespace py = pybind11;

/// The value's repr as an error message quotes it: one line of at most 60 bytes.
std::string shown(const py::handle& value);

/// Whether the value is an integer: a Python int or anything with __index__ (numpy's
/// integers), not a bool.
bool isInteger(const py::handle& value);

/// The value as a Python int (numpy's integers through __index__); empty when it is none.
py::object asInt(const py::handle& value);

/// An int (not a bool) from `lo` to `hi`; else InvalidArgument "NAME: VALUE is not an integer
/// from LO to HI".
long long integerArg(const py::handle& value, const std::string& name, long long lo, long long hi);

/// A seed: an int from 0 to 2^64 - 1, as the command line's --seed; else InvalidArgument
/// "seed: VALUE is not an integer from 0 to 2^64 - 1".
std::uint64_t seedArg(const py::handle& value);

/// A real number (an int or a float, numpy's too; not a string or a bool); else
/// InvalidArgument "NAME: VALUE is not a number".
double numberArg(const py::handle& value, const std::string& name);

/// A text argument (a str); else InvalidArgument "NAME: VALUE is not a string".
std::string textArg(const py::handle& value, const std::string& name);

/// A query index: any long (its range is the task's to check); else integerArg's
/// InvalidArgument for "query".
long queryArg(const py::handle& value);

/// A goal count as text: N (an int >= 1 or its text) or "all"; an int below 1 or anything but
/// an int or a str is InvalidArgument "goals: ..." (the text is the caller's to parse).
std::string goalsArg(const py::handle& value);

/// A 6-vector of finite joint values within 100 rad from any sequence or array; else
/// InvalidArgument naming it by `what` (and the joint).
kinematics::Configuration configuration(const py::handle& value, const char* what);

/// A pose from a 4x4 rigid transform or a (position [x, y, z], quaternion [w, x, y, z]) pair,
/// its position within 1000 m; else InvalidArgument naming it by `what`.
kinematics::Pose pose(const py::handle& value, const std::string& what);

/// A scene object's pose: pose()'s, with its coordinates within 1000 m as every scene reader
/// requires; else InvalidArgument naming it by `what`.
kinematics::Pose placed(const py::handle& value, const std::string& what);

/// Sets the Python exception `type` with the message as its text, one line (a control
/// character from a file or an argument shown as '?'); bytes that are not UTF-8 (a file's,
/// quoted in it) are replaced, not allowed to empty the message.
void raise(PyObject* type, const char* raw);

/// The path as an N x 6 numpy array.
py::array_t<double> pathArray(const kinematics::Path& path);

/// A path from an array of shape (N, 6) of finite joint values within 100 rad; else
/// InvalidArgument "path: ..." (naming the waypoint).
kinematics::Path pathFrom(const py::handle& value);

/// A goal configuration as plan() and Task.goal_set give it: a dict of index, q, pose,
/// ik_index, equivalent_index and rank (and the old names branch and equivalent).
py::dict goalDict(const goalsets::GoalConfiguration& g, int index);

}  // namespace multigoal::python
