#pragma once
/// \file
/// \brief What `multigoal compare` and `multigoal report` write from a runs file: the summary
/// (summary.csv, summary.md), the plots (gnuplot, PNG and SVG) and OMPL benchmark logs of
/// every family's runs.

#include <string>
#include <vector>

#include "multigoal/comparison/statistics.h"

namespace multigoal::comparison {

struct ReportFiles {
  std::vector<std::string> written;  ///< Paths, in the order written.
  std::string table;                 ///< The Markdown summary table.
  bool plotted = false;              ///< false when gnuplot is missing (plots skipped).
};

/// \brief Reads DIR/runs.csv and writes DIR/summary.csv, DIR/summary.md, DIR/plots/*.{png,svg}
/// (with the .dat and .gp files that made them) and DIR/ompl/*.log. Throws DataError when the
/// runs file is missing or malformed.
ReportFiles writeReport(const std::string& dir);

/// \brief The OMPL benchmark log (ompl::tools::Benchmark's own writer, so that
/// ompl_benchmark_statistics.py and Planner Arena read it) of every planner's runs (both
/// families) of one task, selection and N at the last checkpoint; "" when there are none.
std::string omplBenchmarkLog(const std::vector<Row>& rows, const std::string& task,
                             goalsets::Selection select, GoalCount goals);

}  // namespace multigoal::comparison
