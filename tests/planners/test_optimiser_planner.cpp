#include "multigoal/planners/optimiser_planner.h"

#include <gtest/gtest.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "multigoal/sampling/ompl_adapters.h"
#include "multigoal/tasks/task.h"

namespace multigoal::planners {

using sampling::makeProblem;
using sampling::Problem;
using sampling::toConfiguration;
namespace {

TEST(OptimiserPlanner, RunsThroughOmplOnTheSameProblemAndReportsItsBestCost) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const tasks::Task cubicle = tasks::task("cubicle");
  const tasks::TaskContext context = tasks::loadContext(cubicle);
  auto world =
      std::make_shared<collision::CollisionWorld>(tasks::collisionWorld(cubicle, context, 12));
  const auto& start = cubicle.queries[12].start;
  const auto goals = tasks::goalSet(cubicle, context, 12).closest(start, 3);
  const Problem problem = makeProblem(world, start, goals);

  optimisation::OptimiserOptions options;
  options.backend = optimisation::Backend::kCeres;
  options.setTool(context.tool);
  auto planner =
      std::make_shared<OptimiserPlanner>(problem.si, world, options, Budget::unbounded());
  planner->setProblemDefinition(problem.pdef);
  planner->setup();
  ASSERT_EQ(planner->solve(ompl::base::plannerNonTerminatingCondition()),
            ompl::base::PlannerStatus::EXACT_SOLUTION);
  const auto& r = planner->result();
  EXPECT_EQ(r.starts, 3);
  ASSERT_EQ(r.status, optimisation::OptimisationResult::Status::kSolved) << r.stop_reason;
  EXPECT_EQ(optimisation::recheck(*world, r.path), "");
  // The solution OMPL holds is the optimiser's path; the progress property reports its length.
  auto* path = problem.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
  EXPECT_NEAR(path->length(), r.length, 1e-9);
  EXPECT_EQ(toConfiguration(path->getStates().back()), r.goal.q);
  EXPECT_NEAR(std::stod(planner->getPlannerProgressProperties().at("best cost REAL")()), r.length,
              1e-5);

  // The termination condition is checked between starts.
  problem.pdef->clearSolutionPaths();
  auto once = std::make_shared<OptimiserPlanner>(problem.si, world, options, Budget::unbounded());
  once->setProblemDefinition(problem.pdef);
  once->setup();
  int polls = 0;
  once->solve(ompl::base::PlannerTerminationCondition([&] { return ++polls > 0; }));
  EXPECT_EQ(once->result().starts, 1);
}

}  // namespace
}  // namespace multigoal::planners
