#include "multigoal/planners/plan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "cubicle_query.h"
#include "multigoal/core/errors.h"
#include "multigoal/kinematics/forward_kinematics.h"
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
  const PlanResult r = plan(problem, plannerId("optimiser-discrete-ceres"),
                            Budget::ofIterations(100000), 1, {20, 40}, options);  // every start
  options.backend = optimisation::Backend::kCeres;
  const auto direct = optimisation::optimiseToGoalSet(*world_, start_, goals_, options);
  ASSERT_EQ(direct.status, optimisation::OptimisationResult::Status::kSolved);
  ASSERT_TRUE(r.solved()) << r.reason;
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
  const PlanResult one =
      plan(problem, plannerId("optimiser-discrete-ceres"), Budget::ofIterations(1), 1, {}, options);
  EXPECT_LT(one.iterations, r.iterations);
  ASSERT_EQ(one.snapshots.size(), 1u);
}

// Budgets are checked where they are made, by one rule.
TEST(Budgets, AreCheckedOnceWithTheirLimits) {
  EXPECT_EQ(Budget::secondsProblem(2.0), "");
  EXPECT_EQ(Budget::secondsProblem(Budget::kMaxSeconds), "");
  for (const double bad : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity(), 2e6}) {
    EXPECT_NE(Budget::secondsProblem(bad), "") << bad;
    EXPECT_THROW(Budget::ofSeconds(bad), InvalidArgument) << bad;
  }
  EXPECT_THROW(Budget::ofIterations(0), InvalidArgument);
  const Budget iterations = Budget::ofIterations(500);
  EXPECT_TRUE(iterations.byIterations());
  EXPECT_EQ(iterations.total(), 500.0);
  EXPECT_FALSE(Budget::ofSeconds(0.5).byIterations());
  EXPECT_EQ(Budget::ofSeconds(0.5).total(), 0.5);
  EXPECT_TRUE(Budget::unbounded().isUnbounded());
  EXPECT_EQ(Budget{}.seconds(), 1.0);
}

// Only the optimiser runs on an unbounded budget (every start).
TEST_F(PlanRoad, AnUnboundedBudgetIsTheOptimisersAlone) {
  const sampling::Problem problem = sampling::makeProblem(world_, start_, goals_);
  EXPECT_THROW(plan(problem, plannerId("RRTConnect*+S"), Budget::unbounded(), 1), InvalidArgument);
  EXPECT_THROW(plan(problem, plannerId("hybrid-discrete"), Budget::unbounded(), 1),
               InvalidArgument);
}

// Every UR model plans: its arm swings 2 rad about the base to a goal pose past a wall that
// blocks the plain swing, the scene scaled to the model's reach. RRTConnect*+S on an iteration
// budget finds a path that starts at the start, ends at a goal configuration of the pose's goal
// set and passes the exact referee.
TEST(EveryUrModel, PlansAroundAWallScaledToItsReach) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  for (const std::string& name : kinematics::knownUrModels()) {
    const kinematics::UrModel model = kinematics::urModel(name);
    const double reach = -model.dh.a2 - model.dh.a3;
    kinematics::Configuration start;
    start << 0, -1.0, 1.6, -2.2, -1.57, 0;
    kinematics::Configuration swung = start;
    swung[0] = 2.0;
    const collision::Tool gripper = collision::tool("gripper");
    const kinematics::Pose goal_pose = kinematics::flangePose(model, swung) * gripper.X_FT;
    // A wall standing radially 1.1 rad into the swing, 0.55-0.95 of the reach out, 0.8 high.
    const double azimuth = M_PI + 1.1;
    collision::SceneObject wall{"wall", collision::Shape::box(0.4 * reach, 0.04, 0.8 * reach),
                                kinematics::Pose::Identity()};
    wall.X_WS.linear() = Eigen::AngleAxisd(azimuth, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    wall.X_WS.translation() << 0.75 * reach * std::cos(azimuth), 0.75 * reach * std::sin(azimuth),
        0.4 * reach;
    collision::Scene scene;
    scene.name = "wall";
    scene.objects = {wall};
    const tasks::Task task =
        tasks::singleQueryTask(name, "gripper", "full", scene, start, {{goal_pose, -1}});
    const tasks::TaskContext context = tasks::loadContext(task);
    const auto world =
        std::make_shared<collision::CollisionWorld>(tasks::collisionWorld(task, context, 0));
    ASSERT_FALSE(world->isMotionValid(start, swung)) << name << ": the wall must block the swing";
    const goalsets::GoalSet goals = tasks::goalSet(task, context, 0).closest(start, 8);
    const auto result = plan(sampling::makeProblem(world, start, goals), plannerId("RRTConnect*+S"),
                             Budget::ofIterations(1500), 1);
    ASSERT_TRUE(result.solved()) << name << ": " << result.reason;
    EXPECT_EQ(result.referee_rejections, 0) << name;
    EXPECT_EQ(result.path.front(), start) << name;
    ASSERT_GE(result.goal_index, 0) << name;
    const auto& reached = goals[static_cast<std::size_t>(result.goal_index)];
    EXPECT_LT((result.path.back() - reached.q).norm(), 1e-9) << name;
  }
}

}  // namespace
}  // namespace multigoal::planners
