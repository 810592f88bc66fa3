#include "multigoal/sampling/restarting_rrt_connect.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <limits>

namespace multigoal::sampling {
namespace ob = ompl::base;
namespace og = ompl::geometric;

RestartingRRTConnect::RestartingRRTConnect(const ob::SpaceInformationPtr& si, bool restart)
    : ob::Planner(si, restart ? "MRRTConnect+S" : "RRTConnect+S"),
      restart_(restart),
      best_cost_(std::numeric_limits<double>::infinity()) {
  specs_.recognizedGoal = ob::GOAL_SAMPLEABLE_REGION;
  specs_.optimizingPaths = restart;
  addPlannerProgressProperty("best cost REAL", [this] { return std::to_string(best_cost_); });
  addPlannerProgressProperty("runs INTEGER", [this] { return std::to_string(runs_); });
}

void RestartingRRTConnect::clear() {
  ob::Planner::clear();
  best_cost_ = std::numeric_limits<double>::infinity();
  runs_ = 0;
}

ob::PlannerStatus RestartingRRTConnect::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  std::shared_ptr<og::PathGeometric> best;
  og::PathSimplifier simplifier(si_, pdef_->getGoal());
  do {
    // A fresh problem with the same start and goal, so each run starts from empty trees.
    auto run_pdef = std::make_shared<ob::ProblemDefinition>(si_);
    run_pdef->addStartState(pdef_->getStartState(0));
    run_pdef->setGoal(pdef_->getGoal());
    og::RRTConnect rrt(si_);
    rrt.setProblemDefinition(run_pdef);
    rrt.setup();
    ++runs_;
    if (rrt.solve(ptc) != ob::PlannerStatus::EXACT_SOLUTION) break;
    auto path =
        std::make_shared<og::PathGeometric>(*run_pdef->getSolutionPath()->as<og::PathGeometric>());
    simplifier.shortcutPath(*path);
    simplifier.reduceVertices(*path);
    const double cost = path->length();
    if (cost < best_cost_) {
      best_cost_ = cost;
      best = path;
      if (const auto& callback = pdef_->getIntermediateSolutionCallback()) {
        std::vector<const ob::State*> states(path->getStates().begin(), path->getStates().end());
        callback(this, states, ob::Cost(cost));
      }
    }
  } while (restart_ && !ptc);
  if (!best) return ob::PlannerStatus::TIMEOUT;
  pdef_->addSolutionPath(best, false, 0.0, getName());
  return ob::PlannerStatus::EXACT_SOLUTION;
}

}  // namespace multigoal::sampling
