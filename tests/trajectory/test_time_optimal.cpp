#include "multigoal/trajectory/time_optimal.h"

#include <gtest/gtest.h>

#include "multigoal/core/errors.h"
#include "multigoal/core/random.h"

namespace multigoal::trajectory {
namespace {

Eigen::VectorXd vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

Eigen::VectorXd constant(double value) { return Eigen::VectorXd::Constant(6, value); }

Waypoints singleJointMove(double distance) {
  Eigen::VectorXd a = constant(0.0), b = constant(0.0);
  a[0] = 0.3;
  b[0] = 0.3 + distance;
  return {a, b};
}

// Distance from a point to the polyline through the waypoints.
double distanceToPolyline(const Waypoints& w, const Eigen::VectorXd& q) {
  double best = 1e9;
  for (std::size_t i = 1; i < w.size(); ++i) {
    const Eigen::VectorXd d = w[i] - w[i - 1];
    const double t = std::clamp((q - w[i - 1]).dot(d) / d.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (w[i - 1] + t * d - q).norm());
  }
  return best;
}

Waypoints randomPath(Random& rng, int n) {
  Waypoints w;
  Eigen::VectorXd q = constant(0.0);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < 6; ++j) q[j] += rng.uniform(-1.0, 1.0);
    w.push_back(q);
  }
  return w;
}

TEST(TimeOptimal, SingleJointMovesGiveTheAnalyticTrapezoidAndTriangle) {
  const Eigen::VectorXd v = constant(1.0), a = constant(2.0);
  // Trapezoid: 3 rad at 1 rad/s top speed, 2 rad/s^2: 3/1 + 1/2 = 3.5 s.
  EXPECT_NEAR(TimeOptimalTrajectory(singleJointMove(3.0), v, a).duration(), 3.5, 1e-9);
  // Triangle: 0.2 rad never reaches top speed: 2 sqrt(0.2 / 2) s.
  EXPECT_NEAR(TimeOptimalTrajectory(singleJointMove(0.2), v, a).duration(), 2 * std::sqrt(0.1),
              1e-9);
  // The UR5's limits (pi rad/s, 1.4 rad/s^2) over 6 rad: a triangle, 2 sqrt(6 / 1.4) s.
  EXPECT_NEAR(TimeOptimalTrajectory(singleJointMove(6.0), constant(M_PI), constant(1.4)).duration(),
              2 * std::sqrt(6.0 / 1.4), 1e-9);
  EXPECT_NEAR(stopAtWaypointsDuration(singleJointMove(3.0), v, a), 3.5, 1e-12);
}

TEST(TimeOptimal, NeverWrapsAngles) {
  Eigen::VectorXd a = constant(0.0), b = constant(0.0);
  a[0] = -3.1;
  b[0] = 3.1;  // 6.2 rad the long way, not 0.08 rad across +-pi
  const double expected = restToRestDuration(6.2, 1.0, 2.0);
  EXPECT_NEAR(TimeOptimalTrajectory({a, b}, constant(1.0), constant(2.0)).duration(), expected,
              1e-9);
  EXPECT_NEAR(expected, 6.2 + 0.5, 1e-12);
  EXPECT_NEAR(pathLength({a, b}), 6.2, 1e-12);
}

TEST(TimeOptimal, SampledTrajectoriesRespectLimitsAndStayNearThePath) {
  Random rng(42);
  const Eigen::VectorXd vmax = vec({M_PI, M_PI, M_PI, 2.0, 2.0, 2.0});
  const Eigen::VectorXd amax = vec({1.4, 1.4, 2.0, 3.0, 3.0, 3.0});
  const double deviation = 0.1;
  for (int trial = 0; trial < 20; ++trial) {
    const Waypoints w = randomPath(rng, 8);
    const TimeOptimalTrajectory traj(w, vmax, amax, {deviation, 0.05});
    const auto samples = traj.sampleAtRate(500.0);
    ASSERT_GT(samples.size(), 2u);
    EXPECT_LT((samples.front().q - w.front()).norm(), 1e-12);
    EXPECT_LT((samples.back().q - w.back()).norm(), 1e-9);
    EXPECT_LT(samples.front().qd.norm(), 1e-12);
    EXPECT_LT(samples.back().qd.norm(), 1e-6);
    double worst_v = 0, worst_a = 0, worst_dev = 0, worst_jump = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const auto& s = samples[i];
      worst_v = std::max(worst_v, (s.qd.cwiseAbs().cwiseQuotient(vmax)).maxCoeff());
      worst_a = std::max(worst_a, (s.qdd.cwiseAbs().cwiseQuotient(amax)).maxCoeff());
      worst_dev = std::max(worst_dev, distanceToPolyline(w, s.q));
      if (i > 0) {
        const double dt = s.t - samples[i - 1].t;
        // Continuity: no joint moves farther than its speed limit allows in one step.
        worst_jump = std::max(
            worst_jump, ((s.q - samples[i - 1].q).cwiseAbs().cwiseQuotient(vmax * dt)).maxCoeff());
      }
    }
    EXPECT_LE(worst_v, 1.0 + 1e-6) << "velocity, trial " << trial;
    // Exact at cell nodes and on straight segments; inside a blend cell (0.01 rad of arc) the
    // turning tangent lets a bound slip by up to about 0.6% here: 1% is the stated tolerance.
    EXPECT_LE(worst_a, 1.0 + 1e-2) << "acceleration, trial " << trial;
    EXPECT_LE(worst_dev, deviation + 1e-9) << "deviation, trial " << trial;
    EXPECT_LE(worst_jump, 1.0 + 1e-6) << "continuity, trial " << trial;
    EXPECT_LE(traj.duration(), stopAtWaypointsDuration(w, vmax, amax)) << "trial " << trial;
  }
}

TEST(TimeOptimal, BadInput) {
  EXPECT_THROW(TimeOptimalTrajectory({constant(0.0)}, constant(1), constant(1)), InvalidArgument);
  EXPECT_THROW(TimeOptimalTrajectory({constant(0.0), constant(0.0)}, constant(1), constant(1)),
               InvalidArgument);
  Eigen::VectorXd nan = constant(0.0);
  nan[2] = std::nan("");
  EXPECT_THROW(TimeOptimalTrajectory({constant(0.0), nan}, constant(1), constant(1)),
               InvalidArgument);
  EXPECT_THROW(TimeOptimalTrajectory(singleJointMove(1), constant(1), constant(-1)),
               InvalidArgument);
  EXPECT_THROW(TimeOptimalTrajectory(singleJointMove(1), vec({1, 1}), constant(1)),
               InvalidArgument);
  // Repeated waypoints are dropped, not an error.
  Waypoints repeated = singleJointMove(3.0);
  repeated.insert(repeated.begin() + 1, repeated.front());
  EXPECT_NEAR(TimeOptimalTrajectory(repeated, constant(1.0), constant(2.0)).duration(), 3.5, 1e-9);
}

}  // namespace
}  // namespace multigoal::trajectory
