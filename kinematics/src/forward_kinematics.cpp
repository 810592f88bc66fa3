#include "multigoal/kinematics/forward_kinematics.h"

#include <cmath>

#include "multigoal/core/errors.h"

namespace multigoal::kinematics {
namespace {

constexpr int kAlphaSign[kNumJoints] = {1, 0, 0, 1, -1, 0};

// A running frame as plain numbers: rotation columns x, y, z and origin p.
struct Frame {
  double x[3] = {1, 0, 0};
  double y[3] = {0, 1, 0};
  double z[3] = {0, 0, 1};
  double p[3] = {0, 0, 0};
};

// Applies one standard-DH step T_i = Rz(q) Tz(d) Tx(a) Rx(alpha) to the running frame,
// using that alpha is 0 or +-pi/2 on UR arms: right-multiplying by Rz mixes the first two
// columns, and Rx(+-pi/2) swaps the last two with a sign, so no 4x4 product is needed.
inline void dhStep(Frame& f, double c, double s, double d, double a, int alpha_sign) {
  double x[3];
  double y[3];
  for (int k = 0; k < 3; ++k) {
    x[k] = c * f.x[k] + s * f.y[k];
    y[k] = c * f.y[k] - s * f.x[k];
    f.p[k] += d * f.z[k] + a * x[k];
  }
  for (int k = 0; k < 3; ++k) {
    f.x[k] = x[k];
    if (alpha_sign > 0) {  // Rx(pi/2): y' = z, z' = -y
      f.y[k] = f.z[k];
      f.z[k] = -y[k];
    } else if (alpha_sign < 0) {  // Rx(-pi/2): y' = -z, z' = y
      f.y[k] = -f.z[k];
      f.z[k] = y[k];
    } else {
      f.y[k] = y[k];
    }
  }
}

inline void store(const Frame& f, Pose& pose) {
  auto& m = pose.matrix();
  for (int k = 0; k < 3; ++k) {
    m(k, 0) = f.x[k];
    m(k, 1) = f.y[k];
    m(k, 2) = f.z[k];
    m(k, 3) = f.p[k];
  }
  m.row(3) << 0.0, 0.0, 0.0, 1.0;
}

// The chain for all six joints; `visit(i, frame)` sees frame i + 1. Sines and cosines are
// computed up front, independent of each other, so their latencies overlap.
template <typename Visit>
inline void dhChain(const UrModel& model, const Configuration& q, Visit&& visit) {
  double c[kNumJoints];
  double s[kNumJoints];
  for (int i = 0; i < kNumJoints; ++i) {
    c[i] = std::cos(q[i]);
    s[i] = std::sin(q[i]);
  }
  const double d[kNumJoints] = {model.dh.d1, 0.0, 0.0, model.dh.d4, model.dh.d5, model.dh.d6};
  const double a[kNumJoints] = {0.0, model.dh.a2, model.dh.a3, 0.0, 0.0, 0.0};
  Frame f;
  for (int i = 0; i < kNumJoints; ++i) {
    dhStep(f, c[i], s[i], d[i], a[i], kAlphaSign[i]);
    visit(i, f);
  }
}

}  // namespace

LinkFrames forwardKinematics(const UrModel& model, const Configuration& q) {
  LinkFrames frames;
  frames[0].setIdentity();
  dhChain(model, q,
          [&](int i, const Frame& f) { store(f, frames[static_cast<std::size_t>(i + 1)]); });
  return frames;
}

Pose flangePose(const UrModel& model, const Configuration& q) {
  Pose pose;
  dhChain(model, q, [&](int i, const Frame& f) {
    if (i == kNumJoints - 1) store(f, pose);
  });
  return pose;
}

Eigen::Matrix<double, 6, kNumJoints> geometricJacobian(const LinkFrames& frames) {
  Eigen::Matrix<double, 6, kNumJoints> jacobian;
  const Eigen::Vector3d end = frames[kNumJoints].translation();
  for (int i = 0; i < kNumJoints; ++i) {
    const auto& f = frames[static_cast<std::size_t>(i)];
    const Eigen::Vector3d axis = f.linear().col(2);
    jacobian.block<3, 1>(0, i) = axis.cross(end - f.translation());
    jacobian.block<3, 1>(3, i) = axis;
  }
  return jacobian;
}

Eigen::Matrix<double, 3, kNumJoints> pointJacobian(const LinkFrames& frames, int link,
                                                   const Eigen::Vector3d& point_B) {
  if (link < 1 || link > kNumJoints) {
    throw InvalidArgument("pointJacobian: link must be in 1..6, got " + std::to_string(link));
  }
  Eigen::Matrix<double, 3, kNumJoints> jacobian = Eigen::Matrix<double, 3, kNumJoints>::Zero();
  for (int i = 0; i < link; ++i) {
    const auto& f = frames[static_cast<std::size_t>(i)];
    jacobian.col(i) = f.linear().col(2).cross(point_B - f.translation());
  }
  return jacobian;
}

}  // namespace multigoal::kinematics
