#pragma once
/// \file
/// \brief The 3D page of a sweep (`compare --view`, `report --view`): one of its queries with,
/// for each planner at the sweep's smallest and largest N, the path of its median run (and of
/// its shortest, with several seeds), drawn by multigoal::view from the path files the sweep
/// keeps (runPathFile).

#include <optional>
#include <string>
#include <vector>

#include "multigoal/tasks/task.h"

namespace multigoal::comparison {

/// \brief Writes DIR/view.html (atomically) from DIR/runs.csv and DIR/paths/ and returns its
/// path, or returns "" when there is nothing to draw, the reason in `warnings`.
///
/// The runs are those of `task` (nullptr: of the one task in the runs file, loaded by its name,
/// tasks::task), of query `query` (a task index; by default the lowest the runs hold), closest
/// selection where the sweep has it (else random), at the last checkpoint. For each planner at
/// the largest and the smallest N the solved runs are ordered by length: the median (the lower
/// of two) is drawn, and the shortest too when it is shorter. At most view::kMaxPaths paths:
/// the largest N's medians first, then the smallest N's, then the shortest. One line in
/// `warnings` for each planner and N without a solved run, each path file missing or not
/// drawable, and the paths left out.
///
/// Throws DataError for a missing or malformed runs file; InvalidArgument for a query the task
/// lacks or the runs do not hold, a runs file of several tasks with `task` null, or of a task
/// that is not a built-in one of that name (a file's: give the task). A task file that shares a
/// built-in's name is drawn as the built-in unless it is given.
std::string writeSweepView(const std::string& dir, const tasks::Task* task,
                           std::optional<std::size_t> query, std::vector<std::string>& warnings);

/// \brief Removes DIR/view.html when it is a regular file (a link or anything else is left);
/// whether it did. For callers whose runs are no longer the page's.
bool removeSweepView(const std::string& dir);

}  // namespace multigoal::comparison
