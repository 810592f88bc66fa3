#pragma once
/// \file
/// \brief One planning run by any registered planner, of either family, on one query: the one
/// road of `plan`, `optimise`, the comparison's runs, Python and the benchmarks. Every planner is
/// made by the registry as an ompl::base::Planner and solved on the problem's
/// ProblemDefinition; every path is re-checked by the exact referee before it is reported.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "multigoal/optimisation/goal_set_optimiser.h"
#include "multigoal/planners/budget.h"
#include "multigoal/planners/plan_result.h"
#include "multigoal/planners/query.h"
#include "multigoal/planners/registry.h"
#include "multigoal/sampling/ompl_adapters.h"

namespace multigoal::planners {

/// \brief Runs `id` on `query` (its goals, world and seed) within `budget`: plan() below on
/// the query's problem with the query's optimiser options, or `optimiser` where given (the
/// `optimise` command's constraints and distances; the tool and free axis stay the query's).
/// Throws InvalidArgument for a query whose start is invalid. A query without goals fails at
/// every checkpoint without planning (reason "no goal configuration").
PlanResult plan(const PreparedQuery& query, const PlannerId& id, const Budget& budget,
                const std::vector<double>& checkpoints = {},
                const optimisation::OptimiserOptions* optimiser = nullptr,
                optimisation::OptimisationResult* optimiser_result = nullptr);

/// \brief Runs `id` on `problem` within `budget`, seeded by `seed`. With `checkpoints` (in the
/// budget's unit, each below the budget) the best path at each is kept in `snapshots`, from the
/// one run. The sampling family: one solve() per checkpoint, each continuing the last (OMPL's
/// planners and RRTConnect* keep their trees). The optimiser: OptimiserPlanner with
/// `optimiser` (tool, free axis; its mode and backend are `id`'s), one start per goal nearest
/// first (in the discrete mode skipping goals the lower bound rules out); a time budget bounds
/// all starts (no start begins after it), an iteration budget the solver iterations summed over
/// the starts. The hybrid (HybridPlanner): the budget split between its sampling planner and
/// its optimiser. Every family's anytime record is what the planner tells OMPL's
/// intermediate-solution callback. Only the optimiser takes an unbounded budget; with
/// `optimiser_result` its OptimisationResult (starts, cost, stop reason) is put there (the path
/// to report is the PlanResult's, which the referee passed). The first run sends OMPL's messages
/// to stderr at warning level, unless the program has installed its own OMPL output handler or
/// set another level before it.
PlanResult plan(const sampling::Problem& problem, const PlannerId& id, const Budget& budget,
                std::uint64_t seed, const std::vector<double>& checkpoints = {},
                const optimisation::OptimiserOptions& optimiser = {},
                optimisation::OptimisationResult* optimiser_result = nullptr);

/// \brief Where a run with `checkpoints` is looked at: the checkpoints inside the budget (in
/// its unit), ascending, then the whole budget. Every family's run keeps one snapshot each.
std::vector<double> budgetMarks(const Budget& budget, const std::vector<double>& checkpoints);

/// \brief A run's time to its first solution: the planner's own clock of it when it keeps one
/// (the progress property "time to first solution REAL": RRTConnect*'s, found before its
/// short-cuts; the hybrid's, its sampling planner's), else the first path told (`progress`),
/// else -1.
double timeToFirstSolution(const ompl::base::Planner& planner,
                           const std::vector<PlanResult::Progress>& progress);

/// \brief The exact referee (collision::PathReferee) over a result, each distinct path once:
/// a checkpoint's rejected path becomes no path; a rejected solved result becomes kNoPath with
/// the referee's reason. Counts the rejections in `referee_rejections`.
void refereeResult(const collision::CollisionWorld& world, PlanResult& result);

/// \brief Whether RRTConnect* (seeded, no short-cutting, stopping at its first path) finds any
/// path from `start` to one of the collision-free configurations of `goals` within
/// `iterations`, with the world's checker: a task generator's check, not a planning run.
bool reachable(const collision::CollisionWorld& world, const kinematics::Configuration& start,
               const goalsets::GoalSet& goals, std::uint64_t iterations, std::uint64_t seed = 1);

/// \brief reachable() with the sphere checker and `iterations`, as a task generator's check,
/// and its description ("cuts kept when RRTConnect* reaches them within N iterations").
struct Reachability {
  std::function<bool(const collision::CollisionWorld&, const kinematics::Configuration&,
                     const goalsets::GoalSet&)>
      test;
  std::string description;
};
Reachability reachabilityWithin(std::uint64_t iterations);

}  // namespace multigoal::planners
