#pragma once
/// \file
/// \brief Forward kinematics of UR-family arms: every link frame, and Jacobians.

#include <array>

#include "multigoal/kinematics/types.h"
#include "multigoal/kinematics/ur_model.h"

namespace multigoal::kinematics {

/// \brief Poses of the DH frames 0..6 in the base frame: frames[0] is the base (identity),
/// frames[i] is X_Bi, the frame that moves with link i; frames[6] is the flange.
using LinkFrames = std::array<Pose, kNumJoints + 1>;

/// \brief Every link frame for configuration `q`. Angles are used as given (no wrapping).
LinkFrames forwardKinematics(const UrModel& model, const Configuration& q);

/// \brief X_BF, the flange (frame 6) in the base.
Pose flangePose(const UrModel& model, const Configuration& q);

/// \brief The geometric Jacobian of the flange origin in the base frame: rows 0-2 map joint
/// rates to the linear velocity of the flange origin, rows 3-5 to the angular velocity.
Eigen::Matrix<double, 6, kNumJoints> geometricJacobian(const LinkFrames& frames);

/// \brief The 3x6 Jacobian of the velocity of `point_B` (a point in base coordinates, rigidly
/// attached to link `link`, 1..6) with respect to the joint rates; columns after `link` are zero.
/// The collision module uses it to turn workspace distance gradients into joint gradients.
Eigen::Matrix<double, 3, kNumJoints> pointJacobian(const LinkFrames& frames, int link,
                                                   const Eigen::Vector3d& point_B);

}  // namespace multigoal::kinematics
