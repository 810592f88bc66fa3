#include "multigoal/planners/query.h"

#include <gtest/gtest.h>

#include <set>

#include "cubicle_query.h"
#include "multigoal/core/errors.h"
#include "multigoal/core/random.h"
#include "multigoal/planners/plan.h"

namespace multigoal::planners {
namespace {

using Query = CubicleQuery;
using Checker = collision::CollisionWorld::Checker;

GoalChoice choice(goalsets::Selection select, goalsets::GoalCount count, std::uint64_t seed,
                  bool collision_free = true) {
  GoalChoice c;
  c.select = select;
  c.count = count;
  c.seed = seed;
  c.collision_free = collision_free;
  return c;
}

// The one seed rule: a run's seed is mixed from its seed and its query, so queries of one seed
// draw independently and every caller draws the same goals for the same (query, seed).
TEST_F(Query, TheRunSeedMixesSeedAndQuery) {
  EXPECT_EQ(runSeed(1, 12), mixSeeds(1, 12));
  EXPECT_NE(runSeed(1, 12), runSeed(1, 13));
  EXPECT_NE(runSeed(1, 12), runSeed(2, 12));
  const auto a = prepareQuery(task_, context_, kQuery,
                              choice(goalsets::Selection::kRandom, goalsets::GoalCount(8), 3),
                              Checker::kSpheres);
  EXPECT_EQ(a.seed, runSeed(3, kQuery));
  // Random goals are the pool's, drawn with the run's seed, and repeat for it.
  const auto again = prepareQuery(task_, context_, kQuery,
                                  choice(goalsets::Selection::kRandom, goalsets::GoalCount(8), 3),
                                  Checker::kSpheres);
  ASSERT_EQ(a.goals.size(), 8u);
  for (std::size_t i = 0; i < a.goals.size(); ++i) EXPECT_EQ(a.goals[i].q, again.goals[i].q);
  const goalsets::GoalSet drawn =
      goalsets::select(a.pool, goalsets::Selection::kRandom, 8, runSeed(3, kQuery), start_);
  for (std::size_t i = 0; i < a.goals.size(); ++i) EXPECT_EQ(a.goals[i].q, drawn[i].q);
  const auto other = prepareQuery(task_, context_, kQuery,
                                  choice(goalsets::Selection::kRandom, goalsets::GoalCount(8), 4),
                                  Checker::kSpheres);
  std::set<std::vector<double>> first, second;
  for (const auto& g : a.goals) first.insert({g.q.data(), g.q.data() + 6});
  for (const auto& g : other.goals) second.insert({g.q.data(), g.q.data() + 6});
  EXPECT_NE(first, second);
}

// The pool: every goal configuration the checker finds clear (or all of them), ranked from the
// start; the closest N are the pool's first N; the world has the run's checker.
TEST_F(Query, ThePoolIsTheCollisionFreeGoalsRankedFromTheStart) {
  const goalsets::GoalSet all = tasks::goalSet(task_, context_, kQuery);
  const auto clear = prepareQuery(
      task_, context_, kQuery, choice(goalsets::Selection::kClosest, goalsets::GoalCount::all(), 1),
      Checker::kSpheres);
  const auto every = prepareQuery(
      task_, context_, kQuery,
      choice(goalsets::Selection::kClosest, goalsets::GoalCount::all(), 1, false), Checker::kFcl);
  EXPECT_EQ(clear.world->checker(), Checker::kSpheres);
  EXPECT_EQ(every.world->checker(), Checker::kFcl);
  EXPECT_EQ(every.pool.size(), all.size());
  std::size_t valid = 0;
  for (const auto& g : all) valid += clear.world->isValid(g.q) ? 1u : 0u;
  EXPECT_EQ(clear.pool.size(), valid);
  EXPECT_LT(clear.pool.size(), all.size());  // this query has goals in contact
  for (const auto& g : clear.pool) EXPECT_TRUE(world_->isValid(g.q));  // and FCL agrees
  EXPECT_EQ(clear.goals.size(), clear.pool.size());
  const auto closest = prepareQuery(
      task_, context_, kQuery, choice(goalsets::Selection::kClosest, goalsets::GoalCount(5), 9),
      Checker::kSpheres);
  ASSERT_EQ(closest.goals.size(), 5u);
  // The closest N, closest first: ranks 1..N in the ranked pool (the rank a row reports).
  for (std::size_t i = 0; i < 5; ++i) {
    const auto& ranked = closest.ranked[closest.ranked.nearest(closest.goals[i].q)];
    EXPECT_EQ(ranked.q, closest.goals[i].q) << i;
    EXPECT_EQ(ranked.rank, static_cast<int>(i) + 1) << i;
  }
  EXPECT_EQ(closest.start, start_);
  EXPECT_EQ(closest.start_problem, "");
  EXPECT_THROW(prepareQuery(task_, context_, task_.queries.size(),
                            choice(goalsets::Selection::kClosest, goalsets::GoalCount(5), 1),
                            Checker::kSpheres),
               InvalidArgument);
}

// A start in contact is said, not thrown, by the builder; plan() refuses to run from it.
TEST_F(Query, AStartInContactIsSaidAndNotPlannedFrom) {
  tasks::Task moved = task_;
  moved.queries[kQuery].start = tasks::goalSet(task_, context_, kQuery)[0].q;
  for (const auto& g : tasks::goalSet(task_, context_, kQuery)) {
    if (!world_->isValid(g.q)) {
      moved.queries[kQuery].start = g.q;
      break;
    }
  }
  ASSERT_FALSE(world_->isValid(moved.queries[kQuery].start));
  const auto q = prepareQuery(moved, context_, kQuery,
                              choice(goalsets::Selection::kClosest, goalsets::GoalCount(5), 1),
                              Checker::kSpheres);
  EXPECT_NE(q.start_problem.find("start configuration is invalid"), std::string::npos)
      << q.start_problem;
  EXPECT_THROW(plan(q, plannerId("RRTConnect*+S"), Budget::ofIterations(10)), InvalidArgument);
}

}  // namespace
}  // namespace multigoal::planners
