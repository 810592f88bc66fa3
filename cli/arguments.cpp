#include "arguments.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <tuple>

#include "multigoal/collision/checked_trajectory.h"
#include "multigoal/collision/path_referee.h"
#include "multigoal/collision/robot_geometry.h"
#include "multigoal/collision/scene.h"
#include "multigoal/core/atomic_file.h"
#include "multigoal/core/errors.h"
#include "multigoal/core/number_parsing.h"
#include "multigoal/kinematics/pose.h"
#include "multigoal/kinematics/ur_model.h"
#include "multigoal/planners/plan.h"
#include "multigoal/tasks/moveit_request.h"
#include "multigoal/tasks/task_digest.h"
#include "multigoal/trajectory/joint_trajectory.h"
#include "multigoal/trajectory/path_csv.h"

namespace multigoal::cli {

std::vector<double> parseNumbers(const std::vector<std::string>& words, std::size_t count,
                                 const std::string& option, const std::string& meaning) {
  if (words.size() != count) {
    throw UsageError(option + ": expected " + std::to_string(count) + " numbers (" + meaning +
                     "), got " + std::to_string(words.size()));
  }
  std::vector<double> values;
  values.reserve(count);
  for (std::size_t i = 0; i < words.size(); ++i) {
    const auto v = parseDouble(words[i]);
    const std::string which = "value " + std::to_string(i + 1) + " '" + words[i] + "'";
    if (!v) throw UsageError(option + ": " + which + " is not a number");
    if (std::isnan(*v)) throw UsageError(option + ": " + which + " is NaN");
    if (!std::isfinite(*v)) throw UsageError(option + ": " + which + " is infinite");
    values.push_back(*v);
  }
  return values;
}

kinematics::Pose parsePose(const std::vector<std::string>& words, const std::string& option) {
  auto v = parseNumbers(words, 7, option, "X Y Z QW QX QY QZ");
  for (std::size_t i = 0; i < 3; ++i) {
    if (!(std::abs(v[i]) <= 1000.0)) {
      throw UsageError(option + ": value " + std::to_string(i + 1) + " '" + words[i] +
                       "' is beyond 1000 m");
    }
  }
  // Scaled before the norm, so that components near the largest double do not overflow it.
  const double scale = std::max({std::abs(v[3]), std::abs(v[4]), std::abs(v[5]), std::abs(v[6])});
  if (!(scale > 0.0)) throw UsageError(option + ": the quaternion QW QX QY QZ is zero");
  for (std::size_t i = 3; i < 7; ++i) v[i] /= scale;
  return kinematics::poseFromPositionQuaternion(v[0], v[1], v[2], v[3], v[4], v[5], v[6]);
}

void checkAngle(double value, const std::string& option) {
  if (!std::isfinite(value)) throw UsageError(option + ": not a finite angle");
  if (!(std::abs(value) <= 100.0)) throw UsageError(option + ": beyond 100 rad");
}

kinematics::Configuration parseConfiguration(const std::vector<std::string>& words,
                                             const std::string& option) {
  const auto v = parseNumbers(words, kinematics::kNumJoints, option, "Q1 Q2 Q3 Q4 Q5 Q6, radians");
  kinematics::Configuration q;
  for (int i = 0; i < kinematics::kNumJoints; ++i) {
    // Joints turn through a few turns at most: beyond 100 rad (16 turns) a value is a mistake
    // (1e300 gave infinite distances and arbitrary ranks).
    if (!(std::abs(v[static_cast<std::size_t>(i)]) <= 100.0)) {
      throw UsageError(option + ": value " + std::to_string(i + 1) + " '" +
                       words[static_cast<std::size_t>(i)] + "' is beyond 100 rad");
    }
    q[i] = v[static_cast<std::size_t>(i)];
  }
  return q;
}

void addBaseOptions(CLI::App& cmd, SingleQuery& single) {
  cmd.add_option("--base", single.base,
                 "The robot's base in the scene frame, X Y Z QW QX QY QZ (default: the scene "
                 "frame is the base)")
      ->expected(7);
  cmd.add_option("--base-frame", single.base_frame,
                 "Which base --base places: base_link (the URDF's, MoveIt's planning frame: the "
                 "default for MoveIt's inputs) | dh (the DH and controller frame, turned by pi "
                 "about z from base_link: the default for multigoal's own scenes)");
}

void addSingleQueryOptions(CLI::App& cmd, SingleQuery& single, bool query) {
  cmd.add_option("--robot", single.robot, "Without --task: robot name (ur5, ...) or file");
  cmd.add_option("--tool", single.tool,
                 "Without --task: tool name (gripper, cutter, flange: none) or file");
  cmd.add_option("--profile", single.profile,
                 "Without --task: joint-limit profile name or file (default full)");
  cmd.add_option("--scene", single.scene,
                 "Without --task: scene file (multigoal YAML, MoveIt planning-scene YAML or "
                 "MoveIt .scene)");
  addBaseOptions(cmd, single);
  cmd.add_option("--allow", single.allow,
                 "Without --task: BODY:OBJECT, a robot or tool body and a scene object that may "
                 "touch (the base standing on a table: base:table); repeatable");
  if (!query) return;
  cmd.add_option("--start", single.start, "Without --task: start configuration Q1 .. Q6 (rad)")
      ->expected(6);
  cmd.add_option("--goal-pose", single.goal_pose,
                 "Without --task: a goal pose of the tool centre point in the scene frame, X Y "
                 "Z QW QX QY QZ (repeatable)")
      ->expected(7);
  cmd.add_option("--request", single.request,
                 "Without --task, instead of --start and --goal-pose: a MoveIt MotionPlanRequest "
                 "YAML (a joint goal becomes its pose's whole goal set)");
}

bool moveItInput(const SingleQuery& single) {
  return !single.request.empty() ||
         (!single.scene.empty() && collision::isMoveItScene(single.scene));
}

kinematics::Pose sceneToBase(const SingleQuery& single, bool moveit) {
  const std::string given =
      single.base_frame.empty() ? (moveit ? "base_link" : "dh") : single.base_frame;
  const auto frame = tasks::parseBaseFrame(given);
  if (!frame) {
    throw UsageError("--base-frame: '" + single.base_frame + "' is not one of dh, base_link");
  }
  const kinematics::Pose X_WB =
      single.base.empty() ? kinematics::Pose::Identity() : parsePose(single.base, "--base");
  return tasks::dhBaseInScene(X_WB, *frame).inverse();
}

namespace {

// --robot, --tool and --scene, each needed without --task.
void requireSceneParts(const SingleQuery& single) {
  for (const auto& [value, option] :
       {std::pair{&single.robot, "--robot"}, std::pair{&single.tool, "--tool"},
        std::pair{&single.scene, "--scene"}}) {
    if (value->empty()) throw UsageError(std::string(option) + ": needed without --task");
  }
}

}  // namespace

std::vector<std::pair<std::string, std::string>> allowedContacts(const SingleQuery& single,
                                                                 const collision::Scene& scene) {
  std::vector<std::pair<std::string, std::string>> pairs;
  for (const std::string& text : single.allow) {
    const auto colon = text.find(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 == text.size()) {
      throw UsageError("--allow: '" + messageText(text) + "' is not BODY:OBJECT");
    }
    const std::string object = text.substr(colon + 1);
    if (scene.find(object) < 0) {
      throw UsageError("--allow: '" + messageText(text) + "': the scene has no object '" +
                       messageText(object) + "'");
    }
    pairs.emplace_back(text.substr(0, colon), object);
  }
  return pairs;
}

tasks::Task taskOfScene(const SingleQuery& single, const kinematics::Configuration& q) {
  requireSceneParts(single);
  // The task's one query is the configuration itself, with the identity goal pose that
  // singleQueryTask needs and `check` never reads.
  goalsets::GoalPose unused;
  unused.X_WT = kinematics::Pose::Identity();
  tasks::Task t = tasks::singleQueryTask(
      single.robot, single.tool, single.profile.empty() ? "full" : single.profile,
      tasks::sceneInFrame(collision::loadScene(single.scene),
                          sceneToBase(single, moveItInput(single))),
      q, {unused});
  t.queries.front().allowed_contacts = allowedContacts(single, t.scenes.front());
  return t;
}

tasks::Task taskOrQuery(const std::string& task, const SingleQuery& single,
                        std::optional<tasks::PlanRequest>* request) {
  if (!task.empty()) {
    if (single.given()) {
      throw UsageError(
          "--task and "
          "--robot/--tool/--profile/--scene/--start/--goal-pose/--request/--base/--allow: give "
          "a task, or a scene with a start and goal poses (or a request), not both");
    }
    return tasks::task(task);
  }
  if (!single.given()) {
    throw UsageError(
        "--task: give a task, or --robot, --tool, --scene, --start and --goal-pose (or "
        "--request)");
  }
  requireSceneParts(single);
  const kinematics::Pose X_DW = sceneToBase(single, moveItInput(single));
  kinematics::Configuration start;
  std::vector<goalsets::GoalPose> goals;
  std::string prefix;  // of the request's joint names, which its link names carry too
  if (!single.request.empty()) {
    if (!single.start.empty() || !single.goal_pose.empty()) {
      throw UsageError("--request and --start/--goal-pose: the request holds both; give one");
    }
    const tasks::PlanRequest read = tasks::readMotionPlanRequest(single.request, single.scene);
    prefix = read.joint_prefix;
    const tasks::Query q = tasks::requestQuery(read, kinematics::urModel(single.robot),
                                               collision::tool(single.tool), X_DW);
    if (request) *request = read;
    start = q.start;
    goals = q.goal_poses;
  } else {
    if (single.start.empty()) throw UsageError("--start: needed without --task or --request");
    if (single.goal_pose.empty()) {
      throw UsageError("--goal-pose: needed without --task or --request");
    }
    start = parseConfiguration(single.start, "--start");
    for (std::size_t i = 0; i < single.goal_pose.size(); ++i) {
      goalsets::GoalPose g;
      g.X_WT = X_DW * parsePose(single.goal_pose[i], "--goal-pose " + std::to_string(i + 1));
      goals.push_back(g);
    }
  }
  tasks::Task t = tasks::singleQueryTask(
      single.robot, single.tool, single.profile.empty() ? "full" : single.profile,
      tasks::sceneInFrame(collision::loadScene(single.scene), X_DW), start, std::move(goals));
  auto& allowed = t.queries.front().allowed_contacts;
  allowed = allowedContacts(single, t.scenes.front());
  // A MoveIt scene's own matrix allows what it names, as `import` takes it.
  const collision::AllowedCollisionMatrix matrix =
      collision::loadAllowedCollisionMatrix(single.scene);
  if (!matrix.empty()) {
    const auto from_matrix =
        tasks::matrixContacts(matrix, collision::robotGeometry(kinematics::urModel(t.robot).name),
                              collision::tool(t.tool), t.scenes.front(), prefix);
    for (const auto& pair : from_matrix.contacts) {
      if (std::find(allowed.begin(), allowed.end(), pair) == allowed.end()) allowed.push_back(pair);
    }
  }
  return t;
}

void invalidStart(const SingleQuery& single, const std::string& query, const std::string& why) {
  if (!single.request.empty()) throw DataError(single.request + ": start_state: " + why);
  throw UsageError("query " + query + ": " + why);
}

std::size_t parseQueryIndex(const std::string& text, std::size_t count, const std::string& option) {
  const auto k = parseInteger(text);
  if (!k || *k < 0 || static_cast<std::size_t>(*k) >= count) {
    throw UsageError(option + ": '" + text + "' is not a query index in 0.." +
                     std::to_string(count - 1));
  }
  return static_cast<std::size_t>(*k);
}

goalsets::GoalCount parseGoalCount(const std::string& text, const std::string& option) {
  const auto n = goalsets::GoalCount::parse(text);
  if (!n) throw UsageError(option + ": '" + text + "' is not an integer >= 1 or 'all'");
  return *n;
}

std::uint64_t parseSeed(const std::string& text, const std::string& option) {
  const auto seed = parseInteger(text);
  if (!seed || *seed < 0) throw UsageError(option + ": '" + text + "' is not an integer >= 0");
  return static_cast<std::uint64_t>(*seed);
}

std::string jsonNumber(double value) { return std::isfinite(value) ? formatDouble(value) : "null"; }

nlohmann::json goalJson(const goalsets::GoalConfiguration& goal) {
  return {{"ik_index", goal.ik_index},
          {"equivalent_index", goal.equivalent_index},
          {"pose_index", goal.pose_index},
          {"rank", goal.rank}};
}

nlohmann::json runSummary(const tasks::Task& task, const tasks::TaskContext& context,
                          std::size_t query, const planners::PlanResult& result, std::size_t goals,
                          const std::string& select, std::uint64_t seed,
                          const planners::Budget& budget) {
  const bool solved = result.solved();
  nlohmann::json progress = nlohmann::json::array();
  for (const auto& p : result.progress) {
    progress.push_back({{"time", p.time}, {"cost", p.cost}, {"goal_rank", p.rank}});
  }
  const bool first = result.time_to_first_solution >= 0;
  nlohmann::json spent;
  if (budget.byIterations()) {
    spent = {{"iterations", budget.iterations()}};
  } else {
    spent = {{"seconds",
              budget.isUnbounded() ? nlohmann::json(nullptr) : nlohmann::json(budget.seconds())}};
  }
  return {
      {"status", solved ? "solved" : "no_path"},
      {"reason", result.reason},
      {"task", task.name},
      {"task_digest", tasks::taskDigest(task, context)},
      {"query", query},
      {"query_id", task.queries.at(query).id},
      {"planner", result.planner},
      {"goals", goals},
      {"select", select},
      {"seed", seed},
      {"path_length", solved ? nlohmann::json(result.length) : nullptr},
      {"planning_time", result.planning_time},
      {"time_to_first_solution", first ? nlohmann::json(result.time_to_first_solution) : nullptr},
      {"iterations", result.iterations},
      {"budget", spent},
      {"progress", progress},
      {"goal", solved ? goalJson(result.goal) : nullptr}};
}

void writeRunFiles(const std::string& dir, const trajectory::Waypoints* path,
                   const std::vector<trajectory::TrajectorySample>* trajectory,
                   const nlohmann::json& summary) {
  const std::filesystem::path path_file_name = std::filesystem::path(dir) / "path.csv";
  const std::filesystem::path trajectory_file_name = std::filesystem::path(dir) / "trajectory.yaml";
  std::optional<AtomicFile> path_file;
  std::optional<AtomicFile> trajectory_file;
  if (path) {
    path_file.emplace(path_file_name.string());
    trajectory::writePathCsv(*path, path_file->stream());
    path_file->finish();
  }
  if (trajectory) {
    trajectory_file.emplace(trajectory_file_name.string());
    const std::vector<std::string> names(kinematics::kUrJointNames.begin(),
                                         kinematics::kUrJointNames.end());
    trajectory::writeJointTrajectoryYaml(*trajectory, names, trajectory_file->stream());
    trajectory_file->finish();
  }
  AtomicFile summary_file((std::filesystem::path(dir) / "summary.json").string());
  // Text that is not UTF-8 (a task's name from its file) is written with U+FFFD, not refused.
  summary_file.stream() << summary.dump(2, ' ', false, nlohmann::json::error_handler_t::replace)
                        << '\n';
  summary_file.finish();
  // An earlier run's file that this run has none of goes, so that none stands beside it.
  for (const auto& [file, name] : {std::pair{&path_file, &path_file_name},
                                   std::pair{&trajectory_file, &trajectory_file_name}}) {
    if (*file) {
      (*file)->commit();
    } else if (std::filesystem::is_regular_file(std::filesystem::symlink_status(*name))) {
      std::filesystem::remove(*name);
    }
  }
  summary_file.commit();
}

collision::CollisionWorld::Checker parseChecker(const std::string& text,
                                                const std::string& option) {
  if (const auto checker = collision::parseChecker(text)) return *checker;
  throw UsageError(option + ": '" + text + "' is not one of spheres, fcl");
}

double parseSeconds(const std::string& text, const std::string& option) {
  const auto t = parseDouble(text);
  const std::string why =
      t ? planners::Budget::secondsProblem(*t) : "is not a positive number of seconds";
  if (!why.empty()) throw UsageError(option + ": '" + text + "' " + why);
  return *t;
}

void addRunOptions(CLI::App& cmd, RunOptions& run, const std::string& seed_help,
                   const std::string& checker_help) {
  cmd.add_option("--task", run.task,
                 "Task name (cubicle, vine) or file; or, instead, --robot, --tool, --scene, "
                 "--start and --goal-pose");
  addSingleQueryOptions(cmd, run.single);
  cmd.add_option("--query", run.query, "Query index")->capture_default_str();
  cmd.add_option("--goals", run.goals, "Number of goal configurations N, or 'all'")
      ->capture_default_str();
  cmd.add_option("--select", run.select, "closest | random")->capture_default_str();
  cmd.add_option("--seed", run.seed, seed_help)->capture_default_str();
  cmd.add_flag("--with-colliding-goals", run.colliding,
               "Choose goals from every goal configuration, not only the collision-free ones");
  cmd.add_option("--checker", run.checker, checker_help)->capture_default_str();
  cmd.add_option("--out", run.out,
                 "Directory for path.csv, trajectory.yaml (the timed, checked motion as a ROS "
                 "JointTrajectory) and summary.json")
      ->required();
  cmd.add_option("--rate", run.rate, "Points per second of trajectory.yaml (Hz)")
      ->capture_default_str();
  cmd.add_flag("--view", run.view, "Also write view.html there: the 3D page of the run");
}

PreparedRun prepareRun(const RunOptions& run) {
  PreparedRun p;
  // A controller's rate: up to 10 kHz (at most a million points, 100 s of motion at that rate).
  const auto rate = parseDouble(run.rate);
  if (!rate || !(*rate > 0.0 && *rate <= 1e4)) {
    throw UsageError("--rate: '" + run.rate + "' is not a rate in (0, 10000] Hz");
  }
  p.rate = *rate;
  p.task = taskOrQuery(run.task, run.single, &p.request);
  p.index = parseQueryIndex(run.query, p.task.queries.size(), "--query");
  planners::GoalChoice choice;
  choice.count = parseGoalCount(run.goals, "--goals");
  const auto selection = goalsets::parseSelection(run.select);
  if (!selection || *selection == goalsets::Selection::kAll) {
    throw UsageError("--select: '" + run.select + "' is not one of closest, random");
  }
  choice.select = *selection;
  choice.seed = parseSeed(run.seed, "--seed");
  choice.collision_free = !run.colliding;
  p.seed = choice.seed;
  const auto checker = parseChecker(run.checker, "--checker");
  p.context = tasks::loadContext(p.task);
  p.query = planners::prepareQuery(p.task, p.context, p.index, choice, checker);
  if (!p.query.start_problem.empty()) {
    // A start from the scene's robot_state (the request named none) is the scene file's fault.
    if (p.request && p.request->start_from_scene) {
      throw DataError(run.single.scene + ": robot_state: " + p.query.start_problem);
    }
    invalidStart(run.single, run.query, p.query.start_problem);
  }
  // The request's scaling factors keep every limit where the parameterisation takes it.
  if (p.request) {
    using Trajectory = trajectory::TimeOptimalTrajectory;
    for (const auto& [factor, line, limits, key] :
         {std::tuple{p.request->velocity_scaling, p.request->velocity_scaling_line,
                     &p.context.model.max_velocity, "max_velocity_scaling_factor"},
          std::tuple{p.request->acceleration_scaling, p.request->acceleration_scaling_line,
                     &p.context.model.max_acceleration, "max_acceleration_scaling_factor"}}) {
      if (!((*limits * factor).minCoeff() >= Trajectory::kMinLimit)) {
        throw DataError(run.single.request + ":" + std::to_string(line) + ": " + key + ": " +
                        formatDouble(factor) +
                        " puts a joint's limit below 1e-6 (rad/s or rad/s^2)");
      }
    }
  }
  requireGoals(p.query, run.query);
  return p;
}

bool writeRun(const RunOptions& run, const PreparedRun& prepared,
              const planners::PlanResult& result, const planners::Budget& budget,
              const nlohmann::json& extra, const std::string& command) {
  const bool solved = result.solved();
  const trajectory::Waypoints w(result.path.begin(), result.path.end());
  nlohmann::json summary =
      runSummary(prepared.task, prepared.context, prepared.index, result,
                 prepared.query.goals.size(), run.select, prepared.seed, budget);
  // The motion a robot executes: the path timed under the limits, every blend re-checked by
  // the exact referee (the sweep's execution time for the same path).
  const double velocity_scale = prepared.request ? prepared.request->velocity_scaling : 1.0;
  const double acceleration_scale = prepared.request ? prepared.request->acceleration_scaling : 1.0;
  std::vector<trajectory::TrajectorySample> samples;
  nlohmann::json timing = nullptr;
  if (solved) {
    const collision::PathReferee referee(*prepared.query.world);
    const collision::CheckedTrajectory checked = collision::executedTrajectory(
        referee, w, prepared.context.model.max_velocity * velocity_scale,
        prepared.context.model.max_acceleration * acceleration_scale);
    if (checked.trajectory) {
      const double points = checked.trajectory->duration() * prepared.rate + 2.0;
      if (!(points <= static_cast<double>(trajectory::TimeOptimalTrajectory::kMaxSamples))) {
        throw UsageError("--rate: " + formatDouble(prepared.rate) + " Hz over the " +
                         formatDouble(checked.trajectory->duration()) +
                         " s motion is more than a million points; give a lower rate");
      }
      samples = checked.trajectory->sampleAtRate(prepared.rate);
    } else {
      // A path that does not move: one point, at rest.
      trajectory::TrajectorySample still;
      still.q = w.front();
      still.qd = still.qdd = Eigen::VectorXd::Zero(w.front().size());
      samples.push_back(still);
    }
    timing = {{"file", "trajectory.yaml"},
              {"points", samples.size()},
              {"rate_hz", prepared.rate},
              {"blends_shrunk", checked.corners_shrunk},
              {"corners_passed_at_rest", checked.corners_stopped}};
    summary["execution_time"] = checked.trajectory ? checked.trajectory->duration() : 0.0;
  } else {
    summary["execution_time"] = nullptr;
  }
  summary["trajectory"] = timing;
  summary["velocity_scaling"] = velocity_scale;
  summary["acceleration_scaling"] = acceleration_scale;
  if (extra.is_object()) summary.update(extra);
  // Made only now: a run refused above leaves no directory behind.
  std::filesystem::create_directories(run.out);
  writeRunFiles(run.out, solved ? &w : nullptr, solved ? &samples : nullptr, summary);
  writeRunView(prepared.task, prepared.context, prepared.index, run.out, run.view, command);
  return solved;
}

void requireGoals(const planners::PreparedQuery& prepared, const std::string& query) {
  if (!prepared.goals.empty()) return;
  throw DataError(
      "query " + query + ": " +
      (prepared.no_goals.empty() ? std::string("no goal configuration") : prepared.no_goals));
}

planners::Budget parseBudget(const std::string& time, const std::string& iterations) {
  if (!time.empty() && !iterations.empty()) {
    throw UsageError("--time and --iterations: give one budget, not both");
  }
  if (!iterations.empty()) {
    const auto n = parseInteger(iterations);
    if (!n || *n < 1) throw UsageError("--iterations: '" + iterations + "' is not an integer >= 1");
    return planners::Budget::ofIterations(static_cast<std::uint64_t>(*n));
  }
  if (!time.empty()) return planners::Budget::ofSeconds(parseSeconds(time, "--time"));
  return planners::Budget{};
}

}  // namespace multigoal::cli
