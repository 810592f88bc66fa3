#include "multigoal/sampling/paths_to_goals.h"

#include <gtest/gtest.h>

#include <set>

#include <ompl/util/Console.h>

#include "multigoal/sampling/ompl_adapters.h"
#include "multigoal/tasks/task.h"

namespace multigoal::sampling {
namespace {

// Run k's termination condition: true after `limit` evaluations of it (an iteration budget,
// so that a run repeats for its seed).
struct EvaluationBudget {
  std::uint64_t limit;
  std::vector<std::uint64_t> spent;
  bool operator()(std::size_t run) {
    if (spent.size() <= run) spent.resize(run + 1, 0);
    return ++spent[run] > limit;
  }
};

class PathsToGoals : public ::testing::Test {
 protected:
  void SetUp() override {
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const tasks::Task task = tasks::task("vine");
    const tasks::TaskContext context = tasks::loadContext(task);
    world_ =
        std::make_shared<collision::CollisionWorld>(tasks::collisionWorld(task, context, kQuery));
    world_->setChecker(collision::CollisionWorld::Checker::kSpheres);
    start_ = task.queries[kQuery].start;
    goals_ = tasks::goalSet(task, context, kQuery).closest(start_, 32);
  }
  static constexpr std::size_t kQuery = 218;
  std::shared_ptr<collision::CollisionWorld> world_;
  Configuration start_;
  goalsets::GoalSet goals_;
};

TEST_F(PathsToGoals, FindsValidPathsToDistinctGoalsOfTheSet) {
  const Problem problem = makeProblem(world_, start_, goals_);
  EvaluationBudget budget{20000, {}};
  const auto paths = pathsToDistinctGoals(problem.si, start_, goals_, 4, 7, std::ref(budget));
  ASSERT_EQ(paths.size(), 4u) << "four runs of 20000 iterations each find a path on this query";
  // Each segment again without padding and at 2 mm: the planner's padded 1 cm checks
  // guarantee it.
  collision::CollisionWorld dense = *world_;
  dense.setPadding(0.0);
  dense.setMotionResolution(0.002);
  std::set<std::size_t> reached;
  for (const auto& p : paths) {
    ASSERT_GE(p.path.size(), 2u);
    EXPECT_EQ(p.path.front(), start_);
    ASSERT_LT(p.goal, goals_.size());
    EXPECT_EQ(p.path.back(), goals_[p.goal].q) << "ends exactly at the goal it names";
    for (std::size_t i = 1; i < p.path.size(); ++i) {
      EXPECT_TRUE(dense.isMotionValid(p.path[i - 1], p.path[i])) << "segment " << i;
    }
    reached.insert(p.goal);
  }
  EXPECT_EQ(reached.size(), paths.size()) << "no goal is reached twice";
}

TEST_F(PathsToGoals, RepeatsForASeedAndDiffersForAnother) {
  const auto run = [&](std::uint64_t seed) {
    const Problem problem = makeProblem(world_, start_, goals_);
    EvaluationBudget budget{20000, {}};
    return pathsToDistinctGoals(problem.si, start_, goals_, 3, seed, std::ref(budget));
  };
  const auto a = run(7), b = run(7), c = run(8);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].goal, b[i].goal);
    EXPECT_EQ(a[i].path, b[i].path);
  }
  ASSERT_FALSE(a.empty());
  ASSERT_FALSE(c.empty());
  EXPECT_NE(a[0].path, c[0].path);
}

TEST_F(PathsToGoals, StopsWhenEveryGoalIsReachedOrARunFails) {
  const goalsets::GoalSet two = goals_.closest(start_, 2);
  const Problem problem = makeProblem(world_, start_, two);
  EvaluationBudget budget{20000, {}};
  const auto paths = pathsToDistinctGoals(problem.si, start_, two, 5, 7, std::ref(budget));
  EXPECT_LE(paths.size(), 2u) << "no more paths than goals";
  // A run given no iterations finds nothing, and the runs end there.
  EvaluationBudget none{0, {}};
  EXPECT_TRUE(pathsToDistinctGoals(problem.si, start_, goals_, 4, 7, std::ref(none)).empty());
  EXPECT_EQ(none.spent.size(), 1u) << "no run after the first that failed";
}

}  // namespace
}  // namespace multigoal::sampling
