#pragma once
/// \file
/// \brief The 3D page of a sweep (`compare --view`, `report --view`): one of its queries with,
/// for each planner at the sweep's smallest and largest N, the path of its median run (and of
/// its best, with several seeds), drawn by multigoal::view from the path files the sweep keeps
/// (runPathFile).

#include <optional>
#include <string>
#include <vector>

#include "multigoal/tasks/task.h"

namespace multigoal::comparison {

/// \brief Writes DIR/view.html (atomically) from DIR/runs.csv and DIR/paths/, and returns its
/// path. The query is `query` (a task index; default the lowest of the runs'), the selection
/// closest where the sweep has it (else random), the runs those at the last checkpoint. For each
/// planner and N, the solved runs are ordered by length: the median (the lower of two) is
/// drawn, and the shortest too when it is another run. At most view::kMaxPaths paths: the
/// largest N's medians first, then the smallest N's, then the shortest; one line in `warnings`
/// says which were left out, and one for each planner and N without a solved run or whose
/// path file is missing or unreadable. `task` is the sweep's task; nullptr loads it by the
/// name its runs give (tasks::task).
/// Throws DataError for a missing or malformed runs file and when no path can be drawn (no
/// run of that query, none solved, no path file); InvalidArgument for a query not in the task.
std::string writeSweepView(const std::string& dir, const tasks::Task* task,
                           std::optional<std::size_t> query, std::vector<std::string>& warnings);

}  // namespace multigoal::comparison
