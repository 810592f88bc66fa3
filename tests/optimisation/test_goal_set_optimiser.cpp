#include "multigoal/optimisation/goal_set_optimiser.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <limits>

#include "multigoal/core/errors.h"
#include "multigoal/core/random.h"
#include "multigoal/kinematics/forward_kinematics.h"
#include "multigoal/kinematics/pose.h"
#include "multigoal/tasks/task.h"
#include "problems_near_obstacles.h"

namespace multigoal::optimisation {
namespace {

class Optimiser : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    cubicle_ = std::make_unique<tasks::Task>(tasks::task("cubicle"));
    cubicle_context_ = std::make_unique<tasks::TaskContext>(tasks::loadContext(*cubicle_));
    vine_ = std::make_unique<tasks::Task>(tasks::task("vine"));
    vine_context_ = std::make_unique<tasks::TaskContext>(tasks::loadContext(*vine_));
  }
  static collision::CollisionWorld emptyWorld() {
    return collision::CollisionWorld(cubicle_context_->model, cubicle_context_->geometry,
                                     collision::Scene{}, cubicle_context_->limits);
  }
  // For emptyWorld(): no distance field to build and no self-collision term, so that every
  // start is the smoothness problem alone.
  static OptimiserOptions freeSpaceOptions() {
    OptimiserOptions options;
    options.problem.self_weight = 0.0;
    options.use_distance_field = false;
    return options;
  }
  // Cubicle query 1 to its closest goal in free space with smoothness only: a convex problem
  // whose optimum is the straight line; the guess bent off it by 0.1 rad.
  static TrajectoryProblem convexProblem(Eigen::VectorXd& x0) {
    const auto& start = cubicle_->queries[1].start;
    const auto goal = tasks::goalSet(*cubicle_, *cubicle_context_, 1).closest(start, 1)[0].q;
    ProblemOptions options;
    options.waypoints = 8;
    options.self_weight = 0.0;
    TrajectoryProblem p(emptyWorld(), start, goal, options);
    x0 = p.initialGuess();
    for (Eigen::Index i = 0; i < x0.size(); ++i) x0[i] += 0.1 * std::cos(static_cast<double>(i));
    return p;
  }
  static std::unique_ptr<tasks::Task> cubicle_, vine_;
  static std::unique_ptr<tasks::TaskContext> cubicle_context_, vine_context_;
};
std::unique_ptr<tasks::Task> Optimiser::cubicle_, Optimiser::vine_;
std::unique_ptr<tasks::TaskContext> Optimiser::cubicle_context_, Optimiser::vine_context_;

Eigen::VectorXd numericGradient(const TrajectoryProblem& p, const Eigen::VectorXd& x, double h) {
  Eigen::VectorXd g(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    Eigen::VectorXd a = x, b = x;
    a[i] += h;
    b[i] -= h;
    g[i] = (p.cost(a, nullptr) - p.cost(b, nullptr)) / (2 * h);
  }
  return g;
}

TEST_F(Optimiser, CostGradientsAgreeWithFiniteDifferences) {
  // Short valid trajectories near the shelf, inside the cost's range (epsilon 0.1 m) but clear
  // of contact: penetration depth is not smooth (its witness features jump), clearance is.
  const auto world = tasks::collisionWorld(*cubicle_, *cubicle_context_, 0);
  Random rng(4);
  int trials = 0, self_compared = 0, self_close = 0;
  while (trials < 6) {
    Configuration a, b;
    for (int j = 0; j < 6; ++j) a[j] = rng.uniform(-M_PI, M_PI);
    for (int j = 0; j < 6; ++j) b[j] = a[j] + rng.uniform(-0.2, 0.2);
    collision::CollisionWorld unpadded = world;
    unpadded.setPadding(0.0);
    if (!unpadded.isMotionValid(a, b) || !unpadded.isValid(a)) continue;
    ProblemOptions options;
    options.waypoints = 6;
    options.epsilon = 0.1;
    options.self_weight = 0.0;  // the world term first
    const TrajectoryProblem world_only(world, a, b, options);
    const Eigen::VectorXd x = world_only.initialGuess();
    if (!(world_only.obstacles(x, nullptr) > 0.0)) continue;  // the term must be exercised
    ++trials;
    Eigen::VectorXd g;
    world_only.cost(x, &g);
    // Smoothness alone is a quadratic: exact.
    Eigen::VectorXd gs = Eigen::VectorXd::Zero(x.size());
    world_only.smoothness(x, &gs);
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      Eigen::VectorXd xa = x, xb = x;
      xa[i] += 1e-6;
      xb[i] -= 1e-6;
      EXPECT_NEAR(gs[i],
                  (world_only.smoothness(xa, nullptr) - world_only.smoothness(xb, nullptr)) / 2e-6,
                  1e-6);
    }
    // World distances from FCL are smooth to about 1e-6 m here: a 1e-4 step.
    const Eigen::VectorXd numeric = numericGradient(world_only, x, 1e-4);
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      EXPECT_NEAR(g[i], numeric[i], 2e-2 * std::max(1.0, std::abs(numeric[i]))) << "variable " << i;
    }
    // The self-collision term: FCL's distances between the robot's own cylinders, capsules and
    // boxes jitter by up to about 1e-5 m, so a 1e-3 step and a statistical check.
    options.self_weight = 20.0;
    options.obstacle_weight = 0.0;
    const TrajectoryProblem self_only(world, a, b, options);
    Eigen::VectorXd gc;
    self_only.cost(x, &gc);
    const Eigen::VectorXd numeric_self = numericGradient(self_only, x, 1e-3);
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      self_close +=
          std::abs(gc[i] - numeric_self[i]) < 0.1 * std::max(1.0, std::abs(numeric_self[i])) ? 1
                                                                                             : 0;
      ++self_compared;
    }
  }
  EXPECT_GE(self_close, self_compared * 9 / 10) << self_close << " of " << self_compared;
}

TEST_F(Optimiser, GoalConstraintJacobianAgreesWithFiniteDifferences) {
  const auto world = emptyWorld();
  const auto& start = cubicle_->queries[2].start;
  const auto goals = tasks::goalSet(*cubicle_, *cubicle_context_, 2);
  for (bool region : {false, true}) {
    GoalPoseConstraint c;
    c.X_FT = cubicle_context_->tool.X_FT;
    c.X_WT = goals.flangePoses()[0] * c.X_FT;
    if (region) c.free_axis_W = c.X_WT.linear().col(1);
    ProblemOptions options;
    options.waypoints = 5;
    const TrajectoryProblem p(world, start, c, goals[0].q, options);
    ASSERT_EQ(p.equalityCount(), region ? 5 : 6);
    Eigen::VectorXd x = p.initialGuess();
    Eigen::VectorXd values;
    std::vector<Eigen::Triplet<double>> jac;
    p.constraints(x, values, &jac);
    // At the goal configuration every equality holds.
    EXPECT_LT(values.tail(p.equalityCount()).cwiseAbs().maxCoeff(), 1e-9);
    x.tail(6) += Eigen::VectorXd::Constant(6, 0.1);
    p.constraints(x, values, &jac);
    for (const auto& t : jac) {
      if (t.row() < p.inequalityCount()) continue;
      Eigen::VectorXd a = x, b = x, va, vb;
      a[t.col()] += 1e-6;
      b[t.col()] -= 1e-6;
      p.constraints(a, va, nullptr);
      p.constraints(b, vb, nullptr);
      EXPECT_NEAR(t.value(), (va[t.row()] - vb[t.row()]) / 2e-6, 1e-6);
    }
  }
}

TEST_F(Optimiser, InFreeSpaceTheOptimumToOneGoalIsTheStraightLine) {
  const auto world = emptyWorld();
  const auto& start = cubicle_->queries[0].start;
  const auto goal = tasks::goalSet(*cubicle_, *cubicle_context_, 0).closest(start, 1)[0].q;
  ProblemOptions options;
  options.waypoints = 10;
  options.self_weight = 0.0;  // free space: no obstacles and no self-collision term
  const TrajectoryProblem p(world, start, goal, options);
  // Start from a bent guess: the solver must straighten it.
  Eigen::VectorXd x0 = p.initialGuess();
  for (Eigen::Index i = 0; i < x0.size(); ++i) x0[i] += 0.2 * std::sin(static_cast<double>(i));
  SolverOptions so;
  so.tolerance = 1e-8;
  so.max_iterations = 500;
  const SolveResult r = solveIpopt(p, x0, so);
  EXPECT_TRUE(r.converged) << r.describe();
  const Eigen::VectorXd line = p.initialGuess();
  EXPECT_LT((r.x - line).cwiseAbs().maxCoeff(), 1e-4);
}

TEST_F(Optimiser, EveryBackendReachesTheSameOptimum) {
  Eigen::VectorXd x0;
  const TrajectoryProblem p = convexProblem(x0);
  SolverOptions so;
  so.max_iterations = 500;
  so.tolerance = 1e-8;
  const double optimum = p.cost(p.initialGuess(), nullptr);  // the straight line
  for (Backend b :
       {Backend::kIpopt, Backend::kNloptSlsqp, Backend::kNloptAuglag, Backend::kCeres}) {
    const SolveResult r = solve(b, p, x0, so);
    EXPECT_NEAR(r.cost, optimum, 1e-4 * std::max(1.0, optimum))
        << toString(b) << ": " << r.describe();
    EXPECT_LT((r.x - p.initialGuess()).cwiseAbs().maxCoeff(), 1e-3) << toString(b);
  }
}

// With the banded Hessian Ipopt takes Newton steps: on this quadratic it needs a handful of
// iterations where its L-BFGS approximation needs several times as many, to the same optimum.
TEST_F(Optimiser, IpoptWithTheBandedHessianTakesNewtonSteps) {
  Eigen::VectorXd x0;
  const TrajectoryProblem p = convexProblem(x0);
  SolverOptions so;
  so.max_iterations = 500;
  so.tolerance = 1e-8;
  const SolveResult newton = solveIpopt(p, x0, so);
  so.hessian = HessianApproximation::kLimitedMemory;
  const SolveResult quasi = solveIpopt(p, x0, so);
  EXPECT_TRUE(newton.converged) << newton.describe();
  EXPECT_TRUE(quasi.converged) << quasi.describe();
  EXPECT_LE(newton.iterations, 12);
  EXPECT_GE(quasi.iterations, 2 * newton.iterations) << newton.iterations;
  EXPECT_GE(newton.evaluations, newton.iterations);
  EXPECT_LT((newton.x - quasi.x).cwiseAbs().maxCoeff(), 1e-3);
}

// One contract for every backend: on_iterate sees iterates whose costs it can trust (the
// problem's own cost at that x), returning false stops the solver with the same reason, and
// a run to the tolerance says converged.
TEST_F(Optimiser, EveryBackendReportsIteratesAndStopsWhenAsked) {
  Eigen::VectorXd x0;
  const TrajectoryProblem p = convexProblem(x0);
  for (Backend b :
       {Backend::kIpopt, Backend::kNloptSlsqp, Backend::kNloptAuglag, Backend::kCeres}) {
    SolverOptions so;
    so.max_iterations = 500;
    so.tolerance = 1e-8;
    int seen = 0;
    double worst_error = 0.0;
    so.on_iterate = [&](const Eigen::VectorXd& x, double cost) {
      ++seen;
      worst_error = std::max(worst_error, std::abs(cost - p.cost(x, nullptr)));
      return true;
    };
    const SolveResult full = solve(b, p, x0, so);
    EXPECT_EQ(full.reason, StopReason::kConverged) << toString(b) << ": " << full.describe();
    EXPECT_TRUE(full.converged) << toString(b);
    EXPECT_GE(seen, 2) << toString(b);
    EXPECT_LT(worst_error, 1e-9 * std::max(1.0, p.cost(x0, nullptr))) << toString(b);
    int calls = 0;
    so.on_iterate = [&](const Eigen::VectorXd&, double) { return ++calls < 2; };
    const SolveResult stopped = solve(b, p, x0, so);
    EXPECT_EQ(stopped.reason, StopReason::kStoppedByCaller)
        << toString(b) << ": " << stopped.describe();
    EXPECT_EQ(calls, 2) << toString(b);
    EXPECT_FALSE(stopped.converged) << toString(b);
    so.on_iterate = nullptr;
    so.max_iterations = 2;
    const SolveResult capped = solve(b, p, x0, so);
    EXPECT_EQ(capped.reason, StopReason::kIterationLimit)
        << toString(b) << ": " << capped.describe();
  }
}

TEST_F(Optimiser, ResultsArePassedOnlyAfterADenseRecheck) {
  // Whatever the solver makes of a cubicle query, a returned path passes the collision
  // module's re-check and ends at its goal; otherwise the status says no feasible result, and
  // why.
  const std::size_t k = 5;
  const auto world = tasks::collisionWorld(*cubicle_, *cubicle_context_, k);
  const auto& start = cubicle_->queries[k].start;
  const auto goals = tasks::goalSet(*cubicle_, *cubicle_context_, k).closest(start, 2);
  OptimiserOptions options;
  options.solver.max_iterations = 50;
  options.prune_by_bound = false;  // both starts run, whatever the first finds
  const auto r = optimiseToGoalSet(world, start, goals, options);
  EXPECT_EQ(r.starts, 2);
  if (r.status == OptimisationResult::Status::kSolved) {
    EXPECT_EQ(recheck(world, r.path), "");
    EXPECT_EQ(r.path.front(), start);
    EXPECT_EQ(r.path.back(), r.goal.q);
    EXPECT_GE(r.feasible_starts, 1);
  } else {
    EXPECT_EQ(r.feasible_starts, 0);
    EXPECT_NE(r.stop_reason.find("re-check"), std::string::npos) << r.stop_reason;
  }
}

// With the scene's distance field (the optimiser's default) the cost's gradient is that of
// the interpolated field: exact within a grid cell, so a small step agrees almost everywhere.
TEST_F(Optimiser, FieldCostGradientsAgreeWithFiniteDifferences) {
  const auto world = tasks::collisionWorld(*cubicle_, *cubicle_context_, 0);
  const auto field = std::make_shared<collision::DistanceField>(collision::distanceField(world));
  int compared = 0, close = 0;
  for (const TrajectoryProblem& p : problemsNearObstacles(world, field, 6, 6)) {
    const Eigen::VectorXd x = p.initialGuess();
    Eigen::VectorXd g;
    p.cost(x, &g);
    const Eigen::VectorXd numeric = numericGradient(p, x, 1e-7);
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      ++compared;
      close += std::abs(g[i] - numeric[i]) < 1e-3 * std::max(1.0, std::abs(numeric[i])) ? 1 : 0;
    }
  }
  EXPECT_GE(close, compared * 95 / 100) << close << " of " << compared;
}

// Clear of contact, a body's clearance from its covering balls in the field is conservative:
// never more than the interpolation error (5 mm, test_distance_field) above FCL's exact
// distance, and at most the balls' bulge (3 cm here) below it.
TEST_F(Optimiser, FieldClearancesBoundTheExactOnes) {
  const auto world = tasks::collisionWorld(*cubicle_, *cubicle_context_, 3);
  const auto& start = cubicle_->queries[3].start;
  const auto goal = tasks::goalSet(*cubicle_, *cubicle_context_, 3).closest(start, 1)[0].q;
  ProblemOptions exact_options;
  exact_options.waypoints = 12;
  ProblemOptions field_options = exact_options;
  field_options.field = std::make_shared<collision::DistanceField>(collision::distanceField(world));
  const TrajectoryProblem exact(world, start, goal, exact_options);
  const TrajectoryProblem fielded(world, start, goal, field_options);
  Eigen::VectorXd ve, vf;
  const Eigen::VectorXd x = exact.initialGuess();
  exact.constraints(x, ve, nullptr);
  fielded.constraints(x, vf, nullptr);
  const int rows = exact.inequalityCount() - exact.segments();  // the clearance rows
  int near = 0;
  for (int r = 0; r < rows; ++r) {
    // Beyond the field's band, or in penetration (where depths differ by definition: FCL's is
    // the body's, the field's the point's inside the object).
    if (ve[r] > 0.1 || ve[r] < 0.0) continue;
    ++near;
    EXPECT_LT(vf[r], ve[r] + 5e-3) << "row " << r;
    EXPECT_GT(vf[r], ve[r] - 3e-2) << "row " << r;
  }
  EXPECT_GT(near, 20);
}

// The cases: a cubicle query and a vine cut solved collision-free from their closest
// goals, on iteration budgets.
TEST_F(Optimiser, SolvesACubicleQuery) {
  const std::size_t k = 12;
  const auto world = tasks::collisionWorld(*cubicle_, *cubicle_context_, k);
  const auto& start = cubicle_->queries[k].start;
  const auto goals = tasks::goalSet(*cubicle_, *cubicle_context_, k).closest(start, 4);
  OptimiserOptions options;
  options.setTool(cubicle_context_->tool);
  options.prune_by_bound = false;  // every start solved, to count the feasible ones
  const auto r = optimiseToGoalSet(world, start, goals, options);
  ASSERT_EQ(r.status, OptimisationResult::Status::kSolved) << r.stop_reason;
  EXPECT_EQ(recheck(world, r.path), "");
  EXPECT_EQ(r.path.front(), start);
  EXPECT_EQ(r.path.back(), r.goal.q);
  EXPECT_GE(r.feasible_starts, 2);
}

// Vine cuts: the eight spread over the task, each from its 2 closest goals; a local method
// solves some of them (the cutter among canes: 5 of these 8 with 8 goals in bench_optimiser),
// and what it returns passes the re-check.
TEST_F(Optimiser, SolvesVineCuts) {
  int solved = 0;
  for (std::size_t i = 0; i < 8; ++i) {
    const std::size_t k = i * vine_->queries.size() / 8;
    const auto world = tasks::collisionWorld(*vine_, *vine_context_, k);
    const auto& query = vine_->queries[k];
    const auto goals = tasks::goalSet(*vine_, *vine_context_, k).closest(query.start, 2);
    OptimiserOptions options;
    options.setTool(vine_context_->tool);
    options.solver.max_iterations = 50;
    const auto r = optimiseToGoalSet(world, query.start, goals, options);
    if (r.status != OptimisationResult::Status::kSolved) continue;
    ++solved;
    EXPECT_EQ(recheck(world, r.path), "") << "cut " << k;
    EXPECT_EQ(r.path.back(), r.goal.q);
  }
  std::printf("vine: %d of 8 cuts solved from their 2 closest goals\n", solved);
  EXPECT_GE(solved, 1);
}

// Multi-start over the 32 closest goals keeps the best result, so it is never longer than
// the closest goal's alone; skipping the starts the lower bound rules out changes nothing but
// the work.
TEST_F(Optimiser, ThirtyTwoGoalsAreNoWorseThanTheClosestOne) {
  const std::size_t k = 12;
  const auto world = tasks::collisionWorld(*cubicle_, *cubicle_context_, k);
  const auto& start = cubicle_->queries[k].start;
  const auto all = tasks::goalSet(*cubicle_, *cubicle_context_, k);
  OptimiserOptions options;
  options.setTool(cubicle_context_->tool);
  options.solver.max_iterations = 30;
  options.prune_by_bound = false;
  const auto one = optimiseToGoalSet(world, start, all.closest(start, 1), options);
  const auto many = optimiseToGoalSet(world, start, all.closest(start, 32), options);
  ASSERT_EQ(one.status, OptimisationResult::Status::kSolved) << one.stop_reason;
  ASSERT_EQ(many.status, OptimisationResult::Status::kSolved) << many.stop_reason;
  EXPECT_EQ(many.starts - many.via_starts, 32);  // one own start per goal
  EXPECT_GT(many.feasible_starts, 1);
  EXPECT_LE(many.length, one.length + 1e-12);
  options.prune_by_bound = true;
  const auto pruned = optimiseToGoalSet(world, start, all.closest(start, 32), options);
  EXPECT_LT(pruned.starts, 32);
  EXPECT_LT(pruned.iterations, many.iterations);
  EXPECT_NEAR(pruned.length, many.length, 1e-9);
  EXPECT_EQ(pruned.goal.rank, many.goal.rank);
}

TEST_F(Optimiser, NoStartBeginsAfterTheTimeBudget) {
  const auto world = tasks::collisionWorld(*cubicle_, *cubicle_context_, 12);
  const auto& start = cubicle_->queries[12].start;
  OptimiserOptions options;
  options.max_seconds = 0.0;
  const auto r = optimiseToGoalSet(
      world, start, tasks::goalSet(*cubicle_, *cubicle_context_, 12).closest(start, 4), options);
  EXPECT_EQ(r.starts, 0);
  EXPECT_EQ(r.status, OptimisationResult::Status::kNoFeasibleResult);
  EXPECT_EQ(r.stop_reason, "time budget");
}

// In free space the nearest goal's start ends on the straight line to it, no longer than the
// straight line to any other goal: with the bound every later start is skipped, and the
// result is the same path either way.
TEST_F(Optimiser, StartsThatCannotBeatTheBestAreSkipped) {
  const auto& start = cubicle_->queries[1].start;
  const auto goals = tasks::goalSet(*cubicle_, *cubicle_context_, 1).closest(start, 4);
  OptimiserOptions options = freeSpaceOptions();
  const auto pruned = optimiseToGoalSet(emptyWorld(), start, goals, options);
  options.prune_by_bound = false;
  const auto all = optimiseToGoalSet(emptyWorld(), start, goals, options);
  ASSERT_EQ(pruned.status, OptimisationResult::Status::kSolved) << pruned.stop_reason;
  ASSERT_EQ(all.status, OptimisationResult::Status::kSolved) << all.stop_reason;
  EXPECT_EQ(pruned.starts, 1);
  EXPECT_EQ(all.starts, 4);
  EXPECT_EQ(pruned.path, all.path);
  EXPECT_EQ(pruned.goal.rank, 1);
  // The continuous mode's end slides: the bound does not hold and nothing is skipped.
  options.prune_by_bound = true;
  options.mode = GoalMode::kContinuous;
  EXPECT_EQ(optimiseToGoalSet(emptyWorld(), start, goals, options).starts, 4);
}

// A goal set may hold one configuration twice (two IK branches meeting at a singularity, a
// goal repeated): it is one own start, the first copy's, and the run is the run without the
// copy. Four goals in free space, every start solved (no start is skipped by the bound).
TEST_F(Optimiser, AGoalConfigurationGivenTwiceIsOneStart) {
  const auto& start = cubicle_->queries[1].start;
  const auto four = tasks::goalSet(*cubicle_, *cubicle_context_, 1).closest(start, 4);
  OptimiserOptions options = freeSpaceOptions();
  options.prune_by_bound = false;
  const auto once = optimiseToGoalSet(emptyWorld(), start, four, options);
  ASSERT_EQ(once.status, OptimisationResult::Status::kSolved) << once.stop_reason;
  std::vector<goalsets::GoalConfiguration> listed(four.begin(), four.end());
  listed.push_back(four[2]);
  listed.insert(listed.begin(), four[3]);  // before its first copy, which is then index 4
  const goalsets::GoalSet six(listed, four.flangePoses());
  const auto twice = optimiseToGoalSet(emptyWorld(), start, six, options);
  ASSERT_EQ(twice.status, OptimisationResult::Status::kSolved) << twice.stop_reason;
  EXPECT_EQ(once.starts, 4);
  EXPECT_EQ(twice.starts, 4);
  // The same goals in the same order (index g of `four` is g + 1 of `six`).
  ASSERT_EQ(twice.start_goals.size(), once.start_goals.size());
  for (std::size_t i = 0; i < once.start_goals.size(); ++i) {
    const std::size_t copy = twice.start_goals[i];
    EXPECT_EQ(six[copy].q, four[once.start_goals[i]].q) << i;
    EXPECT_NE(copy, 5u) << "the later copy of goal 2 was started";
    if (once.start_goals[i] == 3) {
      EXPECT_EQ(copy, 0u) << "the first copy of goal 3 is the start";
    }
  }
  EXPECT_EQ(twice.path, once.path);
  EXPECT_EQ(twice.iterations, once.iterations);
}

// An initial path (another planner's) is a start before the goals' own, through its vertices,
// to the goal nearest its end. Two vertices are the straight line, the goal's own start; a
// bent one reaches the same optimum in free space (a convex problem). A known path's length
// (the incumbent) skips the goals that cannot beat it.
TEST_F(Optimiser, InitialPathsAreStartsBeforeTheGoalsOwn) {
  const auto& start = cubicle_->queries[1].start;
  const auto goals = tasks::goalSet(*cubicle_, *cubicle_context_, 1).closest(start, 1);
  const Configuration& goal = goals[0].q;
  OptimiserOptions options = freeSpaceOptions();
  const auto own = optimiseToGoalSet(emptyWorld(), start, goals, options);
  ASSERT_EQ(own.status, OptimisationResult::Status::kSolved) << own.stop_reason;

  // The result after the first start only: the initial path's.
  const auto first = [&](const OptimiserOptions& o) {
    OptimisationResult after_one;
    optimiseToGoalSet(emptyWorld(), start, goals, o, [&](const OptimisationResult& so_far) {
      after_one = so_far;
      return false;
    });
    return after_one;
  };
  options.initial_paths = {{start, goal}};
  EXPECT_EQ(first(options).path, own.path);
  EXPECT_EQ(optimiseToGoalSet(emptyWorld(), start, goals, options).path, own.path);

  Configuration bend = 0.5 * (start + goal);
  bend[1] += 0.4;
  bend[2] -= 0.3;
  options.initial_paths = {{start, bend, goal}};
  const auto bent = first(options);
  ASSERT_EQ(bent.status, OptimisationResult::Status::kSolved) << bent.stop_reason;
  EXPECT_NE(bent.path, own.path);                         // it started elsewhere
  EXPECT_NEAR(bent.length, (goal - start).norm(), 1e-3);  // and reached the straight line (rad)

  options.initial_paths.clear();
  options.incumbent_length = 0.5 * (goal - start).norm();
  const auto none = optimiseToGoalSet(emptyWorld(), start, goals, options);
  EXPECT_EQ(none.starts, 0);
  EXPECT_EQ(none.status, OptimisationResult::Status::kNoFeasibleResult);

  options.initial_paths = {{start}};
  EXPECT_THROW(optimiseToGoalSet(emptyWorld(), start, goals, options), InvalidArgument);
}

// A goal whose own start gives no feasible result gets up to random_via_starts more, each
// through a random valid via, after every goal's own start. The multi-start keeps the best,
// so vias never lengthen the result. On vine cut 37 (its 2 closest goals, 50 iterations a start)
// the second goal's own start fails and a via start to it beats the first goal's path: 5.30
// against 5.94 rad when this test was written. In free space every own start succeeds and no via is
// drawn. A seed repeats a run bit for bit.
// Issue 14 item 3: with cheapest_initial_first the goals' own starts are tried in order of the
// objective at their initial paths (the vine's cutter has no approach: the straight lines),
// not of distance; a goal whose straight line runs through a wire comes after a clear one.
TEST_F(Optimiser, OwnStartsAreTriedCheapestInitialPathFirst) {
  const std::size_t k = 37;
  const auto world = tasks::collisionWorld(*vine_, *vine_context_, k);
  const auto& query = vine_->queries[k];
  const auto goals = tasks::goalSet(*vine_, *vine_context_, k).closest(query.start, 8);
  OptimiserOptions options;
  options.setTool(vine_context_->tool);
  ASSERT_EQ(options.approach_distance, 0.0);
  options.solver.max_iterations = 3;
  options.prune_by_bound = false;
  options.random_via_starts = 0;
  ProblemOptions problem = options.problem;
  problem.field =
      std::make_shared<collision::DistanceField>(collision::distanceField(world, options.field));
  std::vector<double> cost;
  for (std::size_t g = 0; g < goals.size(); ++g) {
    const TrajectoryProblem p(world, query.start, goals[g].q, problem);
    cost.push_back(world.isValid(goals[g].q) ? p.cost(p.initialGuess(), nullptr)
                                             : std::numeric_limits<double>::infinity());
  }
  const auto cheapest = optimiseToGoalSet(world, query.start, goals, options);
  ASSERT_EQ(cheapest.start_goals.size(), goals.size());
  for (std::size_t i = 1; i < goals.size(); ++i) {
    EXPECT_LE(cost[cheapest.start_goals[i - 1]], cost[cheapest.start_goals[i]]) << i;
  }
  options.cheapest_initial_first = false;
  const auto nearest = optimiseToGoalSet(world, query.start, goals, options);
  ASSERT_EQ(nearest.start_goals.size(), goals.size());
  for (std::size_t i = 1; i < goals.size(); ++i) {
    EXPECT_LE((goals[nearest.start_goals[i - 1]].q - query.start).norm(),
              (goals[nearest.start_goals[i]].q - query.start).norm());
  }
  EXPECT_NE(cheapest.start_goals, nearest.start_goals) << "the two orders coincide here";
}

TEST_F(Optimiser, RandomViaStartsFollowAFailedStart) {
  const std::size_t k = 37;
  const auto world = tasks::collisionWorld(*vine_, *vine_context_, k);
  const auto& query = vine_->queries[k];
  const auto goals = tasks::goalSet(*vine_, *vine_context_, k).closest(query.start, 2);
  OptimiserOptions options;
  options.setTool(vine_context_->tool);
  options.solver.max_iterations = 50;
  options.prune_by_bound = false;
  options.random_via_starts = 0;
  const auto without = optimiseToGoalSet(world, query.start, goals, options);
  options.random_via_starts = 2;
  int calls = 0;  // the caller is asked after every start, via starts included
  const auto with = optimiseToGoalSet(world, query.start, goals, options,
                                      [&](const OptimisationResult&) { return ++calls > 0; });
  ASSERT_EQ(without.status, OptimisationResult::Status::kSolved) << without.stop_reason;
  ASSERT_EQ(with.status, OptimisationResult::Status::kSolved) << with.stop_reason;
  EXPECT_EQ(without.via_starts, 0);
  EXPECT_GE(with.via_starts, 1);
  EXPECT_LE(with.via_starts, 2 * static_cast<int>(goals.size()));
  EXPECT_EQ(with.starts, without.starts + with.via_starts);
  EXPECT_LT(with.length, without.length - 0.1);  // rad
  EXPECT_EQ(recheck(world, with.path), "");
  EXPECT_EQ(with.path.back(), with.goal.q);

  EXPECT_EQ(calls, with.starts);

  const auto again = optimiseToGoalSet(world, query.start, goals, options);
  EXPECT_EQ(again.path, with.path);
  EXPECT_EQ(again.via_starts, with.via_starts);
  // A caller that stops after the first via start (an iteration budget spent) gets no more.
  const auto stopped =
      optimiseToGoalSet(world, query.start, goals, options,
                        [](const OptimisationResult& so_far) { return so_far.via_starts < 1; });
  EXPECT_EQ(stopped.via_starts, 1);
  EXPECT_EQ(stopped.starts, without.starts + 1);

  const auto& start = cubicle_->queries[1].start;
  OptimiserOptions free_space = freeSpaceOptions();
  free_space.prune_by_bound = false;
  const auto free = optimiseToGoalSet(
      emptyWorld(), start, tasks::goalSet(*cubicle_, *cubicle_context_, 1).closest(start, 2),
      free_space);
  EXPECT_EQ(free.feasible_starts, 2);
  EXPECT_EQ(free.via_starts, 0);
}

TEST_F(Optimiser, AStartInCollisionIsRejected) {
  const auto world = tasks::collisionWorld(*cubicle_, *cubicle_context_, 0);
  Configuration bad;
  bad << 3.14159, -0.8, 0.8, -1.5, 0, 0;
  const auto goals = tasks::goalSet(*cubicle_, *cubicle_context_, 0);
  try {
    optimiseToGoalSet(world, bad, goals, OptimiserOptions{});
    FAIL() << "no error";
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(
        std::string(e.what()).rfind("start configuration is invalid: wrist1 - shelf_wall_2", 0), 0u)
        << e.what();
  }
  EXPECT_THROW(
      optimiseToGoalSet(world, cubicle_->queries[0].start, goalsets::GoalSet{}, OptimiserOptions{}),
      InvalidArgument);
}

}  // namespace
}  // namespace multigoal::optimisation
