#pragma once
/// \file
/// \brief The runs file (runs.csv): one tidy CSV row per run and checkpoint, read whole, read
/// for resuming (complete runs only), and merged from shards.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "multigoal/comparison/spec.h"

namespace multigoal::comparison {

/// \brief The folders inside a sweep directory (its runs' paths, plots and OMPL logs): none of
/// them, nor any entry of theirs or of the directory, is followed as a symbolic link.
inline const std::vector<std::string> kSweepSubdirectories = {"paths", "plots", "ompl"};

/// \brief One CSV row: a run at one checkpoint.
struct Row {
  RunKey key;
  std::size_t goal_count = 0;  ///< Goal configurations handed to the planner.
  BudgetUnit budget = BudgetUnit::kSeconds;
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
  /// \brief The task's content digest (tasks::taskDigest), the row's provenance: which task,
  /// as the planner saw it, the run was of. Empty in a runs file written before digests.
  std::string task_digest;
};

/// \brief The CSV header and a row as a line (no newline); numbers in the shortest form that
/// reads back exactly, empty fields for what a failed run lacks. The times carry summary.json's
/// names: time_to_first_solution and planning_time (the seconds the run had planned by the
/// checkpoint).
const std::string& csvHeader();
/// \brief The same columns as files written before 2026-12-24 name them (time_to_first,
/// elapsed): read for one release.
const std::string& previousCsvHeader();
/// \brief The header of runs files written before rows carried their task's digest (the
/// previous names, less the last column, task_digest): still read, as rows without a digest.
const std::string& legacyCsvHeader();
std::string formatRow(const Row& row);
/// \brief Parses one line; throws DataError naming `where` (FILE:LINE) and the field. A
/// `legacy` line has no task_digest field.
Row parseRow(const std::string& line, const std::string& where, bool legacy = false);

/// \brief "" when `digest` is a task digest (16 lower-case hex digits), else what is wrong.
std::string digestProblem(const std::string& digest);

/// \brief Every row of a runs file, in file order; throws DataError on a missing file, a bad
/// header or line, a run at one checkpoint found twice (FILE:LINE and the earlier line), or two
/// rows of one task name with different task digests (two tasks' runs in one file).
std::vector<Row> readRows(const std::string& path);

/// \brief A runs file as a sweep resumes it: rows grouped by run in file order, complete runs
/// only (one row per checkpoint).
struct RunsFile {
  std::vector<std::string> order;                ///< Run ids (RunKey::id) in file order.
  std::map<std::string, std::vector<Row>> runs;  ///< Id -> its rows.
  /// \brief Something was dropped: a partial last line (a torn write), an incomplete run, or
  /// the file was empty; the file must be rewritten from `order` before appending.
  bool torn = false;
};
/// \brief Reads `path` for a sweep of `checkpoints` checkpoints. Errors as readRows(), except
/// that an empty file or a partial last line is a torn file, not an error.
RunsFile readRunsFile(const std::string& path, std::size_t checkpoints);

/// \brief Joins the runs files of shards into DIR/runs.csv. Each input is a sweep directory
/// (or its runs.csv) holding a runs.csv and the same sweep.txt (so the same task's content: its
/// digest is in sweep.txt; inputs of two tasks are refused naming both digests); a run found in two
/// inputs must have the same rows to the bit. Throws DataError naming the input otherwise, before
/// anything is written. Each run's path file (runPathFile) comes along from the first input that
/// has one (read before anything is written; a symbolic link there is refused).
/// Returns a warning for each input without a run (an empty or header-only runs.csv: a shard
/// with nothing assigned, or the wrong directory), which is merged as it is.
std::vector<std::string> mergeRuns(const std::vector<std::string>& inputs, const std::string& dir);

}  // namespace multigoal::comparison
