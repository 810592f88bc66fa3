#pragma once
// The sweep's figures as gnuplot scripts and their data (internal to report).
#include <string>
#include <vector>

#include "multigoal/comparison/runs_file.h"
#include "multigoal/comparison/statistics.h"

namespace multigoal::comparison {

/// \brief One figure: `stem`.dat holds `data`, `stem`.gp the `script` that draws it from that
/// file into `stem`.png or `stem`.svg (gnuplot -e "fmt='png'; tmp='SUFFIX'" writes
/// `stem`.FMT SUFFIX). Nothing of a label reaches the script but as a gnuplot string literal.
struct Figure {
  std::string stem;
  std::string data;
  std::string script;
  std::string task;
  std::string caption;  ///< One sentence for the task's page of figures.
};

/// \brief Every task's figures, per planner: length, execution time, success and time to the
/// first path against N at the budget with the improvements over N = 1 beside them; those
/// improvements against N at every checkpoint; the density of the goal rank the best path ends
/// at over the budget (every run, the largest N); mean length over the budget; and every
/// planner on one chart.
std::vector<Figure> figures(const std::vector<Summary>& summaries, const std::vector<Row>& rows);

/// \brief A Markdown page of `task`'s figures (links to plots/STEM.png with their captions),
/// written as DIR/figuresPageName(task).
std::string figuresPage(const std::string& task, const std::vector<Figure>& all);
std::string figuresPageName(const std::string& task);

}  // namespace multigoal::comparison
