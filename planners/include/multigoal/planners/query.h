#pragma once
/// \file
/// \brief The one query builder: a task's query made ready for a planning run. `plan`,
/// `optimise`, `compare`, Python and the benchmarks all build a run's world, start check and
/// goals here, so that the same inputs pick the same goals and seed the planner the same way
/// everywhere: `multigoal plan` with a sweep row's task, query, planner, selection, N and seed
/// repeats that row's run.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "multigoal/collision/collision_world.h"
#include "multigoal/goalsets/goal_set.h"
#include "multigoal/optimisation/goal_set_optimiser.h"
#include "multigoal/tasks/task.h"

namespace multigoal::planners {

/// \brief Which goal configurations a run is handed: `count` of them chosen by `select` (closest
/// to the start, or at random with the run's seed) from the pool, which is every goal
/// configuration of the query, or with `collision_free` only those valid in the query's world
/// (by the run's checker).
struct GoalChoice {
  goalsets::Selection select = goalsets::Selection::kClosest;
  goalsets::GoalCount count{32};
  std::uint64_t seed = 1;
  bool collision_free = true;
};

/// \brief The seed of the run with `seed` on query `query`: it draws the random goals and seeds
/// the planner. Mixed from both (core::mixSeeds), so that the queries of one seed draw
/// independently, and the planners of one query and seed draw the same goals.
std::uint64_t runSeed(std::uint64_t seed, std::size_t query);

/// \brief A query ready to plan: its world with the run's checker, the start (checked), the
/// pool the goals were chosen from, the pool ranked from the start (the goal rank a path is
/// reported with), the run's goals, the run's seed and the optimiser's options the task
/// implies (its tool, the region's free axis).
struct PreparedQuery {
  std::size_t index = 0;
  std::shared_ptr<const collision::CollisionWorld> world;
  kinematics::Configuration start;
  goalsets::GoalSet pool;
  goalsets::GoalSet ranked;
  goalsets::GoalSet goals;
  std::uint64_t seed = 1;
  optimisation::OptimiserOptions optimiser;
  /// \brief "" when the start is valid, else collision::startProblem's words.
  std::string start_problem;
  /// \brief Why the pool is empty ("" when it is not): the goal poses out of reach within the
  /// profile, or every goal configuration in contact, with the contacts of the closest three
  /// as `check` words them ("closest goals in contact: gripper_finger_left - shelf_wall_1; ...").
  std::string no_goals;
};

/// \brief Query `query` of `task` prepared for a run. Throws InvalidArgument for a query index
/// out of range. A start the world finds invalid is no error here: `start_problem` says why,
/// for the caller to report in its own terms (plan() refuses such a query); nor is an empty
/// pool (a run on it fails at every checkpoint without planning).
PreparedQuery prepareQuery(const tasks::Task& task, const tasks::TaskContext& context,
                           std::size_t query, const GoalChoice& choice,
                           collision::CollisionWorld::Checker checker);

}  // namespace multigoal::planners
