#pragma once
/// \file
/// \brief The goal-set optimiser as an ompl::base::Planner, so that OMPL's tools run it beside
/// the sampling planners on the same ProblemDefinition and GoalSetStates. One optimisation per
/// goal of the GoalSetStates (multi-start); the termination condition is checked between
/// starts, and the progress property "best cost REAL" follows the best feasible length.
/// It lives here, above both families, so that the sampling library does not link the solvers.

#include <ompl/base/Planner.h>

#include "multigoal/optimisation/goal_set_optimiser.h"
#include "multigoal/planners/best_so_far.h"
#include "multigoal/planners/budget.h"

namespace multigoal::planners {

class OptimiserPlanner : public ompl::base::Planner, public RecordsBestSoFar {
 public:
  /// \brief `world` must outlive the planner; the goal must be a GoalSetStates. A time budget
  /// bounds all starts (`options.max_seconds`: no start begins after it; unbounded: every start
  /// runs); with an iteration budget no start begins once the solver iterations summed over the
  /// starts reach it (the budget of a reproducible run).
  OptimiserPlanner(const ompl::base::SpaceInformationPtr& si,
                   std::shared_ptr<const collision::CollisionWorld> world,
                   optimisation::OptimiserOptions options, const Budget& budget);
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;

  const optimisation::OptimisationResult& result() const { return result_; }

  /// \brief The run after each start: seconds since solve() began, the solver iterations so
  /// far, and the best feasible path then (empty: none yet).
  const std::vector<BestSoFar>& record() const override { return starts_; }
  /// \brief The result's seconds, iterations and path (empty: no feasible result).
  const BestSoFar& end() const override { return end_; }

 private:
  std::shared_ptr<const collision::CollisionWorld> world_;
  optimisation::OptimiserOptions options_;
  std::uint64_t max_iterations_;
  optimisation::OptimisationResult result_;
  std::vector<BestSoFar> starts_;
  BestSoFar end_;
  double best_cost_;
};

}  // namespace multigoal::planners
