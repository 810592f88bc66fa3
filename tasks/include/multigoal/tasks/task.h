#pragma once
/// \file
/// \brief A task: the robot, its tool, the joint-limit profile, one or more scenes and the
/// queries (a start configuration and a task goal each). Goal configurations are computed
/// from the task goal with the analytic IK, never stored.

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "multigoal/collision/collision_world.h"
#include "multigoal/goalsets/goal_set.h"

namespace multigoal::tasks {

using kinematics::Configuration;
using kinematics::Pose;

/// \brief A goal region kept with a query for reference (the vine cut: TCP at the cut point,
/// free rotation about the cane); the query's goal poses were sampled from it.
struct RegionDescription {
  Pose nominal = Pose::Identity();
  Eigen::Vector3d free_axis_W = Eigen::Vector3d::UnitZ();
};

struct Query {
  std::string id;
  int scene = 0;  ///< Index into Task::scenes.
  Configuration start = Configuration::Zero();
  /// \brief Task poses of the tool centre point, each with the IK branch to use or -1 for all.
  std::vector<goalsets::GoalPose> goal_poses;
  bool has_region = false;
  RegionDescription region;
  /// \brief Robot body / scene object pairs that may touch in this query (cutter and cane).
  std::vector<std::pair<std::string, std::string>> allowed_contacts;
};

struct Task {
  std::string name;
  std::string robot;      ///< Robot name or file (data/robots).
  std::string tool;       ///< Tool name or file (data/tools).
  std::string profile;    ///< Joint-limit profile name or file (data/profiles).
  std::string generator;  ///< How the file was made: "cubicle seed 1", "vine seed 1".
  std::vector<collision::Scene> scenes;
  std::vector<Query> queries;
  std::string source;  ///< The file it was loaded from (for messages); empty when generated.
};

/// \brief The parts of a task that its file names, loaded once.
struct TaskContext {
  kinematics::UrModel model;
  collision::RobotGeometry geometry;  ///< Robot bodies with the tool's.
  collision::Tool tool;
  goalsets::JointLimits limits;  ///< The profile within the robot's hardware limits.
};

/// \brief Loads a task file. Throws DataError with file, line and what is wrong (also for a
/// query whose scene index is out of range or whose start has a wrong number of joints).
Task loadTask(const std::string& path);

/// \brief "cubicle" or "vine" (data/tasks/NAME.yaml), or a path.
Task task(const std::string& name_or_path);

TaskContext loadContext(const Task& task);

/// \brief A task of one query (index 0, id "0") from its parts, for planning without a task
/// file: a robot, tool and joint-limit profile by name or file (loadContext reads them), one
/// scene, the start and the tool centre point's goal poses, each with its IK branch (-1:
/// every branch). Throws InvalidArgument when there is no goal pose, a branch is not -1..7 or
/// the start is not finite.
Task singleQueryTask(const std::string& robot, const std::string& tool, const std::string& profile,
                     collision::Scene scene, const Configuration& start,
                     std::vector<goalsets::GoalPose> goal_poses);

/// \brief "" when no goal pose repeats an earlier one (the same pose, to the bit, and the same
/// branch); else "goal pose J repeats goal pose I": each would be expanded into the same goal
/// configurations again (1,536 from one pose given three times).
std::string repeatedGoalPose(const std::vector<goalsets::GoalPose>& poses);

/// \brief The tolerance of a goal pose on its query's region (m for the origin, and for the
/// rotation's drift off the free axis): the quantised files hold 1e-9.
inline constexpr double kOnRegionTolerance = 1e-6;

/// \brief "" when every goal pose of `query` lies on its goal region (or it has none); else
/// "goal pose I is not on the goal region (...)": a pose beside the region would be a goal the
/// continuous optimiser ends at instead of the region. (A region whose poses are all out of
/// reach is then an unreachable goal: goalSet() says so.)
std::string regionProblem(const Query& query);

/// \brief Throws DataError "FILE: query 'ID': start configuration ..." for the first query whose
/// start is outside the limits or in collision (naming the bodies in contact).
void validateStarts(const Task& task, const TaskContext& context);

/// \brief A collision world for query `k`: its scene and allowed contacts. Throws DataError
/// "FILE: query 'ID': the robot's base touches the scene ..." when the base touches an object it
/// is not allowed to (CollisionWorld::staticContacts: no configuration could be valid).
collision::CollisionWorld collisionWorld(const Task& task, const TaskContext& context,
                                         std::size_t k);

/// \brief The query's goal set: ComputeGoalConfigurations over its goal poses.
goalsets::GoalSet goalSet(const Task& task, const TaskContext& context, std::size_t k);

/// \brief Writes a task file (atomically: temporary file, then rename). Numbers are written in
/// the shortest form that reads back to the same double, so load(write(t)) == t.
void writeTask(const Task& task, const std::string& path);

/// \brief The task as YAML text, exactly as writeTask writes it.
std::string formatTask(const Task& task);

/// \brief Rounds to 1e-9 (positions in metres, angles in radians): generators store numbers
/// this way so that they read back exactly and print compactly.
double quantise(double value);
Configuration quantise(const Configuration& q);
/// \brief A pose as the loader rebuilds it from quantised position and quaternion.
Pose quantise(const Pose& pose);

/// \brief Whether a query's goal set can be reached from its start, given the query's world
/// (its scene and allowed contacts), start and goal set; and what the check is, in words, for
/// the task's `generator` line.
struct ReachabilityCheck {
  std::function<bool(const collision::CollisionWorld&, const Configuration&,
                     const goalsets::GoalSet&)>
      reachable;
  std::string description;
};

/// \brief The generators of the paper's two tasks; the same seed gives the same file. The vine
/// generator keeps a cut only when `check` (if given) says its goal set is reachable from its
/// start: a cut whose goals sit in a pocket of the canes that the arm cannot enter is no
/// planning benchmark.
/// Where a cubicle query's start lies: at an IK solution of its start cubicle with the joints in
/// [-pi, pi) (the task `cubicle`), or at any of its goal configurations, every IK solution and
/// every equivalent within the profile (`cubicle-wide`: the joints anywhere in their range, as
/// a robot that has worked a while has them). The same seed draws the same cubicles either way.
enum class CubicleStarts { kPrincipal, kWholeRange };
Task generateCubicleTask(std::uint64_t seed, int queries = 100,
                         CubicleStarts starts = CubicleStarts::kPrincipal);
Task generateVineTask(std::uint64_t seed, int cuts = 303, const ReachabilityCheck& check = {});

}  // namespace multigoal::tasks
