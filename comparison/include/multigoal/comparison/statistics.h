#pragma once
/// \file
/// \brief Summary statistics of a sweep: means with 95% confidence intervals (Student's t),
/// and the improvement over one goal in percent, paired by query and seed.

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

/// \brief One group: task, planner, selection, N and checkpoint.
struct Summary {
  std::string task, planner;
  goalsets::Selection select = goalsets::Selection::kClosest;
  GoalCount goals = GoalCount(1);
  BudgetUnit budget = BudgetUnit::kSeconds;
  double checkpoint = 0.0;
  double goal_count = 0.0;  ///< Mean goals handed to the planner (N, or the set's size).
  std::size_t runs = 0, solved = 0;
  Interval length;          ///< Over solved runs (rad).
  Interval execution_time;  ///< Over solved runs (s).
  /// \brief 100 (1 - x_N / x_1) over the (query, seed) pairs solved with both N and one goal.
  Interval length_improvement, time_improvement;
  /// \brief path_length / lower_bound and / lower_bound_all over solved runs: how far from the
  /// straight line to the nearest goal (of the selection, of the whole set) the paths are.
  Interval gap, gap_all;
  double median_rank = 0.0;
  double rank_90 = 0.0;  ///< 90th percentile of the goal ranks used.
  Interval time_to_first;
};

std::vector<Summary> summarise(const std::vector<Row>& rows);

/// \brief summary.csv text: one line per group.
std::string formatSummaryCsv(const std::vector<Summary>& summaries);
/// \brief A Markdown table of the groups at each task's last checkpoint.
std::string formatSummaryTable(const std::vector<Summary>& summaries);

}  // namespace multigoal::comparison
