#pragma once
/// \file
/// \brief Closed-form inverse kinematics of UR-family arms, in the style of
/// K. P. Hawkins, "Analytic Inverse Kinematics for the Universal Robots UR-5/UR-10 Arms" (2013):
/// two shoulder branches (q1), two wrist branches (q5) and two elbow branches (q3).

#include <array>

#include "multigoal/kinematics/types.h"
#include "multigoal/kinematics/ur_model.h"

namespace multigoal::kinematics {

/// \brief Below this |sin q5| the wrist is singular: q4 and q6 turn about one axis and q6 is
/// taken from the caller's hint.
inline constexpr double kWristSingularityThreshold = 1e-9;

/// \brief Up to 8 IK solutions, each tagged with its branch.
struct IkSolutions {
  static constexpr int kMaxSolutions = 8;
  std::array<Configuration, kMaxSolutions> q;  ///< Solutions, joints wrapped to [-pi, pi).
  /// \brief Branch code of each solution: 4 * shoulder + 2 * wrist + elbow, each bit 0 or 1.
  /// Stable across poses, so it names "the same arm posture" for nearby poses.
  std::array<int, kMaxSolutions> branch{};
  int count = 0;

  bool empty() const { return count == 0; }
  const Configuration* begin() const { return q.data(); }
  const Configuration* end() const { return q.data() + count; }
};

/// \brief All IK solutions for the flange pose X_BF (DH frame 6 in the DH base frame).
/// Branches that do not exist (wrist centre inside the shoulder-offset cylinder, elbow out of
/// reach) are skipped; an unreachable pose gives an empty result. At a wrist singularity
/// (|sin q5| < kWristSingularityThreshold) q6 is set to `q6_hint` and one wrist branch is kept.
/// Does not check joint limits: equivalent configurations (goalsets/) place solutions in them.
IkSolutions inverseKinematics(const UrModel& model, const Pose& X_BF, double q6_hint = 0.0);

}  // namespace multigoal::kinematics
