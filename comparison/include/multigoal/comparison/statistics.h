#pragma once
/// \file
/// \brief Summary statistics of a sweep: means with 95% confidence intervals (Student's t, and
/// the percentile bootstrap for the paired improvements, which are ratios and skewed), success
/// rates with Wilson intervals, and the improvement over one goal in percent, paired by query
/// and seed, with its p-value and Holm's adjustment over a planner's many comparisons.

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "multigoal/comparison/runs_file.h"

namespace multigoal::comparison {

/// \brief Mean and the half-width of its 95% interval, mean ± t(0.975, n-1) s / sqrt(n);
/// half-width NaN below two values.
struct Interval {
  double mean = 0.0;
  double half_width = 0.0;
  std::size_t n = 0;
};
Interval meanInterval(const std::vector<double>& values);

/// \brief The ends of an interval; NaN where there is none.
struct Bounds {
  double lo = std::numeric_limits<double>::quiet_NaN();
  double hi = std::numeric_limits<double>::quiet_NaN();
};

/// \brief The 95% percentile bootstrap interval of the mean: the 2.5th and 97.5th percentiles
/// of the means of `resamples` resamples with replacement, drawn by core's Random from `seed`
/// (the same interval on every machine). NaN below two values.
Bounds bootstrapInterval(const std::vector<double>& values, std::size_t resamples = 10000,
                         std::uint64_t seed = 1);

/// \brief The 95% Wilson score interval of the proportion successes / n (Wilson 1927); NaN for
/// n = 0.
Bounds wilsonInterval(std::size_t successes, std::size_t n);

/// \brief The two-sided p-value of Student's one-sample t-test that the mean of `values` is 0;
/// NaN below two values; 0 or 1 when they do not vary (all alike and non-zero, or all zero).
double tTestPValue(const std::vector<double>& values);

/// \brief Holm's step-down adjustment (Holm 1979) of a family of p-values, in their order: the
/// i-th smallest of m times (m - i + 1), made monotone, at most 1. NaNs are not tests: they stay
/// NaN and do not count in m.
std::vector<double> holmAdjusted(const std::vector<double>& p);

/// \brief One group: task, planner, selection, N and checkpoint.
struct Summary {
  std::string task, planner;
  goalsets::Selection select = goalsets::Selection::kClosest;
  GoalCount goals = GoalCount(1);
  BudgetUnit budget = BudgetUnit::kSeconds;
  double checkpoint = 0.0;
  double goal_count = 0.0;  ///< Mean goals handed to the planner (N, or the set's size).
  std::size_t runs = 0, solved = 0;
  Bounds success;           ///< Wilson's 95% interval of solved / runs.
  Interval length;          ///< Over solved runs (rad).
  Interval execution_time;  ///< Over solved runs (s).
  /// \brief 100 (1 - x_N / x_1) over the (query, seed) pairs solved with both N and one goal.
  Interval length_improvement, time_improvement;
  /// \brief Their 95% percentile bootstrap intervals.
  Bounds length_improvement_bootstrap, time_improvement_bootstrap;
  /// \brief Their two-sided t-test p-values (mean 0), and Holm's adjustment over the family of
  /// the task's planner and selection: every N above one at every checkpoint.
  double length_improvement_p = std::numeric_limits<double>::quiet_NaN();
  double length_improvement_p_holm = std::numeric_limits<double>::quiet_NaN();
  double time_improvement_p = std::numeric_limits<double>::quiet_NaN();
  double time_improvement_p_holm = std::numeric_limits<double>::quiet_NaN();
  /// \brief path_length / lower_bound and / lower_bound_all over solved runs: how far from the
  /// straight line to the nearest goal (of the selection, of the whole set) the paths are.
  Interval gap, gap_all;
  double median_rank = 0.0;
  double rank_90 = 0.0;  ///< 90th percentile of the goal ranks used.
  Interval time_to_first;
};

std::vector<Summary> summarise(const std::vector<Row>& rows);

/// \brief The shortest path any run of a query found (over every planner, selection, N, seed
/// and checkpoint of the rows) and the rank of the goal it ends at: 1 when the closest goal
/// configuration to the start was the best one known.
struct BestPath {
  std::string task;
  std::size_t query = 0;
  double path_length = 0.0;  ///< rad
  int goal_rank = 0;
  RunKey run;               ///< The run that found it (of equal lengths, the least run id).
  double checkpoint = 0.0;  ///< Its first checkpoint with that path.
};
/// \brief One per task and query that some row solved: tasks in the order they first appear,
/// queries ascending. Each one is the same for the same rows in any order.
std::vector<BestPath> bestKnownPaths(const std::vector<Row>& rows);
/// \brief best_paths.csv text: one line per task and query.
std::string formatBestPathsCsv(const std::vector<BestPath>& best);
/// \brief Per task, a Markdown line: on how many of its solved queries the best known path ends
/// at the closest goal, with Wilson's 95% interval.
std::string formatBestPathsLines(const std::vector<BestPath>& best);

/// \brief summary.csv text: one line per group.
std::string formatSummaryCsv(const std::vector<Summary>& summaries);
/// \brief A Markdown table of the groups at each task's last checkpoint.
std::string formatSummaryTable(const std::vector<Summary>& summaries);

}  // namespace multigoal::comparison
