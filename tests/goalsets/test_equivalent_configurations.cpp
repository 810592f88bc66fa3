#include "multigoal/goalsets/equivalent_configurations.h"

#include <gtest/gtest.h>

#include <set>

#include "multigoal/kinematics/forward_kinematics.h"

namespace multigoal::goalsets {
namespace {

Configuration sample() {
  Configuration q;
  q << 0.4, -1.1, 1.3, -0.7, 1.2, 0.3;  // every joint away from its limits
  return q;
}

TEST(EquivalentConfigurations, Ur5CountsUnderTheThreeProfiles) {
  EXPECT_EQ(equivalentCount(sample(), jointLimitProfile("full")), 64);
  EXPECT_EQ(equivalentCount(sample(), jointLimitProfile("cubicle")), 32);
  EXPECT_EQ(equivalentCount(sample(), jointLimitProfile("vine")), 16);
  EXPECT_EQ(equivalentConfigurations(sample(), jointLimitProfile("full")).size(), 64u);
  EXPECT_EQ(equivalentConfigurations(sample(), jointLimitProfile("vine")).size(), 16u);
}

TEST(EquivalentConfigurations, AllDistinctInsideLimitsAndSamePose) {
  const auto ur5 = kinematics::urModel("ur5");
  const JointLimits limits = jointLimitProfile("full");
  const auto equivalents = equivalentConfigurations(sample(), limits);
  const kinematics::Pose reference = kinematics::flangePose(ur5, sample());
  std::set<std::vector<long>> seen;
  for (const auto& q : equivalents) {
    EXPECT_TRUE(limits.contains(q));
    const Eigen::Matrix<double, 6, 1> k = (q - sample()) / (2 * M_PI);
    std::vector<long> shifts;
    for (int i = 0; i < 6; ++i) {
      EXPECT_NEAR(k[i], std::round(k[i]), 1e-12) << "shifts are whole turns";
      shifts.push_back(std::lround(k[i]));
    }
    seen.insert(shifts);
    EXPECT_TRUE(kinematics::flangePose(ur5, q).isApprox(reference, 1e-12));
  }
  EXPECT_EQ(seen.size(), equivalents.size());
  // Equivalent index 0 is the most negative shift on every joint; the last the most positive.
  EXPECT_LT(equivalents.front()[0], equivalents.back()[0]);
}

TEST(EquivalentConfigurations, CountsAtTheLimits) {
  const JointLimits full = jointLimitProfile("full");  // [-2pi, 2pi): half-open
  Configuration q = sample();
  q[0] = -2 * M_PI;  // on the lower limit: -2pi and 0 are in, 2pi is not
  EXPECT_EQ(equivalentShifts(q, full)[0], (std::vector<int>{0, 1}));
  q[0] = 0.0;  // 0 - 2pi is exactly the lower limit, 0 + 2pi exactly the open upper one
  EXPECT_EQ(equivalentShifts(q, full)[0], (std::vector<int>{-1, 0}));
  EXPECT_EQ(equivalentCount(q, full), 64);

  const JointLimits vine = jointLimitProfile("vine");  // shoulder lift [-pi, 0)
  q = sample();
  q[1] = -M_PI;  // on the lower limit: in
  EXPECT_EQ(equivalentShifts(q, vine)[1], (std::vector<int>{0}));
  q[1] = 0.0;  // on the open upper limit: out, and 0 - 2pi is below -pi
  EXPECT_TRUE(equivalentShifts(q, vine)[1].empty());
  EXPECT_EQ(equivalentCount(q, vine), 0);
  q[1] = 1.0;  // a shoulder lift of +1 rad has no equivalent in [-pi, 0)
  EXPECT_EQ(equivalentCount(q, vine), 0);
  q[1] = 4.0;  // 4 - 2 pi = -2.28 is inside
  EXPECT_EQ(equivalentShifts(q, vine)[1], (std::vector<int>{-1}));

  JointLimits wide = full;  // a joint with 3 turns of range
  wide.lower[5] = -3 * M_PI;
  wide.upper[5] = 3 * M_PI;
  q = sample();
  EXPECT_EQ(equivalentShifts(q, wide)[5], (std::vector<int>{-1, 0, 1}));
  EXPECT_EQ(equivalentCount(q, wide), 96);
}

}  // namespace
}  // namespace multigoal::goalsets
