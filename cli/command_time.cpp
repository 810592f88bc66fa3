#include <iomanip>
#include <memory>
#include <optional>
#include <ostream>

#include "arguments.h"
#include "commands.h"
#include "multigoal/collision/checked_trajectory.h"
#include "multigoal/core/atomic_file.h"
#include "multigoal/core/errors.h"
#include "multigoal/core/number_parsing.h"
#include "multigoal/kinematics/ur_model.h"
#include "multigoal/tasks/task.h"
#include "multigoal/trajectory/joint_trajectory.h"
#include "multigoal/trajectory/path_csv.h"
#include "multigoal/trajectory/time_optimal.h"

namespace multigoal::cli {
namespace {

double positiveNumber(const std::string& text, const std::string& option) {
  const auto v = parseDouble(text);
  if (!v || !std::isfinite(*v) || !(*v > 0.0)) {
    throw UsageError(option + ": '" + text + "' is not a positive number");
  }
  return *v;
}

double nonNegativeNumber(const std::string& text, const std::string& option) {
  const auto v = parseDouble(text);
  if (!v || !std::isfinite(*v) || !(*v >= 0.0)) {
    throw UsageError(option + ": '" + text + "' is not a number >= 0");
  }
  return *v;
}

}  // namespace

Command addTimeCommand(CLI::App& app) {
  struct Options {
    std::string path;
    std::string robot = "ur5";
    std::string task;
    std::string query = "0";
    std::string velocity_scale = "1";
    std::string acceleration_scale = "1";
    std::string deviation = "0.1";
    std::string rate;
    std::string out;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "time", "Execution time of a joint-space path: time-optimal and stop-at-every-waypoint");
  cmd->add_option("--path", opt->path, "Path CSV: one waypoint per row, q1..q6")->required();
  cmd->add_option("--robot", opt->robot, "Robot whose joint limits to use (without --task)")
      ->capture_default_str();
  cmd->add_option("--task", opt->task,
                  "Task (cubicle, vine or a file) whose query's world checks the trajectory: "
                  "a blend that touches is shrunk; its robot's limits are used");
  cmd->add_option("--query", opt->query, "The task's query (its scene and allowed contacts)")
      ->capture_default_str();
  cmd->add_option("--velocity-scale", opt->velocity_scale, "Scale of the velocity limits")
      ->capture_default_str();
  cmd->add_option("--acceleration-scale", opt->acceleration_scale,
                  "Scale of the acceleration limits")
      ->capture_default_str();
  cmd->add_option("--deviation", opt->deviation,
                  "Largest blend deviation at a waypoint (rad); 0 stops at every waypoint")
      ->capture_default_str();
  cmd->add_option("--rate", opt->rate, "Sample the trajectory at this rate (Hz)");
  cmd->add_option("--out", opt->out,
                  "Write the sampled trajectory here: a ROS JointTrajectory for a .yaml name, "
                  "else CSV (t, q, qd, qdd) (needs --rate and --task: a trajectory handed out is "
                  "a checked one)");
  return [opt](std::ostream& out) {
    const double vs = positiveNumber(opt->velocity_scale, "--velocity-scale");
    const double as = positiveNumber(opt->acceleration_scale, "--acceleration-scale");
    trajectory::TimeOptimalOptions options;
    options.max_deviation = nonNegativeNumber(opt->deviation, "--deviation");
    double rate = 0.0;
    if (!opt->rate.empty()) rate = positiveNumber(opt->rate, "--rate");
    if (!opt->out.empty() && opt->rate.empty()) throw UsageError("--out needs --rate");
    if (!opt->out.empty() && opt->task.empty()) {
      throw UsageError("--out needs --task: a trajectory handed out is checked against a world");
    }
    std::optional<tasks::Task> task;
    std::optional<tasks::TaskContext> context;
    std::size_t query = 0;
    if (!opt->task.empty()) {
      task = tasks::task(opt->task);
      query = parseQueryIndex(opt->query, task->queries.size(), "--query");
      context = tasks::loadContext(*task);
    }
    const kinematics::UrModel model = context ? context->model : kinematics::urModel(opt->robot);
    const trajectory::Waypoints path = trajectory::readPathCsv(opt->path, kinematics::kNumJoints);
    const trajectory::Waypoints distinct = trajectory::removeRepeatedWaypoints(path);
    if (distinct.size() < 2) {
      throw UsageError(opt->path + ": every waypoint is the same; nothing to time");
    }
    const Eigen::VectorXd v = model.max_velocity * vs;
    const Eigen::VectorXd a = model.max_acceleration * as;
    using Trajectory = trajectory::TimeOptimalTrajectory;
    if (!(v.minCoeff() >= Trajectory::kMinLimit && v.maxCoeff() <= Trajectory::kMaxLimit)) {
      throw UsageError("--velocity-scale: '" + opt->velocity_scale +
                       "' puts a joint's velocity limit outside [1e-6, 1e6] rad/s");
    }
    if (!(a.minCoeff() >= Trajectory::kMinLimit && a.maxCoeff() <= Trajectory::kMaxLimit)) {
      throw UsageError("--acceleration-scale: '" + opt->acceleration_scale +
                       "' puts a joint's acceleration limit outside [1e-6, 1e6] rad/s^2");
    }
    std::optional<collision::CheckedTrajectory> checked;
    if (task) {
      const collision::PathReferee referee(tasks::collisionWorld(*task, *context, query));
      checked = collision::checkedTimeOptimal(referee, distinct, v, a, options);
      if (!checked->problem.empty()) {
        throw DataError(opt->path + ": the path is in collision in query " + std::to_string(query) +
                        " of " + task->name + ": " + checked->problem);
      }
    }
    const trajectory::TimeOptimalTrajectory traj =
        checked ? *checked->trajectory : trajectory::TimeOptimalTrajectory(distinct, v, a, options);
    out << std::setprecision(6) << std::fixed;
    out << "waypoints: " << path.size() << " (" << path.size() - distinct.size()
        << " repeated dropped)\n";
    out << "path_length_rad: " << trajectory::pathLength(distinct) << '\n';
    out << "time_optimal_s: " << traj.duration() << '\n';
    out << "stop_at_waypoints_s: " << trajectory::stopAtWaypointsDuration(distinct, v, a) << '\n';
    if (checked) {
      out << "collision_check: clear (exact, " << task->name << " query " << query << "), "
          << checked->corners_shrunk << " blends shrunk, " << checked->corners_stopped
          << " corners passed at rest\n";
    } else {
      out << "collision_check: none (give --task to check the motion)\n";
    }
    if (rate > 0.0) {
      const auto samples = traj.sampleAtRate(rate);
      if (!opt->out.empty()) {
        const std::string& file = opt->out;
        if (file.size() > 5 && file.compare(file.size() - 5, 5, ".yaml") == 0) {
          AtomicFile yaml(file);
          const std::vector<std::string> names(kinematics::kUrJointNames.begin(),
                                               kinematics::kUrJointNames.end());
          trajectory::writeJointTrajectoryYaml(samples, names, yaml.stream());
          yaml.commit();
        } else {
          trajectory::writeTrajectoryCsv(samples, file);
        }
        out << "wrote " << samples.size() << " samples to " << opt->out << '\n';
      } else {
        out << "samples: " << samples.size() << '\n';
      }
    }
    return static_cast<int>(kExitOk);
  };
}

}  // namespace multigoal::cli
