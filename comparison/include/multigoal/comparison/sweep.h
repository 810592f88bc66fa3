#pragma once
/// \file
/// \brief The comparison's experiment: task x planner x goal selection x number of goals x
/// seed over the task's queries, each run recorded at planning-time (or iteration)
/// checkpoints from one anytime run, one tidy CSV row per run and checkpoint.
///
/// Planners are the sampling factory's names (`RRTConnect*+S`, `RRTConnect`, ...) and the
/// goal-set optimiser as `optimiser-MODE[-BACKEND]` (MODE discrete or continuous, BACKEND
/// ipopt (default), nlopt, nlopt-auglag or ceres).

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "multigoal/tasks/task.h"

namespace multigoal::comparison {

struct SweepSpec {
  std::string task = "cubicle";      ///< Name (cubicle, vine) or task file.
  std::vector<std::size_t> queries;  ///< Query indices.
  std::vector<std::string> planners = {"RRTConnect*+S", "optimiser-discrete"};
  std::vector<std::string> selections = {"random", "closest"};
  std::vector<std::string> goal_counts = {"1", "5", "32"};  ///< N, or "all".
  /// \brief Each run's random choices (the random-N subset, the planner's samples) take a seed
  /// mixed from one of these and the query index, so that queries draw independently.
  std::vector<std::uint64_t> seeds = {1};
  /// \brief Checkpoints, ascending: seconds of planning, or iterations with `by_iterations`
  /// (sampling: planner iterations; optimiser: solver iterations summed over its starts).
  /// The last is the run's budget.
  std::vector<double> checkpoints = {0.1, 0.2, 0.5, 1.0};
  bool by_iterations = false;
  /// \brief Select the N goals among the collision-free goal configurations (as a user
  /// checks IK solutions before planning), ranks counted among them; false: among all.
  bool collision_free_goals = true;
  /// \brief Who checks validity and motions for every planner (FCL referees every path).
  collision::CollisionWorld::Checker checker = collision::CollisionWorld::Checker::kSpheres;
  int jobs = 2;
  int shard = 0;  ///< This machine's slice: runs with index % shards == shard.
  int shards = 1;
};

/// \brief One run: what the CSV's key columns hold.
struct RunKey {
  std::string task;
  std::size_t query = 0;
  std::string planner;
  std::string select;
  std::string goals;  ///< As asked: a count or "all".
  std::uint64_t seed = 1;
  /// \brief task/query/planner/select/goals/seed
  std::string id() const;
};

/// \brief One CSV row: a run at one checkpoint.
struct Row {
  RunKey key;
  std::size_t goal_count = 0;  ///< Goal configurations handed to the planner.
  std::string budget;          ///< "s" or "iterations".
  double checkpoint = 0.0;
  bool solved = false;
  double path_length = 0.0;     ///< rad
  double execution_time = 0.0;  ///< s, time-optimal parameterisation at the robot's limits
  /// \brief Rank (1 = closest to the start) of the goal it ends at among the goals selection
  /// draws from (the collision-free ones by default), or of the nearest one (continuous mode).
  int goal_rank = 0;
  std::uint64_t iterations = 0;
  double time_to_first = -1.0;  ///< s; -1: none by this checkpoint
  double elapsed = 0.0;         ///< s of planning when the row was taken
  /// \brief Lower bounds on any path (rad): the straight joint-space distance from the start
  /// to the nearest goal configuration handed to the planner, and to the nearest of the whole
  /// set selection draws from. path_length / lower_bound_all is the run's optimality gap.
  double lower_bound = 0.0;
  double lower_bound_all = 0.0;
};

/// \brief The CSV header and a row as a line (no newline); numbers in the shortest form that
/// reads back exactly, empty fields for what a failed run lacks.
const std::string& csvHeader();
std::string formatRow(const Row& row);
/// \brief Parses one line; throws DataError naming `where` (FILE:LINE) and the field.
Row parseRow(const std::string& line, const std::string& where);
/// \brief Every row of a runs file; throws DataError on a bad header or line.
std::vector<Row> readRows(const std::string& path);

/// \brief Validates the spec (known planners, N >= 1 or "all", ascending positive
/// checkpoints, queries in range, a shard within its count); throws InvalidArgument.
void validate(const SweepSpec& spec, const tasks::Task& task);

/// \brief The runs of the spec in their fixed order, this shard's only.
std::vector<RunKey> enumerateRuns(const SweepSpec& spec, const std::string& task_name);

/// \brief A task loaded once for many runs (read-only, shared by the workers).
struct LoadedTask {
  tasks::Task task;
  tasks::TaskContext context;
};

/// \brief Runs one run and returns its rows, one per checkpoint.
std::vector<Row> executeRun(const RunKey& key, const SweepSpec& spec, const LoadedTask& task);

struct SweepProgress {
  std::size_t total = 0;    ///< Runs of this sweep (this shard).
  std::size_t skipped = 0;  ///< Already in the runs file.
  std::size_t done = 0;     ///< Finished in this invocation.
  double seconds = 0.0;     ///< Since this invocation started.
};

/// \brief Runs the sweep into DIR/runs.csv with `spec.jobs` worker processes (one forked per
/// run; each run single-threaded), each run's rows appended in one write when it finishes. Runs
/// already complete in the file are skipped; rows of an incomplete run (a torn write) are dropped
/// first. `report` is called about twice a second from the calling thread. Throws DataError when
/// DIR holds a sweep with other checkpoints.
void runSweep(const SweepSpec& spec, const std::string& dir,
              const std::function<void(const SweepProgress&)>& report = {});

/// \brief "[#####.....] 37/720 runs, 1.8 runs/s, about 6m20s left" for a terminal.
std::string progressLine(const SweepProgress& progress);

/// \brief Joins the runs files of shards into DIR/runs.csv. Each input is a sweep directory
/// (or its runs.csv) holding a runs.csv and the same sweep.txt; a run found in two inputs must
/// have the same rows to the bit. Throws DataError naming the input otherwise, before anything
/// is written.
void mergeRuns(const std::vector<std::string>& inputs, const std::string& dir);

}  // namespace multigoal::comparison
