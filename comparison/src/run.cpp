#include <algorithm>
#include <cstdio>

#include "format.h"
#include "multigoal/collision/path_referee.h"
#include "multigoal/comparison/sweep.h"
#include "multigoal/kinematics/path_length.h"
#include "multigoal/optimisation/goal_set_optimiser.h"
#include "multigoal/planners/registry.h"
#include "multigoal/sampling/plan.h"
#include "multigoal/trajectory/path.h"
#include "multigoal/trajectory/time_optimal.h"

namespace multigoal::comparison {
namespace {

// The time-optimal duration of a path at the robot's limits; 0 for a path that does not move.
double executionTime(const std::vector<kinematics::Configuration>& path,
                     const kinematics::UrModel& model) {
  trajectory::Waypoints w;
  for (const auto& q : path) w.emplace_back(q);
  w = trajectory::removeRepeatedWaypoints(w);
  if (w.size() < 2) return 0.0;
  return trajectory::TimeOptimalTrajectory(w, model.max_velocity, model.max_acceleration)
      .duration();
}

// One checkpoint's view of a run: its best path then.
struct Snapshot {
  double time = 0.0;
  std::uint64_t iterations = 0;
  std::vector<kinematics::Configuration> path;
};

}  // namespace

std::vector<Row> executeRun(const RunKey& key, const SweepSpec& spec, const LoadedTask& loaded) {
  const tasks::Task& task = loaded.task;
  const auto& query = task.queries.at(key.query);
  auto world = std::make_shared<collision::CollisionWorld>(
      tasks::collisionWorld(task, loaded.context, key.query));
  world->setChecker(spec.checker);
  const goalsets::GoalSet computed = tasks::goalSet(task, loaded.context, key.query);
  std::vector<goalsets::GoalConfiguration> pool;
  for (const auto& g : computed) {
    if (!spec.collision_free_goals || world->isValid(g.q)) pool.push_back(g);
  }
  const goalsets::GoalSet all(pool, computed.flangePoses());
  const goalsets::GoalSet ranked = all.rankedFrom(query.start);
  const std::size_t n =
      key.goals == "all" ? all.size() : static_cast<std::size_t>(*goalsNumber(key.goals));
  const auto selection = *goalsets::parseSelection(key.select);
  const std::uint64_t seed = runSeed(key);
  const goalsets::GoalSet goals = goalsets::select(all, selection, n, seed, query.start);
  const double budget = spec.checkpoints.back();
  const planners::PlannerId planner = planners::plannerId(key.planner);
  auto nearest = [&](const goalsets::GoalSet& set) {
    return set.empty() ? 0.0 : (set[set.nearest(query.start)].q - query.start).norm();
  };
  const double lower_bound = nearest(goals), lower_bound_all = nearest(all);

  std::vector<Snapshot> snapshots;  // one per checkpoint
  int rejections = 0;               // paths the exact referee refused
  double first = -1.0;
  if (goals.empty()) {
    // No collision-free goal configuration: the run fails without planning.
    for (std::size_t c = 0; c < spec.checkpoints.size(); ++c) snapshots.emplace_back();
  } else if (planner.family == planners::Family::kSampling) {
    sampling::Budget b;
    if (spec.by_iterations) {
      b.iterations = static_cast<std::uint64_t>(budget);
    } else {
      b.seconds = budget;
    }
    const sampling::Problem problem = sampling::makeProblem(world, query.start, goals);
    const sampling::PlanResult r = sampling::plan(problem, key.planner, b, seed, spec.checkpoints);
    first = r.time_to_first_solution;
    rejections = r.referee_rejections;
    for (const auto& s : r.snapshots) snapshots.push_back({s.time, s.iterations, s.path});
  } else {
    optimisation::OptimiserOptions options;
    options.backend = planner.backend;
    options.mode = planner.mode;
    options.setTool(loaded.context.tool);
    if (query.has_region) options.free_axis_W = query.region.free_axis_W;
    if (!spec.by_iterations) options.max_seconds = budget;
    // The result after each start: (time, summed solver iterations, best path).
    std::vector<Snapshot> starts;
    const auto r = optimisation::optimiseToGoalSet(
        *world, query.start, goals, options, [&](const optimisation::OptimisationResult& so_far) {
          Snapshot s;
          s.time = so_far.progress.empty() ? 0.0 : so_far.progress.back().first;
          s.iterations = static_cast<std::uint64_t>(so_far.iterations);
          if (so_far.status == optimisation::OptimisationResult::Status::kSolved) {
            s.path = so_far.path;
            if (first < 0.0) first = s.time;
          }
          starts.push_back(std::move(s));
          return !spec.by_iterations || static_cast<double>(so_far.iterations) < budget;
        });
    // At each checkpoint the best result of the starts finished by then; at the last, the
    // optimiser's result when it returned (its last start may end just past the budget).
    for (std::size_t c = 0; c < spec.checkpoints.size(); ++c) {
      const double at = spec.checkpoints[c];
      Snapshot s;
      if (c + 1 == spec.checkpoints.size()) {
        s.time = r.seconds;
        s.iterations = static_cast<std::uint64_t>(r.iterations);
        if (r.status == optimisation::OptimisationResult::Status::kSolved) s.path = r.path;
      } else {
        for (const auto& st : starts) {
          const double when = spec.by_iterations ? static_cast<double>(st.iterations) : st.time;
          if (when > at) break;
          s = st;
        }
        if (!spec.by_iterations) s.time = std::max(s.time, std::min(at, r.seconds));
      }
      snapshots.push_back(std::move(s));
    }
    // The exact referee, as sampling::plan applies it to its paths: a rejected path is no path.
    const collision::PathReferee referee(*world);
    std::vector<kinematics::Configuration> checked;
    bool rejected = false;
    for (Snapshot& s : snapshots) {
      if (s.path.empty()) continue;
      if (s.path != checked) {
        checked = s.path;
        rejected = !referee.reject(s.path).empty();
        rejections += rejected ? 1 : 0;
      }
      if (rejected) s.path.clear();
    }
  }
  if (rejections > 0) {
    // A checker let a path through that FCL's exact re-check refuses: a bug, shown at once.
    std::fprintf(stderr,
                 "\nmultigoal compare: %d path(s) of run %s rejected by the exact re-check\n",
                 rejections, key.id().c_str());
  }

  std::vector<Row> rows;
  const std::vector<kinematics::Configuration>* previous = nullptr;
  double previous_time = 0.0;
  for (std::size_t c = 0; c < spec.checkpoints.size() && c < snapshots.size(); ++c) {
    const Snapshot& s = snapshots[c];
    Row row;
    row.key = key;
    row.goal_count = goals.size();
    row.lower_bound = lower_bound;
    row.lower_bound_all = lower_bound_all;
    row.budget = spec.by_iterations ? "iterations" : "s";
    row.checkpoint = spec.checkpoints[c];
    row.iterations = s.iterations;
    row.elapsed = s.time;
    row.solved = !s.path.empty();
    if (row.solved) {
      row.path_length = kinematics::pathLength(s.path);
      if (previous == nullptr || *previous != s.path) {
        previous_time = executionTime(s.path, loaded.context.model);
        previous = &s.path;
      }
      row.execution_time = previous_time;
      row.goal_rank = ranked[ranked.nearest(s.path.back())].rank;
      row.time_to_first = first;
    }
    rows.push_back(row);
  }
  return rows;
}

}  // namespace multigoal::comparison
