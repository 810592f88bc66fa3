#pragma once
/// \file
/// \brief The goal-set optimiser as an ompl::base::Planner, so that OMPL's tools run it beside
/// the sampling planners on the same ProblemDefinition and GoalSetStates. One optimisation per
/// goal of the GoalSetStates (multi-start); the termination condition is checked between
/// starts, and the progress property "best cost REAL" follows the best feasible length.
/// It lives here, above both families, so that the sampling library does not link the solvers.

#include <ompl/base/Planner.h>

#include "multigoal/optimisation/goal_set_optimiser.h"

namespace multigoal::planners {

class OptimiserPlanner : public ompl::base::Planner {
 public:
  /// \brief `world` must outlive the planner; the goal must be a GoalSetStates.
  OptimiserPlanner(const ompl::base::SpaceInformationPtr& si,
                   std::shared_ptr<const collision::CollisionWorld> world,
                   optimisation::OptimiserOptions options);
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;

  const optimisation::OptimisationResult& result() const { return result_; }

 private:
  std::shared_ptr<const collision::CollisionWorld> world_;
  optimisation::OptimiserOptions options_;
  optimisation::OptimisationResult result_;
  double best_cost_;
};

}  // namespace multigoal::planners
