#include "multigoal/kinematics/inverse_kinematics.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "multigoal/core/random.h"
#include "multigoal/kinematics/forward_kinematics.h"
#include "multigoal/kinematics/pose.h"

namespace multigoal::kinematics {
namespace {

constexpr double kPoseTolerance = 1e-9;  // metres and radians, from the issue
constexpr int kTrials = 10000;

// Distance between two configurations with every joint difference taken modulo 2 pi.
double wrappedDistance(const Configuration& a, const Configuration& b) {
  double worst = 0.0;
  for (int i = 0; i < kNumJoints; ++i) worst = std::max(worst, std::abs(wrapToPi(a[i] - b[i])));
  return worst;
}

// Away from the three singularities: wrist (sin q5 = 0), elbow (sin q3 = 0) and shoulder
// (wrist centre on the cylinder of radius d4 about the base axis).
bool wellConditioned(const UrModel& model, const Configuration& q) {
  if (std::abs(std::sin(q[4])) < 1e-2 || std::abs(std::sin(q[2])) < 1e-2) return false;
  const Pose X_BF = flangePose(model, q);
  const Eigen::Vector3d p5 = X_BF.translation() - model.dh.d6 * X_BF.linear().col(2);
  return std::hypot(p5.x(), p5.y()) > std::abs(model.dh.d4) + 1e-2;
}

class UrIk : public ::testing::TestWithParam<std::string> {};

TEST_P(UrIk, EverySolutionReachesThePoseAndTheGeneratorIsAmongThem) {
  const UrModel model = urModel(GetParam());
  Random rng(2024);
  int tested = 0;
  double worst_translation = 0.0, worst_rotation = 0.0, worst_recovery = 0.0;
  std::map<int, int> count_histogram;
  while (tested < kTrials) {
    Configuration q;
    for (int i = 0; i < kNumJoints; ++i) q[i] = rng.uniform(-2 * M_PI, 2 * M_PI);
    if (!wellConditioned(model, q)) continue;
    ++tested;
    const Pose X_BF = flangePose(model, q);
    const IkSolutions solutions = inverseKinematics(model, X_BF);
    // Each (shoulder, wrist) pair puts the elbow's planar target elsewhere, so pairs drop out
    // separately when out of reach; both elbow branches of a pair exist together.
    ASSERT_GE(solutions.count, 2);
    ASSERT_EQ(solutions.count % 2, 0);
    ++count_histogram[solutions.count];
    double best = std::numeric_limits<double>::infinity();
    for (int s = 0; s < solutions.count; ++s) {
      const Configuration& sol = solutions.q[static_cast<std::size_t>(s)];
      for (int i = 0; i < kNumJoints; ++i) {
        ASSERT_GE(sol[i], -M_PI);
        ASSERT_LT(sol[i], M_PI);
      }
      const Pose reached = flangePose(model, sol);
      worst_translation = std::max(worst_translation, translationError(reached, X_BF));
      worst_rotation = std::max(worst_rotation, rotationError(reached, X_BF));
      best = std::min(best, wrappedDistance(sol, q));
    }
    worst_recovery = std::max(worst_recovery, best);
  }
  EXPECT_LT(worst_translation, kPoseTolerance);
  EXPECT_LT(worst_rotation, kPoseTolerance);
  EXPECT_LT(worst_recovery, 1e-7) << "the generating configuration, modulo 2 pi";
  EXPECT_GT(count_histogram[8], kTrials / 10) << "most sampled poses have all 8 solutions";
  RecordProperty("worst_translation_error", std::to_string(worst_translation));
}

TEST_P(UrIk, BranchCodesAreDistinct) {
  const UrModel model = urModel(GetParam());
  Configuration q;
  q << 0.4, -1.1, 1.3, -0.7, 1.2, 0.3;
  const IkSolutions solutions = inverseKinematics(model, flangePose(model, q));
  ASSERT_EQ(solutions.count, 8);
  std::vector<int> codes(solutions.branch.begin(), solutions.branch.end());
  std::sort(codes.begin(), codes.end());
  EXPECT_EQ(codes, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
}

INSTANTIATE_TEST_SUITE_P(AllModels, UrIk,
                         ::testing::Values("ur3", "ur5", "ur10", "ur3e", "ur5e", "ur10e", "ur16e"));

TEST(UrIkEdgeCases, WristSingularityUsesTheHint) {
  const UrModel ur5 = urModel("ur5");
  Configuration q;
  q << 0.5, -1.0, 1.2, -0.4, 0.0, 0.9;  // q5 = 0: q4 and q6 turn about one axis
  const Pose X_BF = flangePose(ur5, q);
  const IkSolutions solutions = inverseKinematics(ur5, X_BF, 0.25);
  // The shoulder side of q is singular (one wrist branch, 2 solutions with q6 = hint); the
  // other shoulder side is regular (4 solutions).
  ASSERT_EQ(solutions.count, 6);
  int with_hint = 0;
  for (const auto& sol : solutions) {
    if (std::abs(std::sin(sol[4])) < kWristSingularityThreshold) {
      EXPECT_NEAR(sol[5], 0.25, 1e-12);
      ++with_hint;
    }
    EXPECT_LT(translationError(flangePose(ur5, sol), X_BF), 1e-9);
    EXPECT_LT(rotationError(flangePose(ur5, sol), X_BF), 1e-9);
  }
  EXPECT_EQ(with_hint, 2);
}

TEST(UrIkEdgeCases, UnreachablePosesGiveNoSolution) {
  const UrModel ur5 = urModel("ur5");
  Pose far = Pose::Identity();
  far.translation() << 2.0, 0.0, 0.3;  // beyond a2 + a3 + wrist
  EXPECT_TRUE(inverseKinematics(ur5, far).empty());
  // Wrist centre on the base axis, inside the d4 cylinder: no shoulder solution.
  Pose inside = Pose::Identity();
  inside.translation() << 0.0, 0.0, 0.5 + ur5.dh.d6;
  EXPECT_TRUE(inverseKinematics(ur5, inside).empty());
}

TEST(UrIkEdgeCases, OutOfReachPairsDropOutWithBothElbowBranches) {
  // Stretched out forwards: for some (shoulder, wrist) pairs the elbow cannot reach.
  const UrModel ur5 = urModel("ur5");
  Configuration q;
  q << 0.0, -0.2, 0.3, -1.0, 1.0, 0.0;
  const Pose X_BF = flangePose(ur5, q);
  const IkSolutions solutions = inverseKinematics(ur5, X_BF);
  ASSERT_EQ(solutions.count, 4);
  std::set<int> codes(solutions.branch.begin(), solutions.branch.begin() + solutions.count);
  for (int code : codes) EXPECT_EQ(codes.count(code ^ 1), 1u) << "elbow twin of " << code;
  for (const auto& sol : solutions) EXPECT_LT(translationError(flangePose(ur5, sol), X_BF), 1e-9);
}

}  // namespace
}  // namespace multigoal::kinematics
