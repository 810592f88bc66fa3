#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "format.h"
#include "multigoal/collision/checked_trajectory.h"
#include "multigoal/comparison/sweep.h"
#include "multigoal/core/atomic_file.h"
#include "multigoal/core/errors.h"
#include "multigoal/kinematics/path_length.h"
#include "multigoal/optimisation/goal_set_optimiser.h"
#include "multigoal/planners/plan.h"
#include "multigoal/planners/query.h"
#include "multigoal/trajectory/path.h"
#include "multigoal/trajectory/path_csv.h"
#include "multigoal/trajectory/time_optimal.h"

namespace multigoal::comparison {
namespace {

// The duration of the trajectory a robot executes along a reported path, as `plan` times it;
// 0 for a path that does not move.
double executionTime(const kinematics::Path& path, const kinematics::UrModel& model,
                     const collision::PathReferee& referee) {
  const trajectory::Waypoints w(path.begin(), path.end());
  const collision::CheckedTrajectory checked =
      collision::executedTrajectory(referee, w, model.max_velocity, model.max_acceleration);
  return checked.trajectory ? checked.trajectory->duration() : 0.0;
}

// The run itself, by whichever family the registry says the planner is of, on the query
// prepared as every caller prepares it; with no goal configuration (none collision-free) it
// fails at every checkpoint without planning.
planners::PlanResult planRun(const RunKey& key, const SweepSpec& spec,
                             const planners::PreparedQuery& query,
                             const std::function<void(const std::string&)>& warn) {
  const planners::Budget budget =
      spec.unit == BudgetUnit::kIterations
          ? planners::Budget::ofIterations(static_cast<std::uint64_t>(spec.checkpoints.back()))
          : planners::Budget::ofSeconds(spec.checkpoints.back());
  planners::PlanResult r =
      planners::plan(query, planners::plannerId(key.planner), budget, spec.checkpoints);
  if (r.referee_rejections > 0 && warn) {
    // A checker let a path through that FCL's exact re-check refuses: a bug, shown at once.
    warn(std::to_string(r.referee_rejections) + " path(s) of run " + key.id() +
         " rejected by the exact re-check");
  }
  return r;
}

}  // namespace

std::string runPathFile(const std::string& dir, const RunKey& key) {
  return (std::filesystem::path(dir) / "paths" /
          (uniqueFileStem(key.task) + "." + std::to_string(key.query) + "." +
           uniqueFileStem(key.planner) + "." + goalsets::toString(key.select) + "." +
           key.goals.toString() + "." + std::to_string(key.seed) + ".csv"))
      .string();
}

void makeRunPathDirectory(const std::string& dir) {
  makeOutputDirectory((std::filesystem::path(dir) / "paths").string());
}

std::vector<Row> executeRun(const RunKey& key, const SweepSpec& spec, const LoadedTask& loaded,
                            const std::function<void(const std::string&)>& warn,
                            kinematics::Path* path) {
  planners::GoalChoice choice;
  choice.select = key.select;
  choice.count = key.goals;
  choice.seed = key.seed;
  choice.collision_free = spec.collision_free_goals;
  const planners::PreparedQuery query =
      planners::prepareQuery(loaded.task, loaded.context, key.query, choice, spec.checker);
  const auto& start = query.start;
  const planners::PlanResult run = planRun(key, spec, query, warn);
  auto nearest = [&](const goalsets::GoalSet& set) {
    return set.empty() ? 0.0 : (set[set.nearest(start)].q - start).norm();
  };

  // One row per checkpoint, from the best path then.
  const collision::PathReferee referee(*query.world);
  std::vector<Row> rows;
  const kinematics::Path* previous = nullptr;
  double previous_time = 0.0;
  for (std::size_t c = 0; c < spec.checkpoints.size() && c < run.snapshots.size(); ++c) {
    const auto& s = run.snapshots[c];
    Row row;
    row.key = key;
    row.goal_count = query.goals.size();
    row.lower_bound = nearest(query.goals);
    row.lower_bound_all = nearest(query.pool);
    row.task_digest = loaded.digest;
    row.budget = spec.unit;
    row.checkpoint = spec.checkpoints[c];
    row.iterations = s.iterations;
    row.elapsed = s.time;
    row.solved = !s.path.empty();
    if (row.solved) {
      row.path_length = kinematics::pathLength(s.path);
      if (previous == nullptr || *previous != s.path) {
        previous_time = executionTime(s.path, loaded.context.model, referee);
        previous = &s.path;
      }
      row.execution_time = previous_time;
      row.goal_rank = query.ranked[query.ranked.nearest(s.path.back())].rank;
      row.time_to_first = run.time_to_first_solution;
    }
    rows.push_back(row);
  }
  if (path != nullptr) {
    *path = run.snapshots.size() == spec.checkpoints.size() && !run.snapshots.empty()
                ? run.snapshots.back().path
                : kinematics::Path{};
  }
  return rows;
}

}  // namespace multigoal::comparison
