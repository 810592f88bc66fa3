#include "loaded_task.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

#include "multigoal/collision/collision_world.h"
#include "multigoal/collision/robot_geometry.h"
#include "multigoal/collision/scene.h"
#include "multigoal/core/errors.h"
#include "multigoal/goalsets/goal_region.h"
#include "multigoal/goalsets/goal_set.h"
#include "multigoal/kinematics/pose.h"
#include "multigoal/kinematics/ur_model.h"
#include "multigoal/tasks/moveit_request.h"

namespace multigoal::python {

using kinematics::Pose;

namespace {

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

}  // namespace

const tasks::Query& LoadedTask::query(long k) const {
  if (k < 0 || static_cast<std::size_t>(k) >= task.queries.size()) {
    throw InvalidArgument("query " + std::to_string(k) + ": the task has " +
                          std::to_string(task.queries.size()) + " queries (0.." +
                          std::to_string(static_cast<long>(task.queries.size()) - 1) + ")");
  }
  return task.queries[static_cast<std::size_t>(k)];
}

std::shared_ptr<LoadedTask> loadTask(const std::string& name_or_path) {
  auto t = std::make_shared<LoadedTask>();
  t->task = tasks::task(name_or_path);
  t->context = tasks::loadContext(t->task);
  return t;
}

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

std::shared_ptr<LoadedTask> requestTask(const std::string& robot, const std::string& tool,
                                        const std::string& profile, const py::handle& scene_arg,
                                        const std::string& request, const py::handle& base,
                                        const std::string& base_frame) {
  const kinematics::Pose X_DW = sceneToBase(base, base_frame);
  // A scene file (its robot_state the start where the request gives none), or a Scene.
  std::string scene_file;
  collision::Scene scene;
  if (py::isinstance<py::str>(scene_arg)) {
    scene_file = scene_arg.cast<std::string>();
    scene = collision::loadScene(scene_file);
  } else if (py::isinstance<collision::Scene>(scene_arg)) {
    scene = scene_arg.cast<collision::Scene>();
  } else {
    throw InvalidArgument("scene: " + shown(scene_arg) + " is neither a Scene nor a file name");
  }
  const tasks::Query q =
      tasks::requestQuery(tasks::readMotionPlanRequest(request, scene_file),
                          kinematics::urModel(robot), collision::tool(tool), X_DW);
  auto t = std::make_shared<LoadedTask>();
  t->task = tasks::singleQueryTask(robot, tool, profile, tasks::sceneInFrame(scene, X_DW), q.start,
                                   q.goal_poses);
  t->context = tasks::loadContext(t->task);
  return t;
}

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

}  // namespace multigoal::python
