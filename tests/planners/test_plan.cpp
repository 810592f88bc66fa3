#include "multigoal/planners/plan.h"

#include <gtest/gtest.h>

#include "cubicle_query.h"
#include "multigoal/kinematics/path_length.h"

namespace multigoal::planners {
namespace {

using PlanRoad = CubicleQuery;

// The optimiser through the OMPL road gives the path optimiseToGoalSet gives, to the bit,
// with a snapshot per checkpoint and the iteration budget honoured between starts.
TEST_F(PlanRoad, OptimiserMatchesTheDirectCallAndKeepsItsCheckpoints) {
  optimisation::OptimiserOptions options;
  options.setTool(context_.tool);
  const sampling::Problem problem = sampling::makeProblem(world_, start_, goals_);
  sampling::Budget budget;
  budget.iterations = 100000;  // every start runs
  const sampling::PlanResult r =
      plan(problem, plannerId("optimiser-discrete-ceres"), budget, 1, {20, 40}, options);
  options.backend = optimisation::Backend::kCeres;
  const auto direct = optimisation::optimiseToGoalSet(*world_, start_, goals_, options);
  ASSERT_EQ(direct.status, optimisation::OptimisationResult::Status::kSolved);
  ASSERT_EQ(r.status, sampling::PlanResult::Status::kSolved) << r.reason;
  EXPECT_EQ(r.planner, "optimiser-discrete-ceres");
  EXPECT_EQ(r.path, direct.path);
  EXPECT_EQ(r.length, kinematics::pathLength(direct.path));
  EXPECT_EQ(r.iterations, static_cast<std::uint64_t>(direct.iterations));
  EXPECT_EQ(r.referee_rejections, 0);
  EXPECT_EQ(goals_[static_cast<std::size_t>(r.goal_index)].q, r.path.back());
  EXPECT_EQ(r.goal.q, r.path.back());
  // The anytime record: improvements only, finite, the last one the result.
  ASSERT_FALSE(r.progress.empty());
  for (std::size_t i = 1; i < r.progress.size(); ++i) {
    EXPECT_LT(r.progress[i].cost, r.progress[i - 1].cost);
  }
  EXPECT_EQ(r.progress.back().cost, r.length);
  EXPECT_EQ(r.progress.back().rank, r.goal.rank);
  EXPECT_EQ(r.snapshots.back().goal.q, r.path.back());
  ASSERT_EQ(r.snapshots.size(), 3u);  // 20, 40 and the budget
  EXPECT_EQ(r.snapshots[2].path, r.path);
  for (std::size_t i = 0; i + 1 < r.snapshots.size(); ++i) {
    EXPECT_LE(r.snapshots[i].iterations, r.snapshots[i + 1].iterations);
  }
  EXPECT_GE(r.time_to_first_solution, 0.0);

  // A budget below the first start's iterations: one start, then no other begins.
  budget.iterations = 1;
  const sampling::PlanResult one =
      plan(problem, plannerId("optimiser-discrete-ceres"), budget, 1, {}, options);
  EXPECT_LT(one.iterations, r.iterations);
  ASSERT_EQ(one.snapshots.size(), 1u);
}

// The sampling family goes through sampling::plan: the same result as calling it directly.
TEST_F(PlanRoad, SamplingIsSamplingPlan) {
  const sampling::Problem problem = sampling::makeProblem(world_, start_, goals_);
  sampling::Budget budget;
  budget.iterations = 1500;
  const auto a = plan(problem, plannerId("RRTConnect*+S"), budget, 3, {500});
  const auto b = sampling::plan(problem, "RRTConnect*+S", budget, 3, {500});
  EXPECT_EQ(a.path, b.path);
  EXPECT_EQ(a.snapshots.size(), b.snapshots.size());
  EXPECT_EQ(a.iterations, b.iterations);
}

}  // namespace
}  // namespace multigoal::planners
