#include "multigoal/kinematics/inverse_kinematics.h"

#include <algorithm>
#include <cmath>

#include "multigoal/kinematics/pose.h"

namespace multigoal::kinematics {
namespace {

// Relative slack for quantities that are at most 1 in exact arithmetic.
constexpr double kUnitSlack = 1e-10;

inline double clampUnit(double v) { return std::clamp(v, -1.0, 1.0); }

}  // namespace

// Derivation, frames as in forward_kinematics.cpp (standard DH, UR alphas):
//  * the wrist centre p5 = p - d6 z6 satisfies p5 . z1 = d4 with z1 = (s1, -c1, 0), which gives
//    the two shoulder branches q1 - atan2(p5y, p5x) = asin(d4 / r) or pi - asin(d4 / r);
//  * z5 = z6 and z5 . z1 = cos q5 give the two wrist branches;
//  * z1 seen in frame 6 is (c6 s5, -s6 s5, c5), so x6 . z1 and y6 . z1 give q6;
//  * frame 5's x and y follow from q6, frame 4's x axis and origin from q5 and d5; in frame 1
//    joints 2-4 form a planar 3R chain, solved with the two elbow branches.
// Sines and cosines are carried along instead of recomputed from angles, so the only
// transcendental calls are one atan2 per output angle.
IkSolutions inverseKinematics(const UrModel& model, const Pose& X_BF, double q6_hint) {
  IkSolutions out;
  const DhParameters& dh = model.dh;
  const Eigen::Matrix3d& rot = X_BF.linear();
  const Eigen::Vector3d n = rot.col(0);
  const Eigen::Vector3d o = rot.col(1);
  const Eigen::Vector3d a = rot.col(2);
  const Eigen::Vector3d p5 = X_BF.translation() - dh.d6 * a;

  const double r2 = p5.x() * p5.x() + p5.y() * p5.y();
  const double d4sq = dh.d4 * dh.d4;
  if (!(r2 >= d4sq * (1.0 - kUnitSlack)) || r2 == 0.0) return out;
  const double r = std::sqrt(r2);
  const double cos_phi = p5.x() / r;
  const double sin_phi = p5.y() / r;
  const double sin_delta = clampUnit(dh.d4 / r);
  const double cos_delta_abs = std::sqrt(std::max(0.0, 1.0 - sin_delta * sin_delta));

  const double a2 = dh.a2;
  const double a3 = dh.a3;
  const double elbow_denominator = 2.0 * a2 * a3;

  for (int shoulder = 0; shoulder < 2; ++shoulder) {
    const double cos_delta = shoulder == 0 ? cos_delta_abs : -cos_delta_abs;
    const double s1 = sin_phi * cos_delta + cos_phi * sin_delta;
    const double c1 = cos_phi * cos_delta - sin_phi * sin_delta;
    const double q1 = std::atan2(s1, c1);
    const Eigen::Vector3d z1(s1, -c1, 0.0);
    const Eigen::Vector3d x1(c1, s1, 0.0);

    const double c5 = clampUnit(a.dot(z1));
    const double s5_abs = std::sqrt(std::max(0.0, 1.0 - c5 * c5));
    const bool singular = s5_abs < kWristSingularityThreshold;
    const double n_z1 = n.dot(z1);
    const double o_z1 = o.dot(z1);

    for (int wrist = 0; wrist < 2; ++wrist) {
      if (singular && wrist == 1) continue;  // both wrist branches coincide
      const double s5 = wrist == 0 ? s5_abs : -s5_abs;
      const double q5 = std::atan2(s5, c5);
      double q6;
      double c6;
      double s6;
      if (singular) {
        q6 = q6_hint;
        c6 = std::cos(q6);
        s6 = std::sin(q6);
      } else {
        c6 = n_z1 / s5;
        s6 = -o_z1 / s5;
        const double norm = std::sqrt(c6 * c6 + s6 * s6);
        c6 /= norm;
        s6 /= norm;
        q6 = std::atan2(s6, c6);
      }
      const Eigen::Vector3d x5 = c6 * n - s6 * o;
      const Eigen::Vector3d y5 = s6 * n + c6 * o;
      const Eigen::Vector3d x4 = c5 * x5 - s5 * a;
      const Eigen::Vector3d origin4 = p5 + dh.d5 * y5;

      const double px = origin4.x() * c1 + origin4.y() * s1;  // (origin4 - origin1) . x1
      const double py = origin4.z() - dh.d1;                  // (origin4 - origin1) . y1
      const double q234 = std::atan2(x4.z(), x4.dot(x1));

      const double c3_raw = (px * px + py * py - a2 * a2 - a3 * a3) / elbow_denominator;
      if (!(std::abs(c3_raw) <= 1.0 + kUnitSlack)) continue;
      const double c3 = clampUnit(c3_raw);
      const double s3_abs = std::sqrt(std::max(0.0, 1.0 - c3 * c3));
      const double base_angle = std::atan2(py, px);

      for (int elbow = 0; elbow < 2; ++elbow) {
        const double s3 = elbow == 0 ? s3_abs : -s3_abs;
        const double q3 = std::atan2(s3, c3);
        const double q2 = base_angle - std::atan2(a3 * s3, a2 + a3 * c3);
        const double q4 = q234 - q2 - q3;
        Configuration& q = out.q[static_cast<std::size_t>(out.count)];
        q << wrapToPi(q1), wrapToPi(q2), wrapToPi(q3), wrapToPi(q4), wrapToPi(q5), wrapToPi(q6);
        out.branch[static_cast<std::size_t>(out.count)] = 4 * shoulder + 2 * wrist + elbow;
        ++out.count;
      }
    }
  }
  return out;
}

}  // namespace multigoal::kinematics
