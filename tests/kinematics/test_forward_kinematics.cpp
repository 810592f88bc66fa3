#include "multigoal/kinematics/forward_kinematics.h"

#include <gtest/gtest.h>

#include "multigoal/core/random.h"

namespace multigoal::kinematics {
namespace {

// The textbook route: a product of 4x4 standard-DH transforms.
Eigen::Matrix4d dhTransform(double q, double d, double a, double alpha) {
  Eigen::Matrix4d t;
  const double c = std::cos(q), s = std::sin(q), ca = std::cos(alpha), sa = std::sin(alpha);
  t << c, -s * ca, s * sa, a * c,  //
      s, c * ca, -c * sa, a * s,   //
      0, sa, ca, d,                //
      0, 0, 0, 1;
  return t;
}

Configuration randomConfiguration(Random& rng, double range = 2 * M_PI) {
  Configuration q;
  for (int i = 0; i < kNumJoints; ++i) q[i] = rng.uniform(-range, range);
  return q;
}

TEST(ForwardKinematics, MatchesTheProductOfDhMatricesForEveryFrame) {
  Random rng(11);
  for (const auto& name : knownUrModels()) {
    const UrModel model = urModel(name);
    for (int trial = 0; trial < 200; ++trial) {
      const Configuration q = randomConfiguration(rng);
      const LinkFrames frames = forwardKinematics(model, q);
      Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
      EXPECT_TRUE(frames[0].matrix().isApprox(t));
      for (int i = 1; i <= kNumJoints; ++i) {
        t = t * dhTransform(q[i - 1], model.d(i), model.a(i), UrModel::alpha(i));
        EXPECT_LT((frames[static_cast<std::size_t>(i)].matrix() - t).cwiseAbs().maxCoeff(), 1e-12)
            << name << " frame " << i;
      }
      EXPECT_LT((flangePose(model, q).matrix() - t).cwiseAbs().maxCoeff(), 1e-12);
    }
  }
}

TEST(ForwardKinematics, HomeConfigurationOfTheUr5) {
  // All joints zero: the arm lies stretched along -x (a2, a3 < 0), the flange at
  // (a2 + a3, -(d4 + d6), d1 - d5), from the DH table.
  const UrModel ur5 = urModel("ur5");
  const Pose X_BF = flangePose(ur5, Configuration::Zero());
  EXPECT_NEAR(X_BF.translation().x(), -0.81725, 1e-12);
  EXPECT_NEAR(X_BF.translation().y(), -0.19145, 1e-12);
  EXPECT_NEAR(X_BF.translation().z(), -0.005491, 1e-12);
}

// Central differences of the flange pose: linear part from positions, angular part from
// the rotation log of R(q+h)^T R(q-h) expressed in the base frame.
TEST(Jacobian, AgreesWithFiniteDifferences) {
  Random rng(5);
  const double h = 1e-6;
  for (const auto& name : knownUrModels()) {
    const UrModel model = urModel(name);
    for (int trial = 0; trial < 100; ++trial) {
      const Configuration q = randomConfiguration(rng);
      const auto jacobian = geometricJacobian(forwardKinematics(model, q));
      for (int j = 0; j < kNumJoints; ++j) {
        Configuration qp = q, qm = q;
        qp[j] += h;
        qm[j] -= h;
        const Pose a = flangePose(model, qp), b = flangePose(model, qm);
        const Eigen::Vector3d linear = (a.translation() - b.translation()) / (2 * h);
        const Eigen::AngleAxisd delta(a.linear() * b.linear().transpose());
        const Eigen::Vector3d angular = delta.axis() * delta.angle() / (2 * h);
        EXPECT_LT((jacobian.block<3, 1>(0, j) - linear).norm(), 1e-7) << name << " joint " << j;
        EXPECT_LT((jacobian.block<3, 1>(3, j) - angular).norm(), 1e-7) << name << " joint " << j;
      }
    }
  }
}

TEST(PointJacobian, AgreesWithFiniteDifferencesOfABodyPoint) {
  const UrModel ur5 = urModel("ur5");
  Random rng(9);
  const double h = 1e-6;
  for (int link = 1; link <= kNumJoints; ++link) {
    const Configuration q = randomConfiguration(rng);
    const Eigen::Vector3d local(0.03, -0.02, 0.05);  // a point fixed in link's frame
    const LinkFrames frames = forwardKinematics(ur5, q);
    const auto idx = static_cast<std::size_t>(link);
    const auto jacobian = pointJacobian(frames, link, frames[idx] * local);
    for (int j = 0; j < kNumJoints; ++j) {
      Configuration qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      const Eigen::Vector3d numeric =
          (forwardKinematics(ur5, qp)[idx] * local - forwardKinematics(ur5, qm)[idx] * local) /
          (2 * h);
      EXPECT_LT((jacobian.col(j) - numeric).norm(), 1e-8) << "link " << link << " joint " << j;
    }
  }
}

}  // namespace
}  // namespace multigoal::kinematics
