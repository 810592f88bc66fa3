#pragma once
/// \file
/// \brief For the task tests: whether a goal set holds a configuration up to whole turns.

#include <cmath>

#include "multigoal/goalsets/goal_set.h"
#include "multigoal/kinematics/pose.h"

namespace multigoal::tests {

/// \brief Whether some configuration of `set` equals `q` up to whole turns of each joint, to
/// 1e-6 rad (a joint goal turned into its pose and back by IK comes back to about 1e-12 rad).
inline bool holdsEquivalent(const goalsets::GoalSet& set, const kinematics::Configuration& q) {
  for (const auto& g : set) {
    bool same = true;
    for (int j = 0; j < 6; ++j) same = same && std::abs(kinematics::wrapToPi(g.q[j] - q[j])) < 1e-6;
    if (same) return true;
  }
  return false;
}

}  // namespace multigoal::tests
