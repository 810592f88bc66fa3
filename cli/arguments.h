#pragma once
/// \file
/// \brief Argument checking shared by the `multigoal` subcommands: every problem becomes a
/// UsageError with one line that names the option and what was wrong.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "multigoal/collision/collision_world.h"
#include "multigoal/goalsets/goal_set.h"
#include "multigoal/kinematics/types.h"
#include "multigoal/planners/plan.h"
#include "multigoal/tasks/moveit_request.h"
#include "multigoal/tasks/task.h"
#include "multigoal/trajectory/path.h"
#include "multigoal/trajectory/time_optimal.h"

namespace CLI {
class App;
}

namespace multigoal::cli {

/// \brief Exit codes of the `multigoal` command.
enum ExitCode : int {
  kExitOk = 0,
  kExitUnreachable = 1,  ///< The pose has no IK solution ("pose unreachable").
  kExitUsage = 2,        ///< Bad command line: wrong counts, non-numbers, NaN, unknown names.
  kExitData = 3,         ///< A data file is missing or malformed.
  kExitInternal = 4,     ///< Anything else: a bug.
  kExitNoPath = 5,       ///< A planner ran and found no path (reported in its summary).
};

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// \brief Parses exactly `count` finite numbers given to `option`; `meaning` names them in the
/// message ("X Y Z QW QX QY QZ").
std::vector<double> parseNumbers(const std::vector<std::string>& words, std::size_t count,
                                 const std::string& option, const std::string& meaning);

/// \brief --pose X Y Z QW QX QY QZ as a pose (the quaternion normalised; zero norm rejected).
kinematics::Pose parsePose(const std::vector<std::string>& words, const std::string& option);

/// \brief An angle given as a number option: finite and within 100 rad, or UsageError.
void checkAngle(double value, const std::string& option);

/// \brief Six joint angles in radians, each within 100 rad.
kinematics::Configuration parseConfiguration(const std::vector<std::string>& words,
                                             const std::string& option);

/// \brief What `plan` takes instead of --task: a robot, tool and profile (empty: full), a scene
/// file, a start and goal poses (the words of each --goal-pose: X Y Z QW QX QY QZ).
/// `request` (a MotionPlanRequest YAML) stands for the start and the goal poses; `base` (X Y Z
/// QW QX QY QZ, the robot's base in the scene frame; empty: the identity) and `base_frame`
/// ("dh" or "base_link"; empty: MoveIt's convention for MoveIt's inputs, a request or a MoveIt
/// scene, whose planning frame is the URDF's base_link; dh for the project's own scenes) place
/// the robot in the scene.
struct SingleQuery {
  std::string robot, tool, profile, scene;
  std::vector<std::string> start;
  std::vector<std::vector<std::string>> goal_pose;
  std::string request;
  std::vector<std::string> base;
  std::string base_frame;
  std::vector<std::string> allow;  ///< BODY:OBJECT, contacts the query allows
  bool given() const {
    return !robot.empty() || !tool.empty() || !profile.empty() || !scene.empty() ||
           !start.empty() || !goal_pose.empty() || !request.empty() || !base.empty() ||
           !base_frame.empty() || !allow.empty();
  }
};

/// \brief X_DW, the scene frame seen from the robot's DH base, from --base and --base-frame
/// (without --base-frame, base_link when `moveit`: the input is MoveIt's, else dh).
kinematics::Pose sceneToBase(const SingleQuery& single, bool moveit);

/// \brief Whether the single query's input is MoveIt's: a request, or a MoveIt scene file.
bool moveItInput(const SingleQuery& single);

/// \brief Registers --base and --base-frame on `cmd`, read into `single`.
void addBaseOptions(CLI::App& cmd, SingleQuery& single);

/// \brief Registers --robot, --tool, --profile, --scene, --base and --base-frame on `cmd`,
/// and with `query` also --start, --goal-pose and --request, read into `single` (which must
/// outlive the parse).
void addSingleQueryOptions(CLI::App& cmd, SingleQuery& single, bool query = true);

/// \brief The task named by --task, or the one-query task built from `single`
/// (tasks::singleQueryTask); UsageError when both or neither are given, or a part is missing.
/// With --request, the request as read (its start resolved against the scene's robot_state)
/// is put in `request` where given.
tasks::Task taskOrQuery(const std::string& task, const SingleQuery& single,
                        std::optional<tasks::PlanRequest>* request = nullptr);

/// \brief `check`'s world without --task: the scene file with the robot, tool and profile (empty:
/// full) of `single`; UsageError when a part is missing or --start/--goal-pose are given.
tasks::Task taskOfScene(const SingleQuery& single, const kinematics::Configuration& q);

/// \brief Throws for a start that `why` says is invalid: a DataError naming the request file
/// when the start came from --request, else a UsageError naming the query.
[[noreturn]] void invalidStart(const SingleQuery& single, const std::string& query,
                               const std::string& why);

/// \brief plan's and optimise's --view (`wanted`): the 3D page of the run in `dir` (its path.csv
/// and summary.json, as `multigoal view` reads them) written to DIR/view.html, warnings on
/// stderr as "COMMAND: warning: ...". A page that cannot be written is a warning: the run's
/// outputs stand. Without --view, or for a run without a path, an earlier run's page there is
/// removed.
void writeRunView(const tasks::Task& task, const tasks::TaskContext& context, std::size_t query,
                  const std::string& dir, bool wanted, const std::string& command);

/// \brief A query index in 0..count-1 given to `option`.
std::size_t parseQueryIndex(const std::string& text, std::size_t count, const std::string& option);

/// \brief --goals: an integer >= 1, or "all".
goalsets::GoalCount parseGoalCount(const std::string& text, const std::string& option);

/// \brief --seed: an integer >= 0.
std::uint64_t parseSeed(const std::string& text, const std::string& option);

/// \brief A positive, finite number of seconds, at most the longest budget; UsageError otherwise.
double parseSeconds(const std::string& text, const std::string& option);

/// \brief What `plan` and `optimise` share: the query (a task's, or the one the single-query
/// options build), the goal choice, the checker and the output directory.
struct RunOptions {
  std::string task;
  std::string query = "0";
  std::string goals = "32";
  std::string select = "closest";
  std::string seed = "1";
  std::string checker = "spheres";
  bool colliding = false;
  std::string out;
  bool view = false;
  std::string rate = "100";  ///< trajectory.yaml's points per second
  SingleQuery single;        // without a task file: one query built from these
};

/// \brief Registers `run`'s options on `cmd`: --task and the single-query options, --query,
/// --goals, --select, --seed (`seed_help`), --with-colliding-goals, --checker (`checker_help`),
/// --out, --rate and --view.
void addRunOptions(CLI::App& cmd, RunOptions& run, const std::string& seed_help,
                   const std::string& checker_help);

/// \brief A run's query, prepared by the one query builder from `run`'s options: the task and
/// its context, the query's index, and the prepared query (goals, world, seed). Usage errors
/// name the option; a start in contact and a query without goals are reported as `plan`
/// reports them.
struct PreparedRun {
  tasks::Task task;
  tasks::TaskContext context;
  std::size_t index = 0;
  std::uint64_t seed = 1;  ///< As given (--seed); the run's own is query.seed.
  planners::PreparedQuery query;
  /// \brief With --request, the request: its planning time and scaling factors.
  std::optional<tasks::PlanRequest> request;
  double rate = 100.0;  ///< --rate (Hz)
};
PreparedRun prepareRun(const RunOptions& run);

/// \brief The run's outputs in --out: path.csv, trajectory.yaml (the timed trajectory a robot
/// executes, collision::executedTrajectory's, as a JointTrajectory at --rate, the robot's
/// limits scaled by the request's factors) and summary.json (runSummary's with the execution
/// time, the scaling and `extra` merged in), and view.html with --view; whether the run solved.
bool writeRun(const RunOptions& run, const PreparedRun& prepared,
              const planners::PlanResult& result, const planners::Budget& budget,
              const nlohmann::json& extra, const std::string& command);

/// \brief DataError when the prepared query `query` has no goal configuration to plan to, saying
/// why (PreparedQuery::no_goals).
void requireGoals(const planners::PreparedQuery& prepared, const std::string& query);

/// \brief A run's budget from --time and --iterations (at most one given; neither: one second).
planners::Budget parseBudget(const std::string& time, const std::string& iterations);

/// \brief --checker: "spheres" (the SIMD sphere checker, the default for planning) or "fcl".
collision::CollisionWorld::Checker parseChecker(const std::string& text, const std::string& option);

/// \brief DIR/path.csv and DIR/trajectory.yaml (for a solved run: the path, and the samples
/// as a JointTrajectory of the UR joints) and DIR/summary.json (two-space indented, JSON
/// numbers in the shortest form that reads back, strings escaped by nlohmann-json): all
/// written whole before any replaces its file (a full disk leaves the earlier files as they
/// were); for a run without a path, the path.csv and trajectory.yaml an earlier run left there
/// are removed, so that they never stand beside a no_path summary.
void writeRunFiles(const std::string& dir, const trajectory::Waypoints* path,
                   const std::vector<trajectory::TrajectorySample>* trajectory,
                   const nlohmann::json& summary);

/// \brief A double for text output: the shortest text that reads back to it, or "null" when
/// not finite.
std::string jsonNumber(double value);

/// \brief A goal configuration's tags for summary.json: ik_index, equivalent_index,
/// pose_index, rank.
nlohmann::json goalJson(const goalsets::GoalConfiguration& goal);

/// \brief summary.json of a planning run, the same for `plan` and `optimise`: status, reason,
/// the task (name and content digest), query, planner, goals, selection, seed, path length,
/// planning time, time to first solution, iterations, budget (seconds: null when unbounded),
/// progress with goal ranks, the goal reached.
nlohmann::json runSummary(const tasks::Task& task, const tasks::TaskContext& context,
                          std::size_t query, const planners::PlanResult& result, std::size_t goals,
                          const std::string& select, std::uint64_t seed,
                          const planners::Budget& budget);

}  // namespace multigoal::cli
