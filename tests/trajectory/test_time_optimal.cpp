#include "multigoal/trajectory/time_optimal.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <utility>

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
    const TimeOptimalTrajectory traj(w, vmax, amax, {deviation, 0.05, {}});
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

// Worst ratios of |qd| / vmax and |qdd| / amax over samples at `rate`.
std::pair<double, double> worstRatios(const TimeOptimalTrajectory& traj,
                                      const Eigen::VectorXd& vmax, const Eigen::VectorXd& amax,
                                      double rate) {
  double worst_v = 0, worst_a = 0;
  for (const auto& s : traj.sampleAtRate(rate)) {
    worst_v = std::max(worst_v, (s.qd.cwiseAbs().cwiseQuotient(vmax)).maxCoeff());
    worst_a = std::max(worst_a, (s.qdd.cwiseAbs().cwiseQuotient(amax)).maxCoeff());
  }
  return {worst_v, worst_a};
}

// Issue 15: a deviation of 1e-18 made blends shorter than one ulp of arc length; they vanished
// and the corner was taken at full speed (2.399 s and 153 rad/s^2 against 1.4 on this path).
TEST(TimeOptimal, VanishingDeviationConvergesToStoppingAtTheCorners) {
  const Waypoints w = {vec({0, 0, 0, 0, 0, 0}), vec({1, 0.5, -0.5, 0.2, 0, 1}),
                       vec({1.5, 1, 0, 0, 0, 0})};
  const Eigen::VectorXd vmax = constant(M_PI), amax = constant(1.4);
  const double stop = stopAtWaypointsDuration(w, vmax, amax);
  EXPECT_NEAR(stop, 3.381, 1e-3);
  double previous = 0.0;
  for (double d : {0.0, 1e-300, 1e-18, 1e-16, 1e-12, 1e-9}) {
    const TimeOptimalTrajectory traj(w, vmax, amax, {d, 0.05, {}});
    // Within 1e-3 s of the stop-and-go time: a blend of deviation d saves O(sqrt(d)) s.
    EXPECT_NEAR(traj.duration(), stop, 1e-3) << "deviation " << d;
    const auto [v, a] = worstRatios(traj, vmax, amax, 1000.0);
    EXPECT_LE(v, 1.0 + 1e-6) << "deviation " << d;
    EXPECT_LE(a, 1.0 + 1e-6) << "deviation " << d;  // no blend cells: exact
    previous = traj.duration();
  }
  // Larger blends are faster, continuously.
  const double blended = TimeOptimalTrajectory(w, vmax, amax, {0.1, 0.05, {}}).duration();
  EXPECT_LT(blended, previous - 0.1);
}

// A full reversal (a turn of pi) has a blend of radius 0 at any deviation: it is a stop.
TEST(TimeOptimal, ReversalsStopAtTheTurn) {
  Eigen::VectorXd a = constant(0.0), b = constant(0.0);
  b[0] = 3.0;
  const Eigen::VectorXd v = constant(1.0), acc = constant(2.0);
  const TimeOptimalTrajectory traj({a, b, a}, v, acc, {0.1, 0.05, {}});
  EXPECT_NEAR(traj.duration(), 2.0 * restToRestDuration(3.0, 1.0, 2.0), 1e-9);
  const auto [wv, wa] = worstRatios(traj, v, acc, 1000.0);
  EXPECT_LE(wv, 1.0 + 1e-6);
  EXPECT_LE(wa, 1.0 + 1e-6);
}

// Property: random paths of 2-12 waypoints, deviations from 0 to 1 rad (including the values
// where blends stop being representable), random limits: the limits hold in dense samples and
// the time never exceeds stopping at every waypoint.
TEST(TimeOptimal, LimitsHoldForEveryDeviationDownToZero) {
  Random rng(7);
  const double deviations[] = {0.0,  1e-300, 1e-30, 1e-18, 1e-15, 1e-12, 1e-9,
                               1e-7, 1e-6,   1e-5,  1e-3,  1e-2,  0.1,   1.0};
  for (int trial = 0; trial < 40; ++trial) {
    Waypoints w = randomPath(rng, 2 + trial % 11);
    if (trial % 4 == 0 && w.size() > 2) w[2] = w[0];  // a reversal
    Eigen::VectorXd vmax(6), amax(6);
    for (int j = 0; j < 6; ++j) {
      vmax[j] = rng.uniform(0.5, 3.5);
      amax[j] = rng.uniform(0.5, 5.0);
    }
    const double deviation = deviations[trial % 14];
    const TimeOptimalTrajectory traj(w, vmax, amax, {deviation, 0.05, {}});
    const auto [v, a] = worstRatios(traj, vmax, amax, 500.0);
    EXPECT_LE(v, 1.0 + 1e-6) << "trial " << trial << ", deviation " << deviation;
    EXPECT_LE(a, 1.0 + 1e-2) << "trial " << trial << ", deviation " << deviation;
    EXPECT_LE(traj.duration(), stopAtWaypointsDuration(w, vmax, amax) + 1e-9)
        << "trial " << trial << ", deviation " << deviation;
  }
}

// A deviation of each corner's own (what the collision check shrinks): the same deviation at
// every corner is the one-deviation path; 0 at a corner leaves it sharp and the others as they
// were; each blend names its corner.
TEST(TimeOptimal, EachCornerTakesItsOwnDeviation) {
  const Waypoints w = {vec({0, 0}), vec({1, 0}), vec({1, 1}), vec({2, 1})};
  const BlendedPath one(w, 0.1);
  const BlendedPath each(w, std::vector<double>{0.1, 0.1, 0.1, 0.1});
  EXPECT_EQ(each.pieceRadii(), one.pieceRadii());
  EXPECT_EQ(each.length(), one.length());
  const BlendedPath first_sharp(w, std::vector<double>{0.1, 0.0, 0.1, 0.1});
  std::vector<int> corners;
  for (std::size_t p = 0; p < first_sharp.pieces(); ++p) {
    if (first_sharp.pieceCorner(p) >= 0) corners.push_back(first_sharp.pieceCorner(p));
  }
  EXPECT_EQ(corners, std::vector<int>{2});
  const auto sharp = first_sharp.pieceStartsSharp();
  EXPECT_EQ(std::count(sharp.begin(), sharp.end(), true), 1);
  // Timing: a sharp corner is passed at rest, so it takes longer than the blended one.
  const Eigen::VectorXd v = constant(1.0).head(2), a = constant(1.0).head(2);
  TimeOptimalOptions options;
  options.corner_deviations = {0.1, 0.0, 0.1, 0.1};
  EXPECT_GT(TimeOptimalTrajectory(w, v, a, options).duration(),
            TimeOptimalTrajectory(w, v, a).duration());
  EXPECT_THROW(BlendedPath(w, std::vector<double>{0.1, 0.1}), InvalidArgument);
  EXPECT_THROW(BlendedPath(w, std::vector<double>{0.1, -1.0, 0.1, 0.1}), InvalidArgument);
}

TEST(TimeOptimal, RefusesMoreSamplesThanItsLimit) {
  const TimeOptimalTrajectory traj(singleJointMove(3.0), constant(1.0), constant(2.0));
  EXPECT_EQ(traj.sampleAtRate(1000.0).size(), 3501u);
  EXPECT_THROW(traj.sampleAtRate(1e9), InvalidArgument);
  EXPECT_THROW(traj.sampleAtRate(std::numeric_limits<double>::infinity()), InvalidArgument);
  // Limits so small that squared speeds underflow gave 0 s; they are refused, as is infinity.
  for (double limit : {1e-320, 1e-200, 1e-7, 1e7, std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW(TimeOptimalTrajectory(singleJointMove(3.0), constant(limit), constant(1.0)),
                 InvalidArgument)
        << limit;
    EXPECT_THROW(TimeOptimalTrajectory(singleJointMove(3.0), constant(1.0), constant(limit)),
                 InvalidArgument)
        << limit;
  }
  // Memory is bounded: a random walk of 200,000 waypoints needs about 31.7 million cells
  // (about 4.3 GB) and is refused before anything that size is allocated.
  Random rng(3);
  EXPECT_THROW(TimeOptimalTrajectory(randomPath(rng, 200000), constant(1.0), constant(1.0)),
               InvalidArgument);
  EXPECT_NEAR(
      TimeOptimalTrajectory(singleJointMove(3.0), constant(1e-6), constant(1e-6)).duration(),
      restToRestDuration(3.0, 1e-6, 1e-6), 1e-9 * 3e6);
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
