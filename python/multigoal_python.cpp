// The Python module `multigoal`: the library's own functions on numpy arrays, no second
// implementation of anything. Tasks come from their files or are built here from a robot, a
// tool, a joint-limit profile, a scene (from a file or from Python) and goal poses; every run
// goes through planners::plan, as the `plan` command's do. Errors are the library's, raised as
// ValueError (bad input: DataError, InvalidArgument) or RuntimeError (anything else) with the
// same one-line text the command line prints.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <ompl/util/Console.h>

#include <cmath>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "multigoal/collision/checked_trajectory.h"
#include "multigoal/collision/collision_world.h"
#include "multigoal/collision/scene.h"
#include "multigoal/core/errors.h"
#include "multigoal/goalsets/goal_region.h"
#include "multigoal/goalsets/goal_set.h"
#include "multigoal/kinematics/forward_kinematics.h"
#include "multigoal/kinematics/inverse_kinematics.h"
#include "multigoal/kinematics/pose.h"
#include "multigoal/planners/plan.h"
#include "multigoal/planners/query.h"
#include "multigoal/planners/registry.h"
#include "multigoal/sampling/ompl_adapters.h"
#include "multigoal/tasks/moveit_request.h"
#include "multigoal/tasks/task.h"
#include "multigoal/trajectory/time_optimal.h"
#include "multigoal/view/view_page.h"

namespace py = pybind11;

namespace multigoal::python {
namespace {

using kinematics::Configuration;
using kinematics::Path;
using kinematics::Pose;

// Arguments taken as Python objects and checked here, so that a wrong type or a value out of
// range is one ValueError naming the argument (pybind's own conversion would raise TypeError
// with every signature of the function), with the command line's limits.
std::string shown(const py::handle& value) {
  return messageText(py::repr(value).cast<std::string>(), 60);
}

// An integer: a Python int or anything with __index__ (numpy's integers), not a bool.
bool isInteger(const py::handle& value) {
  return PyIndex_Check(value.ptr()) && !py::isinstance<py::bool_>(value);
}

// The value as a Python int (numpy's integers through __index__); empty when it is none.
py::object asInt(const py::handle& value) {
  if (!isInteger(value)) return py::object();
  py::object index = py::reinterpret_steal<py::object>(PyNumber_Index(value.ptr()));
  if (!index) PyErr_Clear();
  return index;
}

// An int (not a bool) from `lo` to `hi`.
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

// A seed: an int from 0 to 2^64 - 1, as the command line's --seed.
std::uint64_t seedArg(const py::handle& value) {
  if (const py::object i = asInt(value)) {
    const unsigned long long v = PyLong_AsUnsignedLongLong(i.ptr());
    if (!PyErr_Occurred()) return v;
    PyErr_Clear();
  }
  throw InvalidArgument("seed: " + shown(value) + " is not an integer from 0 to " +
                        std::to_string(std::numeric_limits<std::uint64_t>::max()));
}

// A real number (an int or a float, numpy's too; not a string or a bool).
double numberArg(const py::handle& value, const std::string& name) {
  if (py::isinstance<py::str>(value) || py::isinstance<py::bool_>(value) ||
      !(isInteger(value) || PyFloat_Check(value.ptr()) || py::hasattr(value, "__float__"))) {
    throw InvalidArgument(name + ": " + shown(value) + " is not a number");
  }
  return value.cast<double>();
}

// A text argument.
std::string textArg(const py::handle& value, const std::string& name) {
  if (!py::isinstance<py::str>(value)) {
    throw InvalidArgument(name + ": " + shown(value) + " is not a string");
  }
  return value.cast<std::string>();
}

// A query index (its range is the task's to check).
long queryArg(const py::handle& value) {
  return static_cast<long>(integerArg(value, "query", std::numeric_limits<long>::min(),
                                      std::numeric_limits<long>::max()));
}

// A goal count: N (an int or its text) or "all".
std::string goalsArg(const py::handle& value) {
  if (isInteger(value)) {
    return std::to_string(integerArg(value, "goals", 1, std::numeric_limits<long long>::max()));
  }
  if (!py::isinstance<py::str>(value)) {
    throw InvalidArgument("goals: " + shown(value) + " is not a count >= 1 or 'all'");
  }
  return value.cast<std::string>();
}

// A 6-vector of finite joint values from any sequence or array; `what` names it in errors.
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

// A pose from a 4x4 homogeneous matrix or a (position [x, y, z], quaternion [w, x, y, z]) pair.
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

// A scene object's pose: within 1000 m, as every scene reader requires.
Pose placed(const py::handle& value, const std::string& what) {
  const Pose X = pose(value, what);
  if (!(X.translation().cwiseAbs().maxCoeff() <= collision::kMaxExtent)) {
    throw InvalidArgument(what + ": coordinates beyond 1000 m");
  }
  return X;
}

// A message as the exception's text, one line (a control character from a file or an argument
// shown as '?'); bytes that are not UTF-8 (a file's, quoted in it) are replaced, not allowed to
// empty the message.
void raise(PyObject* type, const char* raw) {
  const std::string message = messageText(raw, 4000);
  PyObject* text =
      PyUnicode_DecodeUTF8(message.data(), static_cast<Py_ssize_t>(message.size()), "replace");
  PyErr_SetObject(type, text);
  Py_XDECREF(text);
}

// A scene object added after the checks every scene reader makes: a new, non-empty id, its
// lengths positive and within 1000 m, its pose within 1000 m.
void addObject(collision::Scene& s, const char* kind, const std::string& id,
               std::initializer_list<double> lengths, const char* what, collision::Shape shape,
               const py::handle& at) {
  const std::string named = std::string(kind) + " '" + id + "'";
  if (id.empty()) throw InvalidArgument(std::string(kind) + ": an object needs an id");
  if (s.find(id) >= 0) throw InvalidArgument("object '" + id + "': id already used");
  for (double v : lengths) {
    if (!(v > 0.0) || !(v <= collision::kMaxExtent)) {
      throw InvalidArgument(named + ": " + what + " must be positive and at most 1000 m");
    }
  }
  s.objects.push_back({id, shape, placed(at, named + " pose")});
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

// A task and its loaded context: what every call on a query needs.
struct LoadedTask {
  tasks::Task task;
  tasks::TaskContext context;

  const tasks::Query& query(long k) const {
    if (k < 0 || static_cast<std::size_t>(k) >= task.queries.size()) {
      throw InvalidArgument("query " + std::to_string(k) + ": the task has " +
                            std::to_string(task.queries.size()) + " queries (0.." +
                            std::to_string(static_cast<long>(task.queries.size()) - 1) + ")");
    }
    return task.queries[static_cast<std::size_t>(k)];
  }
};

std::shared_ptr<LoadedTask> loadTask(const std::string& name_or_path) {
  auto t = std::make_shared<LoadedTask>();
  t->task = tasks::task(name_or_path);
  t->context = tasks::loadContext(t->task);
  return t;
}

// A goal region as (nominal tool pose, free axis): the pose turned about the axis (in the
// world frame, through the pose's origin) by any angle is a goal, as a vine cut's; the axis is
// the nominal pose's tool y axis, as the continuous optimiser's region constraint takes it.
goalsets::GoalRegion region(const py::handle& value) {
  if (!(py::isinstance<py::tuple>(value) || py::isinstance<py::list>(value)) ||
      py::len(value) != 2) {
    throw InvalidArgument("region: expected (nominal pose, free axis [x, y, z])");
  }
  const auto parts = py::reinterpret_borrow<py::sequence>(value);
  goalsets::GoalRegion r;
  r.nominal = placed(parts[0], "region's nominal pose");
  const auto axis = py::array_t<double, py::array::forcecast>::ensure(parts[1]);
  if (!axis || axis.ndim() != 1 || axis.shape(0) != 3) {
    throw InvalidArgument("region: the free axis is not 3 numbers");
  }
  Eigen::Vector3d a(axis.at(0), axis.at(1), axis.at(2));
  // Scaled by a power of two before the norm, as a task file's free_axis is.
  const double scale = a.cwiseAbs().maxCoeff();
  if (!std::isfinite(scale) || !(scale > 0.0)) {
    throw InvalidArgument("region: the free axis is zero or not finite");
  }
  r.free_axis_W = Eigen::Vector3d(kinematics::powerOfTwoScaled(a)).normalized();
  // The continuous optimiser keeps the tool's y axis along the free axis (a vine cut's cane).
  if (r.nominal.linear().col(1).cross(r.free_axis_W).norm() > 1e-3) {  // as task files' check
    throw InvalidArgument(
        "region: the free axis is not the nominal pose's tool y axis (a region turns the tool "
        "about its own y axis)");
  }
  return r;
}

// X_DW: the scene frame seen from the robot's DH base, the robot placed by `base` (the pose of
// `base_frame` in the scene; None: at the scene's origin), as the CLI's --base and --base-frame.
kinematics::Pose sceneToBase(const py::handle& base, const std::string& base_frame) {
  const auto frame = tasks::parseBaseFrame(base_frame);
  if (!frame) {
    throw InvalidArgument("base_frame: '" + base_frame + "' is not one of dh, base_link");
  }
  const kinematics::Pose X_WB = base.is_none() ? kinematics::Pose::Identity() : pose(base, "base");
  return tasks::dhBaseInScene(X_WB, *frame).inverse();
}

// A task of one query built from its parts (the Python way to plan without a task file).
std::shared_ptr<LoadedTask> buildTask(
    const std::string& robot, const std::string& tool, const std::string& profile,
    const collision::Scene& scene, const py::handle& start, const py::sequence& goal_poses,
    const std::vector<int>& branches, const py::handle& region_of,
    const py::handle& region_samples_arg, const py::handle& seed_arg,
    const std::vector<std::pair<std::string, std::string>>& allowed_contacts,
    const py::handle& base, const std::string& base_frame) {
  const std::uint64_t seed = seedArg(seed_arg);
  const long long region_samples =
      integerArg(region_samples_arg, "region_samples", std::numeric_limits<long long>::min(),
                 std::numeric_limits<long long>::max());
  const kinematics::Pose X_DW = sceneToBase(base, base_frame);
  if (!branches.empty() && branches.size() != goal_poses.size()) {
    throw InvalidArgument("branches: " + std::to_string(branches.size()) + " for " +
                          std::to_string(goal_poses.size()) + " goal poses");
  }
  std::vector<goalsets::GoalPose> goals;
  for (std::size_t i = 0; i < goal_poses.size(); ++i) {
    goalsets::GoalPose g;
    g.X_WT = X_DW * pose(goal_poses[i], "goal pose " + std::to_string(i));
    g.branch = branches.empty() ? -1 : branches[i];
    goals.push_back(g);
  }
  std::optional<goalsets::GoalRegion> r;
  if (!region_of.is_none()) {
    r = region(region_of);
    r->nominal = X_DW * r->nominal;
    r->free_axis_W = X_DW.linear() * r->free_axis_W;
  }
  // Sampled as the vine's cuts are: angles over the whole turn, at least 0.02 rad apart, which
  // leaves room for about 300 (random draws find 150 at once).
  if (region_samples < 0 || region_samples > 150 || (region_samples > 0 && !r)) {
    throw InvalidArgument("region_samples: " + std::to_string(region_samples) +
                          (r ? " is not 0..150" : " without a region"));
  }
  if (r && region_samples > 0) {
    for (const Pose& X : r->sample(static_cast<int>(region_samples), seed, 0.02)) {
      goals.push_back({X, -1});
    }
  }
  for (const auto& [body, object] : allowed_contacts) {
    if (scene.find(object) < 0) {
      throw InvalidArgument("allowed_contacts: no scene object '" + object + "'");
    }
  }
  auto t = std::make_shared<LoadedTask>();
  t->task = tasks::singleQueryTask(robot, tool, profile, tasks::sceneInFrame(scene, X_DW),
                                   configuration(start, "start"), std::move(goals));
  tasks::Query& q = t->task.queries.front();
  if (r) {
    q.has_region = true;
    q.region.nominal = r->nominal;
    q.region.free_axis_W = r->free_axis_W;
  }
  q.allowed_contacts = allowed_contacts;
  if (const std::string why = tasks::regionProblem(q); !why.empty()) {
    throw InvalidArgument("goal_poses: " + why);
  }
  t->context = tasks::loadContext(t->task);
  return t;
}

// A task of one query from a MoveIt MotionPlanRequest, as `plan --request` builds it: the scene
// seen from the robot's DH base, placed by `base` (the pose of `base_frame` in the scene).
std::shared_ptr<LoadedTask> requestTask(const std::string& robot, const std::string& tool,
                                        const std::string& profile, const collision::Scene& scene,
                                        const std::string& request, const py::handle& base,
                                        const std::string& base_frame) {
  const kinematics::Pose X_DW = sceneToBase(base, base_frame);
  const tasks::Query q =
      tasks::requestQuery(tasks::readMotionPlanRequest(request), kinematics::urModel(robot),
                          collision::tool(tool), X_DW);
  auto t = std::make_shared<LoadedTask>();
  t->task = tasks::singleQueryTask(robot, tool, profile, tasks::sceneInFrame(scene, X_DW), q.start,
                                   q.goal_poses);
  t->context = tasks::loadContext(t->task);
  return t;
}

// A run's budget from time= and iterations=: one of them, by the Budget's one rule.
planners::Budget budgetOf(const py::handle& time, const py::handle& iterations) {
  if (!time.is_none() && !iterations.is_none()) {
    throw InvalidArgument("time and iterations: give one budget, not both");
  }
  if (!iterations.is_none()) {
    return planners::Budget::ofIterations(static_cast<std::uint64_t>(
        integerArg(iterations, "iterations", 1, std::numeric_limits<long long>::max())));
  }
  if (time.is_none()) throw InvalidArgument("give a budget: time=SECONDS or iterations=N");
  const double seconds = numberArg(time, "time");
  if (const std::string why = planners::Budget::secondsProblem(seconds); !why.empty()) {
    throw InvalidArgument("time: " + shown(time) + " " + why);
  }
  return planners::Budget::ofSeconds(seconds);
}

// The query prepared as `multigoal plan` prepares it: the same goals for the same choice.
planners::PreparedQuery prepared(const LoadedTask& t, const py::handle& query,
                                 const py::handle& goals_arg, const py::handle& select_arg,
                                 const py::handle& seed_arg, const py::handle& collision_free,
                                 const py::handle& checker_arg) {
  const long k = queryArg(query);
  t.query(k);
  const std::string goals = goalsArg(goals_arg);
  const auto count = goalsets::GoalCount::parse(goals);
  if (!count) throw InvalidArgument("goals: '" + goals + "' is not a number >= 1 or 'all'");
  const std::string select = textArg(select_arg, "select");
  const auto selection = goalsets::parseSelection(select);
  if (!selection || *selection == goalsets::Selection::kAll) {
    throw InvalidArgument("select: '" + select + "' is not one of closest, random");
  }
  if (!py::isinstance<py::bool_>(collision_free)) {
    throw InvalidArgument("collision_free: " + shown(collision_free) + " is not True or False");
  }
  const std::string checker = textArg(checker_arg, "checker");
  const auto parsed = collision::parseChecker(checker);
  if (!parsed) throw InvalidArgument("checker: '" + checker + "' is not one of spheres, fcl");
  planners::GoalChoice choice;
  choice.select = *selection;
  choice.count = *count;
  choice.seed = seedArg(seed_arg);
  choice.collision_free = collision_free.cast<bool>();
  return planners::prepareQuery(t.task, t.context, static_cast<std::size_t>(k), choice, *parsed);
}

py::dict plan(const LoadedTask& t, const py::handle& query, const py::handle& planner_arg,
              const py::handle& goals_arg, const py::handle& select_arg, const py::handle& time,
              const py::handle& iterations, const py::handle& seed_arg,
              const py::handle& collision_free, const py::handle& checker) {
  const std::string planner = textArg(planner_arg, "planner");
  const auto id = planners::plannerId(planner);
  const planners::Budget budget = budgetOf(time, iterations);
  const planners::PreparedQuery q =
      prepared(t, query, goals_arg, select_arg, seed_arg, collision_free, checker);
  if (!q.start_problem.empty()) {
    throw InvalidArgument("query " + std::to_string(q.index) + ": " + q.start_problem);
  }
  if (q.goals.empty()) {
    throw InvalidArgument("query " + std::to_string(q.index) +
                          ": no goal configuration to plan to (collision_free=False takes all)");
  }
  planners::PlanResult r;
  {
    // Planning holds no Python object, so other Python threads run meanwhile; but Debian's
    // sequential MUMPS (Ipopt's) keeps global state, so the optimiser and the hybrid, which may
    // run Ipopt, run one at a time in the process.
    py::gil_scoped_release release;
    static std::mutex solver;
    std::unique_lock<std::mutex> one_at_a_time(solver, std::defer_lock);
    if (id.family != planners::Family::kSampling) one_at_a_time.lock();
    r = planners::plan(q, id, budget);
  }
  const bool solved = r.solved();
  py::dict d;
  d["solved"] = solved;
  d["reason"] = r.reason;
  d["planner"] = r.planner;
  d["path"] = solved ? py::object(pathArray(r.path)) : py::object(py::none());
  d["path_length"] = solved ? py::object(py::float_(r.length)) : py::object(py::none());
  d["length"] = d["path_length"];  // the name before 2026-12-24; kept for one release
  d["goal"] = solved ? py::object(goalDict(r.goal, r.goal_index)) : py::object(py::none());
  d["goals"] = q.goals.size();
  d["seed"] = q.seed;
  d["planning_time"] = r.planning_time;
  d["time_to_first_solution"] = r.time_to_first_solution >= 0
                                    ? py::object(py::float_(r.time_to_first_solution))
                                    : py::object(py::none());
  d["iterations"] = r.iterations;
  py::list progress;
  for (const auto& p : r.progress) progress.append(py::make_tuple(p.time, p.cost, p.rank));
  d["progress"] = progress;
  return d;
}

}  // namespace
}  // namespace multigoal::python

PYBIND11_MODULE(multigoal, m) {
  using namespace multigoal;
  using namespace multigoal::python;
  m.doc() =
      "multigoal: motion planning for UR arms to a goal set (every IK solution and its "
      "equivalent configurations), with the sampling planners, the goal-set optimiser and the "
      "hybrid of the C++ library.";

  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);  // OMPL's progress chatter off, as the CLI's

  // Bad input, in the library's words, as ValueError; everything else is RuntimeError.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const DataError& e) {
      raise(PyExc_ValueError, e.what());
    } catch (const InvalidArgument& e) {
      raise(PyExc_ValueError, e.what());
    }
  });

  m.def(
      "ik",
      [](const std::string& robot, const py::handle& flange_pose, double q6_hint) {
        if (!(std::abs(q6_hint) <= 100.0)) {
          throw InvalidArgument("q6_hint: not a finite angle within 100 rad");
        }
        const auto model = kinematics::urModel(robot);
        const auto solutions =
            kinematics::inverseKinematics(model, pose(flange_pose, "pose"), q6_hint);
        py::list out;
        for (int i = 0; i < solutions.count; ++i) {
          out.append(py::make_tuple(Eigen::VectorXd(solutions.q[static_cast<std::size_t>(i)]),
                                    solutions.branch[static_cast<std::size_t>(i)]));
        }
        return out;
      },
      py::arg("robot"), py::arg("pose"), py::arg("q6_hint") = 0.0,
      "Every analytic IK solution of the flange pose (DH frame 6 in the DH base frame), as "
      "(q, branch) pairs; branch = 4 shoulder + 2 wrist + elbow. The pose is a 4x4 matrix or "
      "(position, quaternion w x y z).");

  m.def(
      "forward_kinematics",
      [](const std::string& robot, const py::handle& q) {
        const auto X =
            kinematics::forwardKinematics(kinematics::urModel(robot), configuration(q, "q"))[6];
        return Eigen::Matrix4d(X.matrix());
      },
      py::arg("robot"), py::arg("q"), "The flange pose at q, as a 4x4 matrix.");

  py::class_<collision::Scene>(m, "Scene",
                               "Scene objects for the collision world: from a YAML scene file "
                               "or added here (sizes in metres, poses as for ik).")
      .def(py::init([](const std::string& name) {
             collision::Scene s;
             s.name = name;
             return s;
           }),
           py::arg("name") = "python")
      .def_static("load", &collision::loadScene, py::arg("path"),
                  "A scene file: multigoal's YAML (objects: - {id, shape, size | radius, "
                  "length, position, orientation [w, x, y, z]}), a MoveIt planning scene in YAML "
                  "(world.collision_objects, as ros2 topic echo writes it) or MoveIt's .scene "
                  "text.")
      .def(
          "add_box",
          [](collision::Scene& s, const py::handle& id, const py::handle& size_arg,
             const py::handle& at) {
            const auto size =
                py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(size_arg);
            if (!size || size.ndim() != 1 || size.shape(0) != 3) {
              throw InvalidArgument("box '" + textArg(id, "id") + "': size " + shown(size_arg) +
                                    " is not 3 numbers");
            }
            addObject(s, "box", textArg(id, "id"), {size.at(0), size.at(1), size.at(2)}, "sizes",
                      collision::Shape::box(size.at(0), size.at(1), size.at(2)), at);
          },
          py::arg("id"), py::arg("size"), py::arg("pose"))
      .def(
          "add_sphere",
          [](collision::Scene& s, const py::handle& id, const py::handle& radius_arg,
             const py::handle& at) {
            const double radius = numberArg(radius_arg, "radius");
            addObject(s, "sphere", textArg(id, "id"), {radius}, "radius",
                      collision::Shape::sphere(radius), at);
          },
          py::arg("id"), py::arg("radius"), py::arg("pose"))
      .def(
          "add_cylinder",
          [](collision::Scene& s, const py::handle& id, const py::handle& radius_arg,
             const py::handle& length_arg, const py::handle& at) {
            const double radius = numberArg(radius_arg, "radius");
            const double length = numberArg(length_arg, "length");
            addObject(s, "cylinder", textArg(id, "id"), {radius, length}, "radius and length",
                      collision::Shape::cylinder(radius, length), at);
          },
          py::arg("id"), py::arg("radius"), py::arg("length"), py::arg("pose"),
          "A cylinder along its frame's z axis, centred on its origin.")
      .def(
          "add_capsule",
          [](collision::Scene& s, const py::handle& id, const py::handle& radius_arg,
             const py::handle& length_arg, const py::handle& at) {
            const double radius = numberArg(radius_arg, "radius");
            const double length = numberArg(length_arg, "length");
            addObject(s, "capsule", textArg(id, "id"), {radius, length}, "radius and length",
                      collision::Shape::capsule(radius, length), at);
          },
          py::arg("id"), py::arg("radius"), py::arg("length"), py::arg("pose"),
          "A capsule: a segment of `length` along its frame's z axis, centred on its origin, "
          "swept by a ball of `radius`.")
      .def_property_readonly("objects",
                             [](const collision::Scene& s) {
                               std::vector<std::string> ids;
                               for (const auto& o : s.objects) ids.push_back(o.id);
                               return ids;
                             })
      .def("__len__", [](const collision::Scene& s) { return s.objects.size(); });

  py::class_<LoadedTask, std::shared_ptr<LoadedTask>>(
      m, "Task", "A task: robot, tool, joint-limit profile, scenes and queries.")
      .def(py::init(&loadTask), py::arg("name_or_path"), "A task by name (cubicle, vine) or file.")
      .def_static("build", &buildTask, py::arg("robot"), py::arg("tool"), py::arg("profile"),
                  py::arg("scene"), py::arg("start"), py::arg("goal_poses"),
                  py::arg("branches") = std::vector<int>{}, py::arg("region") = py::none(),
                  py::arg("region_samples") = 0, py::arg("seed") = 1,
                  py::arg("allowed_contacts") = std::vector<std::pair<std::string, std::string>>{},
                  py::arg("base") = py::none(), py::arg("base_frame") = "dh",
                  "A task of one query (index 0) from its parts: robot, tool and profile by "
                  "name or file, a Scene, the start and the tool centre point's goal poses "
                  "(each a 4x4 matrix or (position, quaternion w x y z)), optionally the IK "
                  "branch each is to be reached with (-1: every branch). `region` = (nominal "
                  "pose, free axis) makes it a goal region (the pose turned about the axis, its "
                  "tool y axis, as a vine cut: the continuous optimiser ends anywhere on it), "
                  "`region_samples` "
                  "goal poses drawn from it with `seed` are added, and `allowed_contacts` "
                  "lists (robot or tool body, scene object) pairs that may touch (a cutter and "
                  "its cane). The scene, poses and region are in the scene's frame; `base` "
                  "places the robot in it as from_request's does (default: the robot's DH base "
                  "at the scene's origin, as the project's own scenes are).")
      .def(
          "region",
          [](const LoadedTask& t, const py::handle& query) -> py::object {
            const auto& q = t.query(queryArg(query));
            if (!q.has_region) return py::none();
            return py::make_tuple(Eigen::Matrix4d(q.region.nominal.matrix()),
                                  Eigen::Vector3d(q.region.free_axis_W));
          },
          py::arg("query"), "The query's goal region as (nominal pose 4x4, free axis), or None.")
      .def_static("from_request", &requestTask, py::arg("robot"), py::arg("tool"),
                  py::arg("profile"), py::arg("scene"), py::arg("request"),
                  py::arg("base") = py::none(), py::arg("base_frame") = "base_link",
                  "A task of one query from a MoveIt MotionPlanRequest YAML file (as `plan "
                  "--request`): its start, and each goal as a pose goal (a joint goal becomes "
                  "its tool pose, so the query gets that pose's whole goal set), in the Scene. "
                  "`base` places the robot in the scene (a 4x4 matrix or (position, quaternion "
                  "w x y z)) by its `base_frame`: base_link (the URDF's, MoveIt's planning frame: "
                  "the default, as for every MoveIt input) or dh (the DH and controller frame, "
                  "base_link turned by pi about z).")
      .def_property_readonly("name", [](const LoadedTask& t) { return t.task.name; })
      .def_property_readonly("robot", [](const LoadedTask& t) { return t.task.robot; })
      .def("__len__", [](const LoadedTask& t) { return t.task.queries.size(); })
      .def(
          "start",
          [](const LoadedTask& t, const py::handle& query) {
            return Eigen::VectorXd(t.query(queryArg(query)).start);
          },
          py::arg("query"))
      .def(
          "goal_set",
          [](const LoadedTask& t, const py::handle& query, const py::handle& goals,
             const py::handle& select, const py::handle& seed, const py::handle& collision_free,
             const py::handle& checker) {
            py::list out;
            const auto set = prepared(t, query, goals, select, seed, collision_free, checker).goals;
            for (std::size_t i = 0; i < set.size(); ++i) {
              out.append(goalDict(set[i], static_cast<int>(i)));
            }
            return out;
          },
          py::arg("query"), py::arg("goals") = "all", py::arg("select") = "closest",
          py::arg("seed") = 1, py::arg("collision_free") = true, py::arg("checker") = "spheres",
          "The goal configurations plan() hands the planner for the same arguments: N (or "
          "'all') of the query's (collision_free: only those valid by the checker) closest to "
          "the start or at random with the run's seed, each a dict of q, pose, ik_index, "
          "equivalent_index and rank.")
      .def(
          "check",
          [](const LoadedTask& t, const py::handle& query, const py::handle& q) {
            const long k = queryArg(query);
            t.query(k);
            const auto world =
                tasks::collisionWorld(t.task, t.context, static_cast<std::size_t>(k));
            const auto report = world.check(configuration(q, "q"));
            py::list contacts;
            for (const auto& c : report.contacts) contacts.append(py::make_tuple(c.body, c.other));
            return py::make_tuple(report.valid, report.describe(), contacts);
          },
          py::arg("query"), py::arg("q"),
          "(valid, 'valid' or why not, [(body, other), ...]) for q in the query's scene.");

  m.def("plan", &plan, py::arg("task"), py::arg("query"),
        py::arg("planner") = planners::kDefaultPlanner, py::arg("goals") = "32",
        py::arg("select") = "closest", py::arg("time") = py::none(),
        py::arg("iterations") = py::none(), py::arg("seed") = 1, py::arg("collision_free") = true,
        py::arg("checker") = "spheres",
        "Plans a query of the task to its goal set with any planner of the registry "
        "(multigoal.planners()), within time=SECONDS (at most 1e6) or iterations=N (runs that "
        "repeat bit for bit for a seed with RRTConnect*+S, the optimiser and the hybrid; OMPL's "
        "BIT* family seeds itself from the clock). "
        "The query is prepared as `multigoal plan` prepares it (goals chosen from the "
        "collision-free ones by the checker, the run's seed mixed from seed and query), so the "
        "same arguments give the CLI's path. Returns a dict: solved, reason, planner, path "
        "(N x 6 array), path_length (rad; alias length), goal (index, q, pose, ik_index, "
        "equivalent_index, rank), goals, seed (the run's), planning_time, "
        "time_to_first_solution, iterations, progress [(time, length, rank)].");

  m.def(
      "optimise",
      [](const LoadedTask& t, const py::handle& query, const py::handle& mode_arg,
         const py::handle& backend_arg, const py::handle& goals, const py::handle& select,
         const py::handle& time, const py::handle& iterations, const py::handle& seed,
         const py::handle& collision_free, const py::handle& checker) {
        // The optimiser's registry name, as the registry spells it.
        const std::string mode_text = textArg(mode_arg, "mode");
        const std::string b = textArg(backend_arg, "backend");
        const auto mode = optimisation::parseGoalMode(mode_text);
        if (!mode) {
          throw InvalidArgument("mode: '" + mode_text + "' is not one of discrete, continuous");
        }
        const auto backend = optimisation::parseBackend(b);
        if (!backend) {
          throw InvalidArgument("backend: '" + b +
                                "' is not one of ipopt, nlopt, nlopt-auglag, ceres");
        }
        return plan(t, query, py::str(planners::optimiserName(*mode, *backend)), goals, select,
                    time, iterations, seed, collision_free, checker);
      },
      py::arg("task"), py::arg("query"), py::arg("mode") = "discrete", py::arg("backend") = "ipopt",
      py::arg("goals") = "32", py::arg("select") = "closest", py::arg("time") = py::none(),
      py::arg("iterations") = py::none(), py::arg("seed") = 1, py::arg("collision_free") = true,
      py::arg("checker") = "spheres",
      "The goal-set optimiser (mode discrete or continuous; backend ipopt, nlopt, nlopt-auglag "
      "or ceres) through plan(): the same result dict.");

  m.def(
      "view",
      [](const LoadedTask& t, const py::handle& query, const py::handle& paths_arg,
         const py::handle& out_arg, const py::handle& labels_arg) {
        const long k = queryArg(query);
        t.query(k);
        const std::string out = textArg(out_arg, "out");
        if (!py::isinstance<py::list>(paths_arg)) {
          throw InvalidArgument("paths: " + shown(paths_arg) + " is not a list of N x 6 arrays");
        }
        const auto paths = py::reinterpret_borrow<py::list>(paths_arg);
        std::optional<std::vector<std::string>> labels;
        if (!labels_arg.is_none()) {
          if (!py::isinstance<py::list>(labels_arg) && !py::isinstance<py::tuple>(labels_arg)) {
            throw InvalidArgument("labels: " + shown(labels_arg) + " is not a list of strings");
          }
          labels.emplace();
          for (const auto& l : py::reinterpret_borrow<py::sequence>(labels_arg)) {
            labels->push_back(textArg(l, "labels"));
          }
        }
        if (labels && labels->size() != paths.size()) {
          throw InvalidArgument("labels: " + std::to_string(labels->size()) + " labels for " +
                                std::to_string(paths.size()) + " paths");
        }
        std::vector<view::ViewPath> drawn;
        for (std::size_t i = 0; i < paths.size(); ++i) {
          view::ViewPath v;
          v.label = labels ? (*labels)[i] : "path " + std::to_string(i + 1);
          for (const auto& q : pathFrom(paths[i])) v.waypoints.emplace_back(q);
          drawn.push_back(std::move(v));
        }
        std::vector<std::string> warnings;
        view::writeViewPage(out, view::viewData(t.task, t.context, static_cast<std::size_t>(k),
                                                drawn, {}, &warnings));
        return warnings;
      },
      py::arg("task"), py::arg("query"), py::arg("paths"), py::arg("out"),
      py::arg("labels") = py::none(),
      "Writes the 3D page of the query (as `multigoal view`): its scene, the arm, its goal set "
      "and the paths (each an N x 6 array), animated. Returns the warnings (a path that does "
      "not start at the query's start), also shown on the page.");

  m.def(
      "planners", [] { return planners::plannerNames(); },
      "Every planner name, of the three families.");
  m.def(
      "planner_table", [] { return planners::plannerTable(); },
      "Every planner as (name, what it is), the registry's order.");

  m.def(
      "time_parameterise",
      [](const py::handle& path, const py::handle& robot_arg, const py::handle& deviation_arg,
         const py::handle& rate_arg, const std::shared_ptr<LoadedTask>& task,
         const py::handle& query_arg) {
        const std::string robot = textArg(robot_arg, "robot");
        const double deviation = numberArg(deviation_arg, "deviation");
        const double rate = numberArg(rate_arg, "rate");
        const long query = queryArg(query_arg);
        const Path p = pathFrom(path);
        const auto model = task ? task->context.model : kinematics::urModel(robot);
        trajectory::Waypoints w;
        for (const auto& q : p) {
          if (w.empty() || (q - w.back()).norm() > 0.0) w.push_back(q);
        }
        trajectory::TimeOptimalOptions options;
        options.max_deviation = deviation;
        std::optional<trajectory::TimeOptimalTrajectory> traj;
        if (task) {
          task->query(query);  // in range
          const collision::PathReferee referee(
              tasks::collisionWorld(task->task, task->context, static_cast<std::size_t>(query)));
          collision::CheckedTrajectory checked = collision::checkedTimeOptimal(
              referee, w, model.max_velocity, model.max_acceleration, options);
          if (!checked.trajectory) {
            throw InvalidArgument("path: in collision in query " + std::to_string(query) + " of " +
                                  task->task.name + ": " + checked.problem);
          }
          traj = std::move(checked.trajectory);
        } else {
          traj.emplace(w, model.max_velocity, model.max_acceleration, options);
        }
        const auto samples = traj->sampleAtRate(rate);
        py::array_t<double> t(static_cast<py::ssize_t>(samples.size()));
        py::array_t<double> q(
            {static_cast<py::ssize_t>(samples.size()), static_cast<py::ssize_t>(6)});
        auto tw = t.mutable_unchecked<1>();
        auto qw = q.mutable_unchecked<2>();
        for (std::size_t i = 0; i < samples.size(); ++i) {
          tw(static_cast<py::ssize_t>(i)) = samples[i].t;
          for (int j = 0; j < 6; ++j) qw(static_cast<py::ssize_t>(i), j) = samples[i].q[j];
        }
        return py::make_tuple(traj->duration(), t, q);
      },
      py::arg("path"), py::arg("robot") = "ur5", py::arg("deviation") = 0.1,
      py::arg("rate") = 100.0, py::arg("task") = nullptr, py::arg("query") = 0,
      "The time-optimal trajectory along the path (Kunz and Stilman) under the robot's joint "
      "limits: (duration s, sample times, N x 6 positions at `rate` Hz). With `task` (and "
      "`query`), the task's robot, and the motion checked in that query's world by the exact "
      "referee: a blend that touches is shrunk until clear; a path in collision is a "
      "ValueError. Without a task the motion is not checked.");
}
