#include "multigoal/kinematics/pose.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "multigoal/core/errors.h"

namespace multigoal::kinematics {

Eigen::VectorXd powerOfTwoScaled(const Eigen::VectorXd& v) {
  const double scale = v.size() > 0 ? v.cwiseAbs().maxCoeff() : 0.0;
  if (!std::isfinite(scale)) return v * std::numeric_limits<double>::quiet_NaN();
  if (!(scale > 0.0)) return v;
  const int e = std::ilogb(scale);
  // scalbn per component, not a multiplication by 2^-e: that factor overflows for subnormals.
  return v.unaryExpr([e](double c) { return std::scalbn(c, -e); });
}

Pose poseFromPositionQuaternion(double x, double y, double z, double qw, double qx, double qy,
                                double qz) {
  for (double v : {x, y, z, qw, qx, qy, qz}) {
    if (!std::isfinite(v)) throw InvalidArgument("pose has a value that is not finite");
  }
  // Scaled by a power of two before the norm (which changes no bit of the normalised result),
  // so that components near the largest double do not overflow it into a zero rotation.
  const double scale = std::max({std::abs(qw), std::abs(qx), std::abs(qy), std::abs(qz)});
  if (!(scale > 0.0)) throw InvalidArgument("pose quaternion has zero norm");
  const int exponent = std::ilogb(scale);
  const Eigen::VectorXd q = powerOfTwoScaled(Eigen::Vector4d(qw, qx, qy, qz));
  Eigen::Quaterniond quat(q[0], q[1], q[2], q[3]);
  if (std::scalbn(quat.norm(), exponent) < 1e-12) {
    throw InvalidArgument("pose quaternion has zero norm");
  }
  quat.normalize();
  Pose pose = Pose::Identity();
  pose.linear() = quat.toRotationMatrix();
  pose.translation() = Eigen::Vector3d(x, y, z);
  return pose;
}

double translationError(const Pose& a, const Pose& b) {
  return (a.translation() - b.translation()).norm();
}

double rotationError(const Pose& a, const Pose& b) {
  const Eigen::Matrix3d r = a.linear().transpose() * b.linear();
  // atan2 form: accurate near 0 and pi, unlike acos of the trace.
  const Eigen::Vector3d axis(r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1));
  return std::atan2(0.5 * axis.norm(), 0.5 * (r.trace() - 1.0));
}

Configuration wrapToPi(const Configuration& q) {
  Configuration w;
  for (int i = 0; i < kNumJoints; ++i) w[i] = wrapToPi(q[i]);
  return w;
}

}  // namespace multigoal::kinematics
