#include "multigoal/comparison/statistics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "multigoal/core/errors.h"

namespace multigoal::comparison {
namespace {

// Student's t quantiles t(0.975, df) from the tables: 12.706 (1), 2.776 (4), 2.262 (9).
TEST(MeanInterval, IsTheTInterval) {
  const Interval a = meanInterval({1.0, 2.0, 3.0, 4.0, 5.0});
  EXPECT_DOUBLE_EQ(a.mean, 3.0);
  EXPECT_NEAR(a.half_width, 2.776445 * std::sqrt(2.5) / std::sqrt(5.0), 1e-6);
  const Interval b = meanInterval({2.0, 4.0});
  EXPECT_NEAR(b.half_width, 12.706205 * std::sqrt(2.0) / std::sqrt(2.0), 1e-5);
  std::vector<double> ten;
  for (int i = 0; i < 10; ++i) ten.push_back(i % 2 ? 1.0 : 3.0);
  EXPECT_NEAR(meanInterval(ten).half_width, 2.262157 * std::sqrt(10.0 / 9.0) / std::sqrt(10.0),
              1e-6);
  EXPECT_TRUE(std::isnan(meanInterval({7.0}).half_width));
  EXPECT_EQ(meanInterval({7.0}).mean, 7.0);
  EXPECT_EQ(meanInterval({}).n, 0u);
}

Row row(std::size_t query, const std::string& goals, bool solved, double length, double time,
        int rank) {
  Row r;
  r.key = {"t", query, "P", goalsets::Selection::kRandom, *GoalCount::parse(goals), 1};
  r.goal_count = goals == "1" ? 1 : 4;
  r.budget = BudgetUnit::kIterations;
  r.checkpoint = 10;
  r.solved = solved;
  r.path_length = length;
  r.execution_time = time;
  r.goal_rank = rank;
  return r;
}

// Three queries with one goal and with four; query 2 has no path with one goal.
std::vector<Row> pairedRuns() {
  return {row(0, "1", true, 4.0, 2.0, 1),  row(1, "1", true, 10.0, 5.0, 1),
          row(2, "1", false, 0.0, 0.0, 0), row(0, "4", true, 2.0, 1.5, 3),
          row(1, "4", true, 6.0, 2.5, 2),  row(2, "4", true, 1.0, 1.0, 4)};
}

// The improvement over one goal pairs runs by query and seed, over those solved both ways.
TEST(Summarise, PairsTheImprovementByQueryAndSeed) {
  const std::vector<Row> rows = pairedRuns();
  const auto s = summarise(rows);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].goals, GoalCount(1));
  EXPECT_EQ(s[0].solved, 2u);
  EXPECT_DOUBLE_EQ(s[0].length.mean, 7.0);
  const Summary& four = s[1];
  EXPECT_EQ(four.runs, 3u);
  EXPECT_EQ(four.solved, 3u);
  EXPECT_DOUBLE_EQ(four.length.mean, 3.0);
  // Pairs: query 0 (50% shorter, 25% faster) and query 1 (40%, 50%); query 2 has no N = 1 path.
  EXPECT_EQ(four.length_improvement.n, 2u);
  EXPECT_NEAR(four.length_improvement.mean, 45.0, 1e-12);
  EXPECT_NEAR(four.time_improvement.mean, 37.5, 1e-12);
  EXPECT_NEAR(four.length_improvement.half_width, 12.706205 * std::sqrt(50.0) / std::sqrt(2.0),
              1e-4);
  EXPECT_DOUBLE_EQ(four.median_rank, 3.0);
  EXPECT_DOUBLE_EQ(four.rank_90, 4.0);
  EXPECT_DOUBLE_EQ(four.goal_count, 4.0);
}

// Issue 34: the intervals and tests a reviewer asks for, against values computed by hand.
TEST(Statistics, WilsonIntervalsMatchTheirFormula) {
  // 8 of 10: centre (0.8 + z^2/20) / (1 + z^2/10), half-width z sqrt(0.016 + z^2/400) / (1 +
  // z^2/10), z = 1.959964: [0.4902, 0.9433].
  const Bounds eight = wilsonInterval(8, 10);
  EXPECT_NEAR(eight.lo, 0.49016, 1e-4);
  EXPECT_NEAR(eight.hi, 0.94332, 1e-4);
  // All solved: the upper end is 1, the lower end n / (n + z^2).
  const Bounds all = wilsonInterval(25, 25);
  EXPECT_DOUBLE_EQ(all.hi, 1.0);
  EXPECT_NEAR(all.lo, 25.0 / (25.0 + 1.959964 * 1.959964), 1e-6);
  EXPECT_DOUBLE_EQ(wilsonInterval(0, 10).lo, 0.0);
  EXPECT_TRUE(std::isnan(wilsonInterval(0, 0).lo));
}

TEST(Statistics, TTestPValuesAndHolmsAdjustment) {
  // 1..5: mean 3, standard error sqrt(2.5 / 5), t = 4.2426 on 4 degrees of freedom: p = 0.0132.
  EXPECT_NEAR(tTestPValue({1, 2, 3, 4, 5}), 0.013235, 1e-5);
  EXPECT_NEAR(tTestPValue({-1, -2, -3, -4, -5}), 0.013235, 1e-5);  // two-sided
  EXPECT_TRUE(std::isnan(tTestPValue({1.0})));
  EXPECT_EQ(tTestPValue({2.0, 2.0, 2.0}), 0.0);
  EXPECT_EQ(tTestPValue({0.0, 0.0}), 1.0);
  // Holm: sorted 0.005, 0.01, 0.03, 0.04 times 4, 3, 2, 1, made monotone; a NaN is no test.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto h = holmAdjusted({0.01, 0.04, nan, 0.03, 0.005});
  ASSERT_EQ(h.size(), 5u);
  EXPECT_NEAR(h[0], 0.03, 1e-12);
  EXPECT_NEAR(h[1], 0.06, 1e-12);
  EXPECT_TRUE(std::isnan(h[2]));
  EXPECT_NEAR(h[3], 0.06, 1e-12);
  EXPECT_NEAR(h[4], 0.02, 1e-12);
  EXPECT_EQ(holmAdjusted({0.6, 0.7})[1], 1.0);  // at most 1
}

TEST(Statistics, TheBootstrapIntervalIsSeededAndHoldsTheMean) {
  const std::vector<double> skewed = {2, 3, 3, 4, 5, 6, 8, 12, 20, 45};  // mean 10.8
  const Bounds a = bootstrapInterval(skewed), b = bootstrapInterval(skewed);
  EXPECT_EQ(a.lo, b.lo);  // the same resamples for the same seed
  EXPECT_EQ(a.hi, b.hi);
  EXPECT_LT(a.lo, 10.8);
  EXPECT_GT(a.hi, 10.8);
  EXPECT_GT(a.lo, 2.0);
  EXPECT_LT(a.hi, 45.0);
  // Skewed to the right: the interval reaches farther above the mean than below.
  EXPECT_GT(a.hi - 10.8, 10.8 - a.lo);
  // About as wide as the t-interval on symmetric data (within a fifth).
  std::vector<double> even;
  for (int i = 0; i < 40; ++i) even.push_back(static_cast<double>(i % 10));
  const Bounds e = bootstrapInterval(even);
  const Interval t = meanInterval(even);
  EXPECT_NEAR(e.hi - e.lo, 2.0 * t.half_width, 0.2 * 2.0 * t.half_width);
  const Bounds constant = bootstrapInterval({3.0, 3.0, 3.0});
  EXPECT_EQ(constant.lo, 3.0);
  EXPECT_EQ(constant.hi, 3.0);
  EXPECT_TRUE(std::isnan(bootstrapInterval({1.0}).lo));
  EXPECT_NE(bootstrapInterval(skewed, 10000, 2).lo, a.lo);
}

// The summary carries them: success with Wilson's interval, the improvement's bootstrap interval,
// p-value and Holm's adjustment over the planner's N and checkpoints.
TEST(Summarise, CarriesSuccessIntervalsBootstrapAndHolm) {
  const std::vector<Row> rows = pairedRuns();
  const auto s = summarise(rows);
  ASSERT_EQ(s.size(), 2u);
  const Bounds w = wilsonInterval(2, 3);
  EXPECT_EQ(s[0].success.lo, w.lo);
  EXPECT_EQ(s[0].success.hi, w.hi);
  EXPECT_TRUE(std::isnan(s[0].length_improvement_p));  // N = 1 is the baseline
  EXPECT_DOUBLE_EQ(s[1].length_improvement_p, tTestPValue({50.0, 40.0}));
  EXPECT_DOUBLE_EQ(s[1].length_improvement_p_holm, s[1].length_improvement_p);  // one test
  EXPECT_EQ(s[1].length_improvement_bootstrap.lo, bootstrapInterval({50.0, 40.0}).lo);
  const std::string csv = formatSummaryCsv(s);
  EXPECT_NE(csv.find(",success_rate,success_ci95_lo,success_ci95_hi,length_improvement_boot_lo,"),
            std::string::npos);
  EXPECT_NE(csv.find("length_improvement_p_holm,time_improvement_p,time_improvement_p_holm\n"),
            std::string::npos);
}

// The best known path of a query is its shortest over every run and checkpoint, whatever the
// rows' order; of equal lengths, the least run id's.
TEST(BestKnownPaths, AreEachQuerysShortestInAnyOrder) {
  std::vector<Row> rows = pairedRuns();
  Row tie = row(1, "4", true, 6.0, 2.5, 1);
  tie.key.planner = "A";  // "t/1/A/..." < "t/1/P/...": it wins the tie
  rows.push_back(tie);
  const auto best = bestKnownPaths(rows);
  ASSERT_EQ(best.size(), 3u);
  EXPECT_EQ(best[0].query, 0u);
  EXPECT_DOUBLE_EQ(best[0].path_length, 2.0);
  EXPECT_EQ(best[0].goal_rank, 3);
  EXPECT_EQ(best[1].run.planner, "A");
  EXPECT_EQ(best[1].goal_rank, 1);
  EXPECT_EQ(best[2].goal_rank, 4);
  std::reverse(rows.begin(), rows.end());
  const auto reversed = bestKnownPaths(rows);
  for (std::size_t i = 0; i < best.size(); ++i) {
    EXPECT_EQ(reversed[i].run.id(), best[i].run.id());
  }
  // One query of three ends at the closest goal: Wilson's interval of 1/3 is 6.1-79.2%.
  EXPECT_EQ(formatBestPathsLines(best),
            "- `t`: the best known path (the shortest of every run here) ends at the closest goal "
            "on 1 of 3 solved queries (33%, 95% 6-79%); best_paths.csv has each query's.\n");
  EXPECT_EQ(formatBestPathsCsv(best).rfind(
                "task,query,path_length,goal_rank,planner,select,goals,seed,checkpoint\n"
                "t,0,2,3,P,random,4,1,10\n",
                0),
            0u);
}

TEST(Rows, ReadBackExactly) {
  Row r = row(3, "4", true, 1.0 / 3.0, 0.1, 2);
  r.time_to_first = 0.125;
  r.elapsed = 0.3;
  r.iterations = 77;
  const Row back = parseRow(formatRow(r), "x:2");
  EXPECT_EQ(formatRow(back), formatRow(r));
  EXPECT_EQ(back.path_length, r.path_length);
  const Row failed = parseRow(formatRow(row(3, "1", false, 0, 0, 0)), "x:3");
  EXPECT_FALSE(failed.solved);
  try {
    parseRow("t,1,P,random,4,4,1,iterations,10,1,abc,0.1,2,77,,0.3,1.5,1.2,0123456789abcdef",
             "runs.csv:9");
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_STREQ(e.what(), "runs.csv:9: path_length: 'abc' is not a number");
  }
  EXPECT_THROW(parseRow("t,1,P", "runs.csv:2"), std::exception);
  // The task digest is the row's provenance; a file written before digests has none.
  const std::string legacy = "t,1,P,random,4,4,1,iterations,10,1,2.5,0.1,2,77,,0.3,1.5,1.2";
  EXPECT_EQ(parseRow(legacy, "old.csv:2", true).task_digest, "");
  EXPECT_EQ(parseRow(legacy + ",0123456789abcdef", "new.csv:2").task_digest, "0123456789abcdef");
  auto error = [](const std::string& line) {
    try {
      parseRow(line, "runs.csv:4");
    } catch (const DataError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error(legacy), "runs.csv:4: expected 19 fields, found 18");
  EXPECT_EQ(error(legacy + ",0123456789ABCDEF"),
            "runs.csv:4: task_digest: '0123456789ABCDEF' is not a task digest (16 hex digits)");
  // A NUL byte in a label (issue 32): strchr found the terminator, so it passed.
  std::string nul = legacy + ",0123456789abcdef";
  nul.insert(1, 1, '\0');
  EXPECT_EQ(error(nul),
            "runs.csv:4: task: 't?' holds a character other than letters, digits and _+*.#=-");
}

}  // namespace
}  // namespace multigoal::comparison
