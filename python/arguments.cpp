#include "arguments.h"

#include <cmath>
#include <limits>

#include "multigoal/collision/scene.h"
#include "multigoal/core/errors.h"
#include "multigoal/kinematics/pose.h"

namespace multigoal::python {

using kinematics::Configuration;
using kinematics::Path;
using kinematics::Pose;

std::string shown(const py::handle& value) {
  return messageText(py::repr(value).cast<std::string>(), 60);
}

bool isInteger(const py::handle& value) {
  return PyIndex_Check(value.ptr()) && !py::isinstance<py::bool_>(value);
}

py::object asInt(const py::handle& value) {
  if (!isInteger(value)) return py::object();
  py::object index = py::reinterpret_steal<py::object>(PyNumber_Index(value.ptr()));
  if (!index) PyErr_Clear();
  return index;
}

long long integerArg(const py::handle& value, const std::string& name, long long lo, long long hi) {
  int overflow = 0;
  const py::object i = asInt(value);
  const long long v = i ? PyLong_AsLongLongAndOverflow(i.ptr(), &overflow) : 0;
  if (!i || overflow != 0 || v < lo || v > hi) {
    throw InvalidArgument(name + ": " + shown(value) + " is not an integer from " +
                          std::to_string(lo) + " to " + std::to_string(hi));
  }
  return v;
}

std::uint64_t seedArg(const py::handle& value) {
  if (const py::object i = asInt(value)) {
    const unsigned long long v = PyLong_AsUnsignedLongLong(i.ptr());
    if (!PyErr_Occurred()) return v;
    PyErr_Clear();
  }
  throw InvalidArgument("seed: " + shown(value) + " is not an integer from 0 to " +
                        std::to_string(std::numeric_limits<std::uint64_t>::max()));
}

double numberArg(const py::handle& value, const std::string& name) {
  if (py::isinstance<py::str>(value) || py::isinstance<py::bool_>(value) ||
      !(isInteger(value) || PyFloat_Check(value.ptr()) || py::hasattr(value, "__float__"))) {
    throw InvalidArgument(name + ": " + shown(value) + " is not a number");
  }
  return value.cast<double>();
}

std::string textArg(const py::handle& value, const std::string& name) {
  if (!py::isinstance<py::str>(value)) {
    throw InvalidArgument(name + ": " + shown(value) + " is not a string");
  }
  return value.cast<std::string>();
}

long queryArg(const py::handle& value) {
  return static_cast<long>(integerArg(value, "query", std::numeric_limits<long>::min(),
                                      std::numeric_limits<long>::max()));
}

std::string goalsArg(const py::handle& value) {
  if (isInteger(value)) {
    return std::to_string(integerArg(value, "goals", 1, std::numeric_limits<long long>::max()));
  }
  if (!py::isinstance<py::str>(value)) {
    throw InvalidArgument("goals: " + shown(value) + " is not a count >= 1 or 'all'");
  }
  return value.cast<std::string>();
}

Configuration configuration(const py::handle& value, const char* what) {
  if (value.is_none()) throw InvalidArgument(std::string(what) + ": None, expected 6 joint values");
  const auto array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!array || array.ndim() != 1 || array.shape(0) != 6) {
    throw InvalidArgument(std::string(what) + ": expected 6 joint values");
  }
  Configuration q;
  for (int j = 0; j < 6; ++j) {
    q[j] = array.at(j);
    if (!std::isfinite(q[j])) {
      throw InvalidArgument(std::string(what) + ": joint " + std::to_string(j + 1) +
                            " is not a finite number");
    }
    // As the command line's: beyond 100 rad a joint value is a mistake (and its distances to
    // the goals lose their ranks).
    if (!(std::abs(q[j]) <= 100.0)) {
      throw InvalidArgument(std::string(what) + ": joint " + std::to_string(j + 1) +
                            " is beyond 100 rad");
    }
  }
  return q;
}

Pose pose(const py::handle& value, const std::string& what) {
  if (value.is_none()) throw InvalidArgument(what + ": None, expected a pose");
  // A pair is (position, quaternion); any other sequence (a nested list of four rows) is read
  // as a matrix below.
  if ((py::isinstance<py::tuple>(value) || py::isinstance<py::list>(value)) &&
      py::len(value) == 2) {
    const auto parts = py::reinterpret_borrow<py::sequence>(value);
    const auto p = py::array_t<double, py::array::forcecast>::ensure(parts[0]);
    const auto r = py::array_t<double, py::array::forcecast>::ensure(parts[1]);
    if (!p || !r || p.ndim() != 1 || p.shape(0) != 3 || r.ndim() != 1 || r.shape(0) != 4) {
      throw InvalidArgument(what + ": expected a position of 3 and a quaternion of 4 numbers");
    }
    // As the command line's poses: within 1000 m.
    for (py::ssize_t i = 0; i < 3; ++i) {
      if (!(std::abs(p.at(i)) <= collision::kMaxExtent)) {
        throw InvalidArgument(what + ": position " + std::to_string(i + 1) +
                              " is not a finite number within 1000 m");
      }
    }
    // The library's own checks: finite entries, a quaternion of non-zero length (normalised).
    try {
      return kinematics::poseFromPositionQuaternion(p.at(0), p.at(1), p.at(2), r.at(0), r.at(1),
                                                    r.at(2), r.at(3));
    } catch (const InvalidArgument& e) {
      throw InvalidArgument(what + ": " + e.what());
    }
  }
  const auto m = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!m || m.ndim() != 2 || m.shape(0) != 4 || m.shape(1) != 4) {
    throw InvalidArgument(what + ": expected a 4x4 matrix or (position, quaternion w x y z)");
  }
  Eigen::Matrix4d h;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) h(i, j) = m.at(i, j);
  }
  if (!h.allFinite()) throw InvalidArgument(what + ": not finite");
  if (!(h.topRightCorner<3, 1>().cwiseAbs().maxCoeff() <= collision::kMaxExtent)) {
    throw InvalidArgument(what + ": position beyond 1000 m");
  }
  const Eigen::Matrix3d R = h.topLeftCorner<3, 3>();
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 ||
      R.determinant() < 0.0 ||
      (h.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-9) {
    throw InvalidArgument(what + ": the 4x4 matrix is not a rigid transform");
  }
  Pose X = Pose::Identity();
  X.linear() = R;
  X.translation() = h.topRightCorner<3, 1>();
  return X;
}

Pose placed(const py::handle& value, const std::string& what) {
  const Pose X = pose(value, what);
  if (!(X.translation().cwiseAbs().maxCoeff() <= collision::kMaxExtent)) {
    throw InvalidArgument(what + ": coordinates beyond 1000 m");
  }
  return X;
}

void raise(PyObject* type, const char* raw) {
  const std::string message = messageText(raw, 4000);
  PyObject* text =
      PyUnicode_DecodeUTF8(message.data(), static_cast<Py_ssize_t>(message.size()), "replace");
  PyErr_SetObject(type, text);
  Py_XDECREF(text);
}

py::array_t<double> pathArray(const Path& path) {
  py::array_t<double> out({static_cast<py::ssize_t>(path.size()), static_cast<py::ssize_t>(6)});
  auto w = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < path.size(); ++i) {
    for (int j = 0; j < 6; ++j) w(static_cast<py::ssize_t>(i), j) = path[i][j];
  }
  return out;
}

Path pathFrom(const py::handle& value) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!a || a.ndim() != 2 || a.shape(1) != 6) {
    throw InvalidArgument("path: expected an array of shape (N, 6)");
  }
  Path path;
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    Configuration q;
    for (int j = 0; j < 6; ++j) q[j] = a.at(i, j);
    if (!q.allFinite()) {
      throw InvalidArgument("path: waypoint " + std::to_string(i) + " is not finite");
    }
    // As the command line's path files: beyond 100 rad a joint value is a mistake.
    if (!(q.cwiseAbs().maxCoeff() <= 100.0)) {
      throw InvalidArgument("path: waypoint " + std::to_string(i) + " has a joint beyond 100 rad");
    }
    path.push_back(q);
  }
  return path;
}

py::dict goalDict(const goalsets::GoalConfiguration& g, int index) {
  py::dict d;
  d["index"] = index;
  d["q"] = Eigen::VectorXd(g.q);
  d["pose"] = g.pose_index;
  d["ik_index"] = g.ik_index;
  d["equivalent_index"] = g.equivalent_index;
  d["rank"] = g.rank;
  // The names before 2026-12-24, kept for one release.
  d["branch"] = g.ik_index;
  d["equivalent"] = g.equivalent_index;
  return d;
}

}  // namespace multigoal::python
