#include "multigoal/comparison/runs_file.h"

#include <gtest/gtest.h>

#include <sstream>

#include <filesystem>
#include <fstream>
#include <set>

#include "multigoal/comparison/sweep.h"
#include "multigoal/core/errors.h"
#include "scratch_dir.h"

namespace multigoal::comparison {
namespace {
namespace fs = std::filesystem;

Row row(std::size_t query, double checkpoint, double length) {
  Row r;
  r.key = {"cubicle", query, "RRTConnect*+S", goalsets::Selection::kClosest, GoalCount(5), 1};
  r.goal_count = 5;
  r.budget = BudgetUnit::kIterations;
  r.checkpoint = checkpoint;
  r.solved = length > 0.0;
  r.path_length = length;
  r.execution_time = length / 2.0;
  r.goal_rank = 1;
  r.iterations = static_cast<std::uint64_t>(checkpoint);
  r.time_to_first = 0.01;
  r.elapsed = checkpoint / 1000.0;
  r.lower_bound = 1.0;
  r.lower_bound_all = 1.0;
  return r;
}

class RunsFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = multigoal::tests::scratchDir() / "runs_file";
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // DIR/NAME/runs.csv with the header, `rows` and `tail` (a torn line, say), and a sweep.txt.
  std::string shard(const std::string& name, const std::vector<Row>& rows,
                    const std::string& tail = "") {
    fs::create_directories(dir_ / name);
    std::ofstream((dir_ / name / "sweep.txt").string())
        << "budget: iterations\ncheckpoints: 10,20\n";
    std::ofstream out((dir_ / name / "runs.csv").string());
    out << csvHeader() << '\n';
    for (const Row& r : rows) out << formatRow(r) << '\n';
    out << tail;
    return (dir_ / name).string();
  }
  fs::path dir_;
};

// Issue 17: each run keeps its path in a file of its own. Planner names that one escape-less
// stem would join ('*' and "star", '+' '_' '.' alike) get distinct files, one file name each
// (no separator, no '/'), under DIR/paths.
TEST(RunPathFile, NoTwoRunsShareAFile) {
  std::set<std::string> files;
  const std::vector<std::string> planners = {"RRT*",    "RRTstar", "RRT_star", "a+b", "a_b",
                                             "a.b",     "a#b",     "a=b",      "a-b", "a__b",
                                             "a_plusb", "ab",      "a/b",      "a..b"};
  for (const auto& planner : planners) {
    for (const auto task : {"cubicle", "vine", "cubicle.x"}) {
      RunKey key{task, 3, planner, goalsets::Selection::kClosest, GoalCount(5), 1};
      const fs::path file = runPathFile("/sweep", key);
      EXPECT_EQ(file.parent_path(), fs::path("/sweep/paths")) << planner;
      EXPECT_EQ(file.extension(), ".csv");
      files.insert(file.string());
      // Another field, another file.
      key.query = 33;
      files.insert(runPathFile("/sweep", key));
      key.goals = GoalCount::all();
      files.insert(runPathFile("/sweep", key));
    }
  }
  EXPECT_EQ(files.size(), planners.size() * 3 * 3);
  const RunKey star{"cubicle", 3, "RRTConnect*+S", goalsets::Selection::kClosest, GoalCount(5), 2};
  EXPECT_EQ(runPathFile("d", star), "d/paths/cubicle.3.RRTConnect_star_plusS.closest.5.2.csv");
}

// A row reads back to the same line, to the bit.
TEST(Rows, FormatAndParseRoundTrip) {
  Row r = row(3, 20, 4.123456789012345);
  r.time_to_first = 1.0 / 3.0;
  const std::string line = formatRow(r);
  EXPECT_EQ(formatRow(parseRow(line, "x:2")), line);
  Row failed = row(3, 20, 0.0);
  EXPECT_EQ(formatRow(parseRow(formatRow(failed), "x:2")), formatRow(failed));
}

// Issue 33: the header names the times as summary.json does; a file written before (its
// columns the same, time_to_first and elapsed) is read for one release, rows alike.
TEST_F(RunsFileTest, TheHeaderSpeaksSummaryJsonsNamesAndReadsThePreviousOnes) {
  EXPECT_EQ(csvHeader(),
            "task,query,planner,select,goals,goal_count,seed,budget,checkpoint,solved,path_length,"
            "execution_time,goal_rank,iterations,time_to_first_solution,planning_time,lower_bound,"
            "lower_bound_all,task_digest");
  EXPECT_EQ(previousCsvHeader(),
            "task,query,planner,select,goals,goal_count,seed,budget,checkpoint,solved,path_length,"
            "execution_time,goal_rank,iterations,time_to_first,elapsed,lower_bound,"
            "lower_bound_all,task_digest");
  EXPECT_EQ(legacyCsvHeader() + ",task_digest", previousCsvHeader());
  const std::string d = (dir_ / "previous").string();
  fs::create_directories(d);
  Row r = row(0, 10, 5.0);
  r.time_to_first = 0.25;
  r.task_digest = "0123456789abcdef";
  Row later = row(0, 20, 4.0);
  later.task_digest = r.task_digest;
  {
    std::ofstream out(d + "/runs.csv");
    out << previousCsvHeader() << '\n' << formatRow(r) << '\n' << formatRow(later) << '\n';
  }
  const RunsFile f = readRunsFile(d + "/runs.csv", 2);
  ASSERT_EQ(f.order.size(), 1u);
  EXPECT_EQ(f.runs.at(f.order[0]).front().time_to_first, 0.25);
  EXPECT_EQ(formatRow(f.runs.at(f.order[0]).front()), formatRow(r));
  // A field's error names the column as the header now does.
  std::vector<std::string> fields;
  std::stringstream line(formatRow(r));
  for (std::string field; std::getline(line, field, ',');) fields.push_back(field);
  ASSERT_EQ(fields.size(), 19u);
  fields[15] = "x";
  std::string bad;
  for (const auto& field : fields) bad += (bad.empty() ? "" : ",") + field;
  try {
    parseRow(bad, "x:2");
    ADD_FAILURE() << "a planning_time of 'x' was read";
  } catch (const DataError& e) {
    EXPECT_EQ(std::string(e.what()), "x:2: planning_time: 'x' is not a number");
  }
}

// Resuming keeps complete runs only and says the file must be rewritten.
TEST_F(RunsFileTest, ResumeDropsIncompleteRunsAndATornLine) {
  const std::string torn = formatRow(row(2, 10, 5.0)).substr(0, 20);
  const std::string d = shard(
      "a", {row(0, 10, 5.0), row(0, 20, 4.0), row(1, 10, 6.0), row(2, 10, 5.5), row(2, 20, 5.0)},
      torn);
  const RunsFile f = readRunsFile(d + "/runs.csv", 2);
  EXPECT_TRUE(f.torn);
  ASSERT_EQ(f.order.size(), 2u);  // query 1 has one checkpoint of two
  EXPECT_EQ(f.order[0], "cubicle/0/RRTConnect*+S/closest/5/1");
  EXPECT_EQ(f.order[1], "cubicle/2/RRTConnect*+S/closest/5/1");
  EXPECT_EQ(f.runs.at(f.order[1]).back().path_length, 5.0);
  const RunsFile whole =
      readRunsFile(shard("b", {row(0, 10, 5.0), row(0, 20, 4.0)}) + "/runs.csv", 2);
  EXPECT_FALSE(whole.torn);
  std::ofstream((dir_ / "empty.csv").string());
  EXPECT_TRUE(readRunsFile((dir_ / "empty.csv").string(), 2).torn);
}

// A run at one checkpoint twice is refused with both lines, by the report's reader and the
// sweep's alike.
TEST_F(RunsFileTest, ARunCountedTwiceIsAnError) {
  const std::string d = shard("a", {row(0, 10, 5.0), row(0, 20, 4.0), row(0, 10, 5.0)});
  const std::string expected = d +
                               "/runs.csv:4: run cubicle/0/RRTConnect*+S/closest/5/1 at "
                               "checkpoint 10 is already on line 2 (a run counted twice)";
  for (int reader = 0; reader < 2; ++reader) {
    try {
      if (reader == 0) readRows(d + "/runs.csv");
      if (reader == 1) readRunsFile(d + "/runs.csv", 2);
      ADD_FAILURE() << "reader " << reader << " accepted a duplicate";
    } catch (const DataError& e) {
      EXPECT_EQ(std::string(e.what()), expected);
    }
  }
}

// Shards join in input order; the same run in two shards must agree to the bit, and when it
// does not nothing is written.
TEST_F(RunsFileTest, MergeJoinsShardsAndRefusesDisagreement) {
  const std::string a = shard("a", {row(0, 10, 5.0), row(0, 20, 4.0)});
  const std::string b =
      shard("b", {row(1, 10, 6.0), row(1, 20, 6.0), row(0, 10, 5.0), row(0, 20, 4.0)});
  mergeRuns({a, b + "/runs.csv"}, (dir_ / "merged").string());
  const auto rows = readRows((dir_ / "merged" / "runs.csv").string());
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].key.query, 0u);
  EXPECT_EQ(rows[2].key.query, 1u);
  const std::string c = shard("c", {row(0, 10, 5.0), row(0, 20, 3.9)});
  try {
    mergeRuns({a, c}, (dir_ / "merged2").string());
    ADD_FAILURE() << "disagreeing shards were merged";
  } catch (const DataError& e) {
    EXPECT_EQ(std::string(e.what()), c +
                                         "/runs.csv: run cubicle/0/RRTConnect*+S/closest/5/1 "
                                         "differs from the same run in " +
                                         a + "/runs.csv");
  }
  EXPECT_FALSE(fs::exists(dir_ / "merged2"));
  EXPECT_THROW(mergeRuns({(dir_ / "nowhere").string()}, (dir_ / "m3").string()), DataError);
}

}  // namespace
}  // namespace multigoal::comparison
