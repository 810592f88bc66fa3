#include "multigoal/planners/hybrid_planner.h"

#include <gtest/gtest.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>

#include "cubicle_query.h"
#include "multigoal/core/errors.h"
#include "multigoal/kinematics/path_length.h"
#include "multigoal/planners/plan.h"
#include "multigoal/planners/registry.h"
#include "multigoal/sampling/ompl_adapters.h"
#include "multigoal/tasks/task.h"

namespace multigoal::planners {
namespace {

class Hybrid : public CubicleQuery {
 protected:
  void SetUp() override {
    CubicleQuery::SetUp();
    settings_.world = world_;
    settings_.seed = 3;
    settings_.budget = Budget::ofIterations(kBudget);
    settings_.optimiser.setTool(context_.tool);
  }
  // A run of the hybrid made by the registry, as OMPL would run it, under `settings`. Every
  // entry of its record reaches the problem's callback once, in order, as a whole path from
  // the start to a goal; the callback is the problem's again afterwards.
  std::shared_ptr<HybridPlanner> solved(const sampling::Problem& problem,
                                        const PlannerSettings& settings) const {
    problem.pdef->clearSolutionPaths();
    problem.pdef->setOptimizationObjective(
        std::make_shared<ompl::base::PathLengthOptimizationObjective>(problem.si));
    auto planner = std::dynamic_pointer_cast<HybridPlanner>(
        makePlanner(plannerId("hybrid-discrete-nlopt-auglag"), problem.si, settings));
    planner->setProblemDefinition(problem.pdef);
    planner->setup();
    std::vector<kinematics::Path> told;
    const sampling::IntermediateSolutionScope listen(
        *problem.pdef, [&](const ompl::base::Planner* by,
                           const std::vector<const ompl::base::State*>& states, ompl::base::Cost) {
          EXPECT_EQ(by, planner.get());
          told.push_back(sampling::toPath(states));
        });
    EXPECT_EQ(planner->solve(ompl::base::plannerNonTerminatingCondition()),
              ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(problem.pdef->getIntermediateSolutionCallback());  // ours, restored
    EXPECT_EQ(told.size(), planner->record().size());
    for (std::size_t i = 0; i < told.size() && i < planner->record().size(); ++i) {
      EXPECT_EQ(told[i], planner->record()[i].path) << i;
      EXPECT_EQ(told[i].front(), start_) << i;
      EXPECT_EQ(told[i].back(), goals_[goals_.nearest(told[i].back())].q) << i;
    }
    return planner;
  }
  std::shared_ptr<HybridPlanner> solved(const sampling::Problem& problem) const {
    return solved(problem, settings_);
  }
  static constexpr std::uint64_t kBudget = 2000;
  PlannerSettings settings_;
};

// On an iteration budget the sampling phase is RRTConnect*+S's run of a quarter of the budget
// with the same seed, to the bit (a second route to the same path); the optimiser and the
// sampling planner's last phase can only shorten it; the record's improvements are strict and
// its last is the result; a run repeats for its seed.
TEST_F(Hybrid, SamplesAQuarterOfTheBudgetThenRefinesAndRepeats) {
  const sampling::Problem problem = sampling::makeProblem(world_, start_, goals_);
  const auto hybrid = solved(problem);
  const auto alone =
      plan(problem, plannerId("RRTConnect*+S"), Budget::ofIterations(kBudget / 4), settings_.seed);
  ASSERT_TRUE(alone.solved()) << alone.reason;
  EXPECT_EQ(hybrid->sampled().path, alone.path);
  EXPECT_EQ(hybrid->sampled().iterations, kBudget / 4);

  const BestSoFar& end = hybrid->end();
  ASSERT_FALSE(end.path.empty());
  EXPECT_LE(kinematics::pathLength(end.path), alone.length);
  EXPECT_EQ(end.path.front(), start_);
  EXPECT_EQ(end.path.back(), goals_[goals_.nearest(end.path.back())].q);
  // The optimiser ran, and its last start may end past the budget by one start's iterations.
  EXPECT_GT(hybrid->optimised().starts, 0);
  EXPECT_LE(end.iterations, kBudget + 100);
  const auto& record = hybrid->record();
  ASSERT_FALSE(record.empty());
  EXPECT_EQ(record.back().path, end.path);
  for (std::size_t i = 1; i < record.size(); ++i) {
    EXPECT_LT(kinematics::pathLength(record[i].path), kinematics::pathLength(record[i - 1].path));
    EXPECT_GE(record[i].iterations, record[i - 1].iterations);
  }
  EXPECT_EQ(solved(problem)->end().path, end.path);
}

// When the optimiser's path is the best, it is short-cut: the short-cut has the same ends, is
// shorter on this query (the optimiser's path keeps its clearance, the short-cuts cut down to
// the padding), every motion of it is valid, and the run's result is no longer than it; the run
// repeats to the bit for its seed (the simplifier's generator is seeded). The optimiser beats
// the sampled path on this query, so the step runs.
TEST_F(Hybrid, ShortCutsTheOptimisersBestPathRepeatably) {
  const sampling::Problem problem = sampling::makeProblem(world_, start_, goals_);
  const auto hybrid = solved(problem);
  ASSERT_TRUE(hybrid->optimised().status == optimisation::OptimisationResult::Status::kSolved);
  const kinematics::Path& optimised = hybrid->optimised().path;
  ASSERT_LT(kinematics::pathLength(optimised), kinematics::pathLength(hybrid->sampled().path));
  const kinematics::Path& cut = hybrid->shortcut().path;
  ASSERT_FALSE(cut.empty()) << "the optimiser's path was the best, so it is short-cut";
  EXPECT_EQ(cut.front(), start_);
  EXPECT_EQ(cut.back(), optimised.back());
  EXPECT_LT(kinematics::pathLength(cut), kinematics::pathLength(optimised));
  EXPECT_LE(kinematics::pathLength(hybrid->end().path), kinematics::pathLength(cut));
  for (std::size_t i = 1; i < cut.size(); ++i) {
    EXPECT_TRUE(world_->isMotionValid(cut[i - 1], cut[i])) << i;
  }
  EXPECT_EQ(solved(problem)->shortcut().path, cut);
}

// With the optimiser's path the best, the sampling planner's last phase goes on from it
// (RRTConnectStar::addPath), its informed samples and short-cuts working on that path. On this
// query the phase then shortens it (1.9241 rad from the short-cut's 1.9320), and ends shorter
// than without the hand-back (1.9320: the seeder's own path stays longer); the runs are the
// same up to there.
TEST_F(Hybrid, HandsTheOptimisersBestPathToTheSamplingPlanner) {
  const sampling::Problem problem = sampling::makeProblem(world_, start_, goals_);
  PlannerSettings without = settings_;
  without.hybrid.hand_back = false;
  const auto handed = solved(problem), kept = solved(problem, without);
  ASSERT_FALSE(handed->shortcut().path.empty());
  ASSERT_EQ(kept->shortcut().path, handed->shortcut().path);
  const double cut = kinematics::pathLength(handed->shortcut().path);
  EXPECT_LT(kinematics::pathLength(handed->end().path), cut - 1e-3);
  EXPECT_LT(kinematics::pathLength(handed->end().path), kinematics::pathLength(kept->end().path));
  EXPECT_EQ(handed->end().path.back(), handed->shortcut().path.back()) << "the same goal";
}

// planners::plan runs the hybrid as the other families: its name, the referee, a snapshot per
// checkpoint (none longer than the one before), the anytime record ending at the result.
TEST_F(Hybrid, RunsOnThePlanRoad) {
  const sampling::Problem problem = sampling::makeProblem(world_, start_, goals_);
  const PlanResult r =
      plan(problem, plannerId("hybrid-discrete-nlopt-auglag"), Budget::ofIterations(kBudget),
           settings_.seed, {500, 1000}, settings_.optimiser);
  ASSERT_TRUE(r.solved()) << r.reason;
  EXPECT_EQ(r.planner, "hybrid-discrete-nlopt-auglag");
  EXPECT_EQ(r.referee_rejections, 0);
  EXPECT_EQ(r.path, solved(problem)->end().path);
  ASSERT_EQ(r.snapshots.size(), 3u);
  for (std::size_t i = 0; i < r.snapshots.size(); ++i) {
    ASSERT_FALSE(r.snapshots[i].path.empty()) << i;
    if (i > 0) {
      EXPECT_LE(kinematics::pathLength(r.snapshots[i].path),
                kinematics::pathLength(r.snapshots[i - 1].path));
    }
  }
  EXPECT_EQ(r.snapshots.back().path, r.path);
  ASSERT_FALSE(r.progress.empty());
  for (std::size_t i = 1; i < r.progress.size(); ++i) {
    EXPECT_LT(r.progress[i].cost, r.progress[i - 1].cost);
  }
  EXPECT_NEAR(r.progress.back().cost, r.length, 1e-9);
  EXPECT_EQ(r.progress.back().rank, r.goal.rank);
  // The first path as RRTConnect*+S's own clock has it: found before its first short-cut, so
  // before (or when) the first path is told.
  EXPECT_GE(r.time_to_first_solution, 0.0);
  EXPECT_LE(r.time_to_first_solution, r.progress.front().time);
}

// On a time budget the hybrid stops by its own budget when the condition it is given never
// does (OMPL's tools may give it a longer one): every phase watches the budget. Whether a path
// is found in that time depends on the machine (a sanitizer build on a loaded one found none
// in 0.3 s), so the test asks only that the run ends, after its budget, with its record
// inside it; solved() checks a solved run's record against its callback.
TEST_F(Hybrid, ATimeBudgetEndsTheRunWithoutTheCondition) {
  const sampling::Problem problem = sampling::makeProblem(world_, start_, goals_);
  PlannerSettings settings = settings_;
  settings.budget = Budget::ofSeconds(0.5);
  auto hybrid = std::dynamic_pointer_cast<HybridPlanner>(
      makePlanner(plannerId("hybrid-discrete-nlopt-auglag"), problem.si, settings));
  hybrid->setProblemDefinition(problem.pdef);
  hybrid->setup();
  // Returns: the test would hang otherwise.
  const auto status = hybrid->solve(ompl::base::plannerNonTerminatingCondition());
  EXPECT_TRUE(status == ompl::base::PlannerStatus::EXACT_SOLUTION ||
              status == ompl::base::PlannerStatus::TIMEOUT)
      << status.asString();
  EXPECT_GE(hybrid->end().time, 0.5);
  EXPECT_EQ(hybrid->record().empty(), status != ompl::base::PlannerStatus::EXACT_SOLUTION);
  for (const BestSoFar& b : hybrid->record()) EXPECT_LE(b.time, hybrid->end().time);
}

// Where a local method cannot get round a wire, a sampled path can: on vine cut 121 none of
// the optimiser's 4 starts (one per closest goal, from the straight line; no random vias,
// with which the optimiser alone solves it too) ends feasible; the hybrid solves it (its
// sampling phase finds the path its optimiser then starts from), each within 1500 iterations
// of its own count.
TEST(HybridOnTheVine, SolvesACutTheOptimiserAloneCannot) {
  const tasks::Task vine = tasks::task("vine");
  const tasks::TaskContext context = tasks::loadContext(vine);
  constexpr int kCut = 121;
  auto world =
      std::make_shared<collision::CollisionWorld>(tasks::collisionWorld(vine, context, kCut));
  const auto& query = vine.queries[kCut];
  const auto goals = tasks::goalSet(vine, context, kCut).closest(query.start, 4);
  const sampling::Problem problem = sampling::makeProblem(world, query.start, goals);
  const Budget budget = Budget::ofIterations(1500);
  optimisation::OptimiserOptions options;  // the task's: its tool and the cut's free axis
  options.setTool(context.tool);
  if (query.has_region) options.free_axis_W = query.region.free_axis_W;
  options.random_via_starts = 0;
  const auto alone =
      plan(problem, plannerId("optimiser-discrete-nlopt-auglag"), budget, 1, {}, options);
  EXPECT_FALSE(alone.solved());
  const auto hybrid =
      plan(problem, plannerId("hybrid-discrete-nlopt-auglag"), budget, 1, {}, options);
  ASSERT_TRUE(hybrid.solved()) << hybrid.reason;
  EXPECT_EQ(hybrid.referee_rejections, 0);
  EXPECT_LE(hybrid.iterations, budget.iterations() + 100);
}

TEST_F(Hybrid, BadSettingsAreNamed) {
  const sampling::Problem problem = sampling::makeProblem(world_, start_, goals_);
  const auto message = [&](const PlannerSettings& s) -> std::string {
    try {
      makePlanner(plannerId("hybrid-discrete"), problem.si, s);
    } catch (const InvalidArgument& e) {
      return e.what();
    }
    return "";
  };
  PlannerSettings s = settings_;
  s.hybrid.seeder = "RRT#";
  EXPECT_EQ(message(s).rfind("unknown planner 'RRT#' (known: RRTConnect*+S, ", 0), 0u);
  s = settings_;
  s.hybrid.seed_fraction = 0.0;
  EXPECT_EQ(message(s), "hybrid: seed fraction 0.000000 is not in (0, 1]");
  s = settings_;
  s.hybrid.refine_fraction = 1.5;
  EXPECT_EQ(message(s), "hybrid: refine fraction 1.500000 is not in (0, 1]");
  s = settings_;
  s.budget = Budget::unbounded();
  EXPECT_EQ(message(s), "hybrid: a bounded budget is needed to split");
  s = settings_;
  s.world.reset();
  EXPECT_EQ(message(s), "planner hybrid-discrete: the optimiser needs the collision world");
}

}  // namespace
}  // namespace multigoal::planners
