#include "multigoal/comparison/statistics.h"

#include <gtest/gtest.h>

#include <cmath>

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

// The improvement over one goal pairs runs by query and seed, over those solved both ways.
TEST(Summarise, PairsTheImprovementByQueryAndSeed) {
  const std::vector<Row> rows = {row(0, "1", true, 4.0, 2.0, 1),  row(1, "1", true, 10.0, 5.0, 1),
                                 row(2, "1", false, 0.0, 0.0, 0), row(0, "4", true, 2.0, 1.5, 3),
                                 row(1, "4", true, 6.0, 2.5, 2),  row(2, "4", true, 1.0, 1.0, 4)};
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
