#include "multigoal/planners/optimiser_planner.h"

#include <ompl/geometric/PathGeometric.h>
#include <limits>

#include "multigoal/planners/registry.h"
#include "multigoal/sampling/ompl_adapters.h"

namespace multigoal::planners {

using sampling::fromConfiguration;
using sampling::GoalSetStates;
using sampling::toConfiguration;
namespace ob = ompl::base;

OptimiserPlanner::OptimiserPlanner(const ob::SpaceInformationPtr& si,
                                   std::shared_ptr<const collision::CollisionWorld> world,
                                   optimisation::OptimiserOptions options, const Budget& budget)
    : ob::Planner(si, optimiserName(options.mode, options.backend)),
      world_(std::move(world)),
      options_(std::move(options)),
      max_iterations_(budget.iterations()),
      best_cost_(std::numeric_limits<double>::infinity()) {
  options_.max_seconds =
      budget.byIterations() ? std::numeric_limits<double>::infinity() : budget.seconds();
  specs_.recognizedGoal = ob::GOAL_STATES;
  specs_.optimizingPaths = true;
  addPlannerProgressProperty("best cost REAL", [this] { return std::to_string(best_cost_); });
}

void OptimiserPlanner::clear() {
  ob::Planner::clear();
  result_ = {};
  starts_.clear();
  end_ = {};
  best_cost_ = std::numeric_limits<double>::infinity();
}

ob::PlannerStatus OptimiserPlanner::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  const auto* goal = dynamic_cast<const GoalSetStates*>(pdef_->getGoal().get());
  if (goal == nullptr) return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
  starts_.clear();
  end_ = {};
  best_cost_ = std::numeric_limits<double>::infinity();
  const ob::State* start = pis_.nextStart();
  if (start == nullptr) return ob::PlannerStatus::INVALID_START;
  result_ = optimisation::optimiseToGoalSet(
      *world_, toConfiguration(start), goal->goalSet(), options_,
      [&](const optimisation::OptimisationResult& so_far) {
        BestSoFar after;
        after.time = so_far.progress.empty() ? 0.0 : so_far.progress.back().first;
        after.iterations = static_cast<std::uint64_t>(so_far.iterations);
        // The result so far is the best over the starts: a new one is an improvement, told
        // through OMPL's intermediate-solution callback (after the start is recorded, so that
        // record().back() is the start that found it) as the sampling planners tell theirs.
        const bool improved = so_far.status == optimisation::OptimisationResult::Status::kSolved &&
                              so_far.length < best_cost_;
        if (so_far.status == optimisation::OptimisationResult::Status::kSolved) {
          best_cost_ = so_far.length;
          after.path = so_far.path;
        }
        starts_.push_back(std::move(after));
        if (improved && pdef_->getIntermediateSolutionCallback()) {
          sampling::reportIntermediateSolution(
              *this, *pdef_, *sampling::geometricPath(si_, so_far.path), best_cost_);
        }
        return !ptc() && (max_iterations_ == 0 ||
                          static_cast<std::uint64_t>(so_far.iterations) < max_iterations_);
      });
  end_ = {result_.seconds, static_cast<std::uint64_t>(result_.iterations), {}};
  if (result_.status != optimisation::OptimisationResult::Status::kSolved) {
    return ob::PlannerStatus::TIMEOUT;
  }
  end_.path = result_.path;
  pdef_->addSolutionPath(sampling::geometricPath(si_, result_.path), false, 0.0, getName());
  return ob::PlannerStatus::EXACT_SOLUTION;
}

}  // namespace multigoal::planners
