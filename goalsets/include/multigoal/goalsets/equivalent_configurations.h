#pragma once
/// \file
/// \brief Equivalent configurations: q + 2 pi k (k an integer per joint) inside joint limits.
/// They put every link in the same place but are distinct points of configuration space.

#include <array>
#include <vector>

#include "multigoal/goalsets/joint_limits.h"

namespace multigoal::goalsets {

/// \brief For each joint, the integers k with lower <= q + 2 pi k < upper, ascending.
std::array<std::vector<int>, kinematics::kNumJoints> equivalentShifts(const Configuration& q,
                                                                      const JointLimits& limits);

/// \brief The number of equivalent configurations: the product of the per-joint counts
/// (equation 1 of Paulin et al.). Zero when some joint has no value inside its limits.
long long equivalentCount(const Configuration& q, const JointLimits& limits);

/// \brief Every equivalent configuration of `q` inside `limits`, including q itself when it is
/// inside. Ordered lexicographically by (k1, ..., k6), joint 1 slowest; the position in this
/// order is the configuration's equivalent index.
std::vector<Configuration> equivalentConfigurations(const Configuration& q,
                                                    const JointLimits& limits);

}  // namespace multigoal::goalsets
