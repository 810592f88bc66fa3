#include "multigoal/goalsets/goal_region.h"

#include <gtest/gtest.h>

#include "multigoal/core/errors.h"

namespace multigoal::goalsets {
namespace {

GoalRegion vineCut() {
  GoalRegion region;
  region.nominal = Pose::Identity();
  region.nominal.translation() << 0.4, 0.3, 0.2;
  region.nominal.linear() =
      Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  region.free_axis_W = Eigen::Vector3d(0.0, 1.0, 0.2).normalized();  // the cane
  return region;
}

TEST(GoalRegion, SamplesSatisfyTheRegionAndAreDistinct) {
  const GoalRegion region = vineCut();
  const auto poses = region.sample(5, 17, 0.1);
  ASSERT_EQ(poses.size(), 5u);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    EXPECT_TRUE(region.contains(poses[i]));
    EXPECT_NEAR((poses[i].translation() - region.nominal.translation()).norm(), 0.0, 1e-15);
    // The free axis is where the nominal rotation puts it: rotating about it keeps it fixed.
    for (std::size_t j = 0; j < i; ++j) {
      const double angle =
          Eigen::AngleAxisd(poses[i].linear() * poses[j].linear().transpose()).angle();
      EXPECT_GE(angle, 0.1 - 1e-12);
    }
  }
}

TEST(GoalRegion, ReproducibleForASeed) {
  const GoalRegion region = vineCut();
  const auto a = region.sample(5, 3), b = region.sample(5, 3), c = region.sample(5, 4);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(a[i].isApprox(b[i], 0.0));
  EXPECT_FALSE(a[0].isApprox(c[0], 1e-6));
}

TEST(GoalRegion, RejectsPosesOutsideIt) {
  const GoalRegion region = vineCut();
  Pose moved = region.at(0.7);
  moved.translation().x() += 1e-6;
  EXPECT_FALSE(region.contains(moved));
  Pose tilted = region.at(0.7);
  tilted.linear() = Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitX()) * tilted.linear();
  EXPECT_FALSE(region.contains(tilted));
  GoalRegion limited = region;
  limited.min_angle = 0.0;
  limited.max_angle = 0.5;
  EXPECT_TRUE(limited.contains(limited.at(0.25)));
  EXPECT_FALSE(limited.contains(limited.at(1.5)));
  EXPECT_THROW(limited.sample(10, 1, 0.1), InvalidArgument);
}

}  // namespace
}  // namespace multigoal::goalsets
