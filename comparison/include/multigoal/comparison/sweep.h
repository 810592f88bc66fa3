#pragma once
/// \file
/// \brief The comparison's experiment: the runs of a SweepSpec (spec.h) executed into
/// DIR/runs.csv (runs_file.h) by a pool of worker processes, resumable and shardable, each run
/// recorded at planning-time (or iteration) checkpoints from one anytime run.

#include <functional>
#include <string>
#include <vector>

#include "multigoal/comparison/runs_file.h"
#include "multigoal/comparison/spec.h"
#include "multigoal/tasks/task.h"

namespace multigoal::comparison {

/// \brief A task loaded once for many runs (read-only, shared by the workers).
struct LoadedTask {
  tasks::Task task;
  tasks::TaskContext context;
  std::string digest;  ///< tasks::taskDigest(task, context): every row carries it.
};

/// \brief Runs one run and returns its rows, one per checkpoint. Every planner is made by the
/// registry (planners::makePlanner) from the run's planner name. `warn` is told, in one line,
/// of paths the exact re-check rejected (a checker bug: never expected). With `path`, the
/// run's path at its last checkpoint is put there (empty: none by then).
std::vector<Row> executeRun(const RunKey& key, const SweepSpec& spec, const LoadedTask& task,
                            const std::function<void(const std::string&)>& warn,
                            kinematics::Path* path = nullptr);

/// \brief Where a sweep in `dir` keeps the path of run `key` at its last checkpoint (a path CSV,
/// trajectory/path_csv.h; none for a run without a path then):
/// DIR/paths/TASK.QUERY.PLANNER.SELECT.N.SEED.csv, in the task's and planner's names '_' as
/// "__", '*' "_star", '+' "_plus", '.' "_dot", '#' "_hash", '=' "_eq" (so "RRTConnect*+S" as
/// "RRTConnect_star_plusS"): no two runs share a file.
std::string runPathFile(const std::string& dir, const RunKey& key);

/// \brief Makes DIR/paths, where runPathFile() puts the paths; DataError naming it when it
/// cannot be a directory (a file of that name, no permission).
void makeRunPathDirectory(const std::string& dir);

struct SweepProgress {
  std::size_t total = 0;    ///< Runs of this sweep (this shard).
  std::size_t skipped = 0;  ///< Already in the runs file.
  std::size_t done = 0;     ///< Finished in this invocation.
  double seconds = 0.0;     ///< Since this invocation started.
};

/// \brief Runs the sweep into DIR/runs.csv with `spec.jobs` worker processes (one forked per
/// run; each run single-threaded), each run's rows appended in one write when it finishes, its
/// path written to runPathFile() before them (atomically: a path file with no rows is a run
/// that died before its rows, and is written again when the run is). Runs
/// already complete in the file are skipped; rows of an incomplete run (a torn write) are dropped
/// first. `report` is called about twice a second from the calling thread. Throws DataError when
/// DIR holds a sweep with other checkpoints.
/// Messages the workers write to stderr (a failed run, a rejected path) begin with `program`,
/// the front end's name.
void runSweep(const SweepSpec& spec, const std::string& dir,
              const std::function<void(const SweepProgress&)>& report = {},
              const std::string& program = "multigoal");

/// \brief "[#####.....] 37/720 runs, 1.8 runs/s, about 6m20s left" for a terminal.
std::string progressLine(const SweepProgress& progress);

}  // namespace multigoal::comparison
