#pragma once
/// \file
/// \brief Path and trajectory files. A path CSV has one waypoint per row, columns q1..qN, and
/// an optional header row (q1,q2,...); a trajectory CSV has t, q1..qN, qd1..qdN, qdd1..qdN.

#include <string>

#include "multigoal/trajectory/path.h"
#include "multigoal/trajectory/time_optimal.h"

namespace multigoal::trajectory {

/// \brief Reads a path CSV with `joints` columns. Throws DataError "FILE:LINE: problem" for a
/// wrong column count, a value that is not a finite number or is beyond 100 rad, or fewer than
/// two waypoints.
Waypoints readPathCsv(const std::string& file, int joints);

/// \brief Writes a path CSV (header q1..qN), atomically.
void writePathCsv(const Waypoints& path, const std::string& file);
/// \brief The same text into `out` (an AtomicFile's stream that commits with others).
void writePathCsv(const Waypoints& path, std::ostream& out);

/// \brief Writes sampled trajectory rows, atomically.
void writeTrajectoryCsv(const std::vector<TrajectorySample>& samples, const std::string& file);

}  // namespace multigoal::trajectory
