#include "multigoal/goalsets/goal_set.h"

#include <gtest/gtest.h>

#include <set>

#include "multigoal/core/errors.h"
#include "multigoal/kinematics/forward_kinematics.h"
#include "multigoal/kinematics/pose.h"

namespace multigoal::goalsets {
namespace {

class GoalSetTest : public ::testing::Test {
 protected:
  GoalSetTest() : ur5_(kinematics::urModel("ur5")) {
    Configuration q;
    q << 0.4, -1.1, 1.3, -0.7, 1.2, 0.3;
    pose_ = kinematics::flangePose(ur5_, q);
    start_ << 0.1, -1.5, 0.9, -1.0, 1.5, -0.2;
  }
  kinematics::UrModel ur5_;
  kinematics::Pose pose_;
  Configuration start_;
};

TEST_F(GoalSetTest, ComputeGoalConfigurationsGives8x32ReachingThePose) {
  const JointLimits cubicle = jointLimitProfile("cubicle");
  const GoalSet set = computeGoalConfigurations(ur5_, cubicle, {pose_});
  ASSERT_EQ(set.size(), 256u);
  std::set<int> branches;
  std::map<int, int> per_branch;
  for (const auto& g : set) {
    EXPECT_TRUE(cubicle.contains(g.q));
    EXPECT_EQ(g.pose_index, 0);
    EXPECT_EQ(g.rank, 0);
    const auto reached = kinematics::flangePose(ur5_, g.q);
    EXPECT_LT(kinematics::translationError(reached, pose_), 1e-9);
    EXPECT_LT(kinematics::rotationError(reached, pose_), 1e-9);
    branches.insert(g.ik_index);
    ++per_branch[g.ik_index];
    EXPECT_GE(g.equivalent_index, 0);
    EXPECT_LT(g.equivalent_index, 32);
  }
  EXPECT_EQ(branches.size(), 8u);
  for (const auto& [branch, count] : per_branch) EXPECT_EQ(count, 32) << branch;
}

TEST_F(GoalSetTest, ToolTransformIsAppliedBeforeIk) {
  kinematics::Pose X_FT = kinematics::Pose::Identity();
  X_FT.translation() << 0.0, 0.0, 0.15;  // a tool 15 cm along the flange z axis
  const kinematics::Pose X_WT = pose_ * X_FT;
  const GoalSet set = computeGoalConfigurations(ur5_, jointLimitProfile("full"), {X_WT}, X_FT);
  ASSERT_EQ(set.size(), 8u * 64u);
  for (const auto& g : set) {
    const auto tcp = kinematics::flangePose(ur5_, g.q) * X_FT;
    ASSERT_LT(kinematics::translationError(tcp, X_WT), 1e-9);
  }
}

TEST_F(GoalSetTest, ClosestIsOrderedByDistanceWithRanks) {
  const GoalSet set = computeGoalConfigurations(ur5_, jointLimitProfile("cubicle"), {pose_});
  const GoalSet closest = set.closest(start_, 10);
  ASSERT_EQ(closest.size(), 10u);
  for (std::size_t i = 0; i < closest.size(); ++i) {
    EXPECT_EQ(closest[i].rank, static_cast<int>(i + 1));
    EXPECT_NEAR(closest[i].distance, (closest[i].q - start_).norm(), 1e-15);
    if (i > 0) {
      EXPECT_LE(closest[i - 1].distance, closest[i].distance);
    }
  }
  // Nothing left out is closer than the 10th.
  for (const auto& g : set) {
    const bool chosen =
        g.ik_index == closest[9].ik_index && g.equivalent_index == closest[9].equivalent_index;
    if (!chosen && (g.q - start_).norm() < closest[9].distance) {
      bool among = false;
      for (const auto& c : closest) {
        among = among || (c.ik_index == g.ik_index && c.equivalent_index == g.equivalent_index);
      }
      EXPECT_TRUE(among) << "a closer goal was left out";
    }
  }
  const GoalSet ranked = set.rankedFrom(start_);
  std::set<int> ranks;
  for (const auto& g : ranked) ranks.insert(g.rank);
  EXPECT_EQ(ranks.size(), 256u);
  EXPECT_EQ(*ranks.begin(), 1);
  EXPECT_EQ(*ranks.rbegin(), 256);
  EXPECT_EQ(set.closest(start_, 1000).size(), 256u);
}

TEST_F(GoalSetTest, RandomIsReproducibleForASeedAndDiffersAcrossSeeds) {
  const GoalSet set = computeGoalConfigurations(ur5_, jointLimitProfile("cubicle"), {pose_});
  auto keys = [](const GoalSet& s) {
    std::vector<std::pair<int, int>> k;
    for (const auto& g : s) k.emplace_back(g.ik_index, g.equivalent_index);
    return k;
  };
  const auto a = keys(set.random(32, 42));
  const auto b = keys(set.random(32, 42));
  const auto c = keys(set.random(32, 43));
  EXPECT_EQ(a.size(), 32u);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  const std::set<std::pair<int, int>> unique(a.begin(), a.end());
  EXPECT_EQ(unique.size(), 32u) << "no repeats";
  // With a start the ranks are over the whole set.
  for (const auto& g : set.random(5, 1, start_)) {
    EXPECT_GE(g.rank, 1);
    EXPECT_LE(g.rank, 256);
  }
}

TEST_F(GoalSetTest, SelectPolicies) {
  const GoalSet set = computeGoalConfigurations(ur5_, jointLimitProfile("vine"), {pose_});
  EXPECT_EQ(select(set, Selection::kAll, 3, 0, std::nullopt).size(), set.size());
  EXPECT_EQ(select(set, Selection::kClosest, 3, 0, start_).size(), 3u);
  EXPECT_EQ(select(set, Selection::kRandom, 3, 0, std::nullopt).size(), 3u);
  EXPECT_THROW(select(set, Selection::kClosest, 3, 0, std::nullopt), InvalidArgument);
  EXPECT_EQ(*parseSelection("closest"), Selection::kClosest);
  EXPECT_FALSE(parseSelection("nearest"));
}

TEST_F(GoalSetTest, UnreachablePoseGivesAnEmptySet) {
  kinematics::Pose far = kinematics::Pose::Identity();
  far.translation() << 3.0, 0.0, 0.0;
  const GoalSet set = computeGoalConfigurations(ur5_, jointLimitProfile("full"), {far});
  EXPECT_TRUE(set.empty());
  EXPECT_EQ(set.flangePoses().size(), 1u);
}

}  // namespace
}  // namespace multigoal::goalsets
