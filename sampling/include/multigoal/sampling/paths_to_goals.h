#pragma once
/// \file
/// \brief Feasible paths to several distinct goals of one goal set, for seeding a local method
/// in more than one homotopy class and at more than one goal (issue 14 item 4). Each path is
/// RRTConnect+S's (OMPL's RRTConnect from empty trees, then OMPL's short-cuts) to the goals not
/// yet reached: after each path the goal it reached leaves the set, so the next run ends
/// elsewhere, often on another IK branch or on the other side of an obstacle.

#include <ompl/base/SpaceInformation.h>
#include <cstdint>
#include <functional>
#include <vector>

#include "multigoal/goalsets/goal_set.h"
#include "multigoal/kinematics/types.h"

namespace multigoal::sampling {

struct PathToGoal {
  kinematics::Path path;  ///< Start first, a goal configuration of the set last.
  std::size_t goal = 0;   ///< Index of that goal in the set given.
};

/// \brief Up to `count` paths from `start` to distinct goals of `goals`, in the order found.
/// `stop_run` is the termination condition of one run, asked with the run's index; it is asked
/// again from the next run's first evaluation (callers count evaluations or check a clock). The
/// runs end at the first that finds no path, or once every goal has been reached. `seed` seeds
/// the short-cuts; the state samplers are seeded on the space (seedStateSamplers), so a run is
/// repeatable for a seed when `stop_run` is. `si` must be set up with the world's checkers
/// (makeProblem's); `start` must be valid.
std::vector<PathToGoal> pathsToDistinctGoals(const ompl::base::SpaceInformationPtr& si,
                                             const kinematics::Configuration& start,
                                             const goalsets::GoalSet& goals, std::size_t count,
                                             std::uint64_t seed,
                                             const std::function<bool(std::size_t)>& stop_run);

}  // namespace multigoal::sampling
