#pragma once
/// \file
/// \brief What one planning run of any family returns: the path, its figures, the anytime
/// record and the best path at each checkpoint.

#include <cstdint>
#include <string>
#include <vector>

#include "multigoal/goalsets/goal_set.h"
#include "multigoal/kinematics/types.h"

namespace multigoal::planners {

struct PlanResult {
  enum class Status { kSolved, kNoPath };
  Status status = Status::kNoPath;
  std::string reason;  ///< OMPL's status: "Exact solution", "Timeout", "Invalid goal", ...
  /// \brief Paths (the result's and the checkpoints') that the exact referee
  /// (collision::PathReferee) rejected: always 0 unless a checker is wrong. A rejected path is
  /// not reported: the result is kNoPath with the referee's reason, a checkpoint has no path.
  int referee_rejections = 0;
  std::string planner;
  kinematics::Path path;       ///< Start first, a goal configuration last.
  double length = 0.0;         ///< Joint-space path length (rad).
  double planning_time = 0.0;  ///< Seconds the planner ran.
  double time_to_first_solution = -1.0;
  std::uint64_t iterations = 0;
  struct Progress {
    double time;
    double cost;
    int rank;
  };
  std::vector<Progress> progress;    ///< Each improvement of the best path.
  int goal_index = -1;               ///< Index in the goal set the path ends at.
  goalsets::GoalConfiguration goal;  ///< Its tags (ik_index, equivalent_index, rank).
  /// \brief The best path at each checkpoint (plan()'s `checkpoints`), from the one run.
  struct Snapshot {
    double at;  ///< The checkpoint, in the budget's unit (seconds or iterations).
    double time;
    std::uint64_t iterations;
    kinematics::Path path;  ///< Empty: no path yet.
    goalsets::GoalConfiguration goal;
  };
  std::vector<Snapshot> snapshots;

  bool solved() const { return status == Status::kSolved; }
};

}  // namespace multigoal::planners
