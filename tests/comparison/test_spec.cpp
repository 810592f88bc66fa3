#include "multigoal/comparison/spec.h"

#include <gtest/gtest.h>

#include <set>

#include "multigoal/core/errors.h"

namespace multigoal::comparison {
namespace {

SweepSpec threeByThree() {
  SweepSpec spec;
  spec.queries = {0, 4, 7};
  spec.planners = parsePlanners({"RRTConnect*+S", "optimiser-discrete"});
  spec.selections = {goalsets::Selection::kClosest};
  spec.goal_counts = {GoalCount(1), GoalCount::all()};
  spec.seeds = {1, 2, 3};
  return spec;
}

// The typed fields read their spellings and name the first that is not one.
TEST(SpecFields, ParseTheirSpellingsAndNameTheFirstBadOne) {
  auto message = [](auto parse) {
    try {
      parse();
    } catch (const SpecError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const auto ids = parsePlanners({"RRTConnect*+S", "optimiser-continuous-nlopt"});
  ASSERT_EQ(ids.size(), 2u);
  EXPECT_EQ(ids[0].family, planners::Family::kSampling);
  EXPECT_EQ(ids[1].family, planners::Family::kOptimiser);
  EXPECT_EQ(ids[1].backend, optimisation::Backend::kNloptSlsqp);
  EXPECT_EQ(message([] {
              parsePlanners({"RRTConnect", "optimiser-discrete-ipopt"});
            }).rfind("planners: unknown planner 'optimiser-discrete-ipopt' (known: ", 0),
            0u);
  EXPECT_EQ(parseSelections({"random", "closest"}),
            (std::vector<goalsets::Selection>{goalsets::Selection::kRandom,
                                              goalsets::Selection::kClosest}));
  EXPECT_EQ(message([] {
              parseSelections({"closest", "nearest"});
            }),
            "selections: 'nearest' is not one of random, closest");
  EXPECT_EQ(message([] { parseSelections({"all"}); }),
            "selections: 'all' is not one of random, closest (all goals: a goal count of all)");
  EXPECT_EQ(parseGoalCounts({"1", "32", "all"}),
            (std::vector<GoalCount>{GoalCount(1), GoalCount(32), GoalCount::all()}));
  for (const char* bad : {"0", "-1", "3x", "", "ALL", "1e3"}) {
    EXPECT_EQ(message([&] {
                parseGoalCounts({"5", bad});
              }),
              "goal_counts: '" + std::string(bad) + "' is not a count >= 1 or 'all'")
        << bad;
  }
}

// A goal count: N or all, spelt as runs files write it, ordered by N with all last.
TEST(GoalCount, SpellsOrdersAndResolvesAgainstThePool) {
  EXPECT_EQ(GoalCount(32).toString(), "32");
  EXPECT_EQ(GoalCount::all().toString(), "all");
  EXPECT_EQ(GoalCount::parse("32"), GoalCount(32));
  EXPECT_EQ(GoalCount::parse("all"), GoalCount::all());
  EXPECT_FALSE(GoalCount::parse("0"));
  EXPECT_THROW(GoalCount(0), InvalidArgument);
  EXPECT_TRUE(GoalCount(1) < GoalCount(5));
  EXPECT_TRUE(GoalCount(1000000) < GoalCount::all());
  EXPECT_FALSE(GoalCount::all() < GoalCount::all());
  EXPECT_EQ(GoalCount(5).of(200), 5u);
  EXPECT_EQ(GoalCount::all().of(200), 200u);
  EXPECT_EQ(GoalCount(5).count(), std::optional<std::size_t>(5));
  EXPECT_FALSE(GoalCount::all().count());
  EXPECT_EQ(parseBudgetUnit("s"), BudgetUnit::kSeconds);
  EXPECT_EQ(parseBudgetUnit("iterations"), BudgetUnit::kIterations);
  EXPECT_FALSE(parseBudgetUnit("it"));
  EXPECT_STREQ(toString(BudgetUnit::kIterations), "iterations");
}

// Shards partition the run list: disjoint, together all of it, each in the list's order.
TEST(EnumerateRuns, ShardsPartitionTheRunList) {
  SweepSpec spec = threeByThree();
  const auto all = enumerateRuns(spec, "cubicle");
  ASSERT_EQ(all.size(), 3u * 2u * 1u * 2u * 3u);
  EXPECT_EQ(all.front().id(), "cubicle/0/RRTConnect*+S/closest/1/1");
  EXPECT_EQ(all.back().id(), "cubicle/7/optimiser-discrete/closest/all/3");
  spec.shards = 5;
  std::vector<std::string> joined;
  for (spec.shard = 0; spec.shard < spec.shards; ++spec.shard) {
    const auto part = enumerateRuns(spec, "cubicle");
    for (std::size_t i = 0; i < part.size(); ++i) {
      // Run k of the whole list belongs to shard k % 5.
      EXPECT_EQ(part[i].id(), all[i * 5 + static_cast<std::size_t>(spec.shard)].id());
      joined.push_back(part[i].id());
    }
  }
  EXPECT_EQ(joined.size(), all.size());
  EXPECT_EQ(std::set<std::string>(joined.begin(), joined.end()).size(), all.size());
}

// A run's seed depends on the sweep's seed and the query, and on nothing else.
TEST(RunSeed, MixesTheQueryIntoTheSeed) {
  RunKey a{"cubicle", 0, "RRTConnect*+S", goalsets::Selection::kRandom, GoalCount(5), 1};
  RunKey b = a, c = a, d = a;
  b.query = 1;
  c.seed = 2;
  d.planner = "optimiser-discrete";
  EXPECT_NE(runSeed(a), runSeed(b));
  EXPECT_NE(runSeed(a), runSeed(c));
  EXPECT_EQ(runSeed(a), runSeed(d));  // planners of one query draw the same random goals
  // Query q with seed s must not collide with query q + 1 with seed s - 1 (a plain sum would).
  RunKey e = a;
  e.query = 1;
  e.seed = 0;
  EXPECT_NE(runSeed(b), runSeed(e));
}

TEST(DefaultCheckpoints, TimeAndIterationBudgets) {
  EXPECT_EQ(timeCheckpoints(2.0), (std::vector<double>{0.1, 0.2, 0.5, 1.0, 2.0}));
  EXPECT_EQ(timeCheckpoints(30.0), (std::vector<double>{0.1, 0.2, 0.5, 1, 2, 5, 10, 30}));
  EXPECT_EQ(timeCheckpoints(0.05), (std::vector<double>{0.05}));
  EXPECT_EQ(timeCheckpoints(0.2), (std::vector<double>{0.1, 0.2}));
  EXPECT_THROW(timeCheckpoints(0.0), InvalidArgument);
  EXPECT_THROW(timeCheckpoints(std::numeric_limits<double>::infinity()), InvalidArgument);
  EXPECT_EQ(iterationCheckpoints(20000), (std::vector<double>{2000, 5000, 10000, 20000}));
  EXPECT_EQ(iterationCheckpoints(15), (std::vector<double>{2, 4, 8, 15}));  // rounded up
  EXPECT_EQ(iterationCheckpoints(3), (std::vector<double>{1, 2, 3}));       // 1/10, 1/4: both 1
  EXPECT_EQ(iterationCheckpoints(1), (std::vector<double>{1}));
  EXPECT_THROW(iterationCheckpoints(0), InvalidArgument);
}

TEST(SpreadQueries, EvenlyOverTheTask) {
  EXPECT_EQ(spreadQueries(3, 10), (std::vector<std::size_t>{0, 3, 6}));
  EXPECT_EQ(spreadQueries(4, 4), (std::vector<std::size_t>{0, 1, 2, 3}));
  EXPECT_EQ(spreadQueries(9, 4), (std::vector<std::size_t>{0, 1, 2, 3}));
  EXPECT_EQ(spreadQueries(1, 25), (std::vector<std::size_t>{0}));
  EXPECT_THROW(spreadQueries(0, 25), InvalidArgument);
}

// validate() names the spec's field (not a command's option) and what is wrong with it.
TEST(Validate, NamesTheFieldAndTheProblem) {
  const tasks::Task task = tasks::task("cubicle");
  auto message = [&](const SweepSpec& spec) {
    try {
      validate(spec, task);
    } catch (const InvalidArgument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  SweepSpec spec = threeByThree();
  EXPECT_EQ(message(spec), "");
  spec.planners = {planners::PlannerId{planners::Family::kOptimiser, "RRTConnect"}};
  EXPECT_EQ(message(spec),
            "planners: 'RRTConnect' is not the registry's planner of that name (family, mode or "
            "backend differ): make it with parsePlanners");
  spec.planners = {planners::PlannerId{planners::Family::kSampling, "RRT#"}};
  EXPECT_EQ(message(spec).rfind("planners: unknown planner 'RRT#' (known: ", 0), 0u);
  spec = threeByThree();
  spec.selections = {goalsets::Selection::kAll};
  EXPECT_EQ(message(spec),
            "selections: 'all' is not one of random, closest (all goals: a goal count of all)");
  spec = threeByThree();
  spec.queries = {3, 3};
  EXPECT_EQ(message(spec), "queries: query 3 is given twice (each run would be written twice)");
  spec = threeByThree();
  spec.checkpoints = {0.5, 0.2};
  EXPECT_EQ(message(spec), "checkpoints: must be positive and increasing, got 0.5,0.2");
  spec = threeByThree();
  spec.unit = BudgetUnit::kSeconds;
  spec.checkpoints = {1.0, 1e10};  // past OMPL's nanosecond clock (planners::Budget)
  EXPECT_EQ(message(spec), "checkpoints: beyond the longest time budget, 1e6 s, got 1e+10");
  spec = threeByThree();
  spec.shard = 2;
  spec.shards = 2;
  EXPECT_EQ(message(spec), "shard: 2/2 is not I/N with 0 <= I < N");
  try {
    validate(spec, task);
  } catch (const SpecError& e) {
    EXPECT_EQ(e.field(), "shard");
    EXPECT_EQ(e.problem(), "2/2 is not I/N with 0 <= I < N");
  }
}

}  // namespace
}  // namespace multigoal::comparison
