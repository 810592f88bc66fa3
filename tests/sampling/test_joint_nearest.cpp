// The planner's nearest-neighbour index against a brute-force scan: the same k nearest, in the
// same order, for random trees of joint configurations grown one vertex at a time.
#include "joint_nearest.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "multigoal/core/random.h"

namespace multigoal::sampling {
namespace {

using kinematics::Configuration;

TEST(JointNearest, GivesTheBruteForceNeighboursNearestFirst) {
  Random rng(5);
  JointNearest<const Configuration*> index;
  std::vector<Configuration> points;
  points.reserve(3000);
  EXPECT_EQ(index.nearest(Configuration::Zero()), nullptr);  // empty
  int checked = 0;
  for (int n = 0; n < 3000; ++n) {
    Configuration q;
    for (int j = 0; j < 6; ++j) q[j] = rng.uniform(-M_PI, M_PI);
    points.push_back(q);
    index.add(&points.back(), points.back());
    ASSERT_EQ(index.size(), points.size());
    // Queries at sizes through the sub-trees' merges (1, 2, 3, ..., 2^i - 1, 2^i, ...).
    if (n > 40 && n % 97 != 0 && (n & (n + 1)) != 0) continue;
    for (int t = 0; t < 5; ++t) {
      Configuration probe;
      for (int j = 0; j < 6; ++j) probe[j] = rng.uniform(-M_PI, M_PI);
      std::vector<const Configuration*> brute;
      for (const Configuration& p : points) brute.push_back(&p);
      std::sort(brute.begin(), brute.end(), [&](const Configuration* a, const Configuration* b) {
        return (*a - probe).squaredNorm() < (*b - probe).squaredNorm();
      });
      for (const std::size_t k : {std::size_t{1}, std::size_t{7}, std::size_t{26}}) {
        std::vector<const Configuration*> found;
        index.nearestK(probe, k, found);
        const std::size_t expected = std::min(k, points.size());
        ASSERT_EQ(found.size(), expected) << n << " " << k;
        for (std::size_t i = 0; i < expected; ++i) EXPECT_EQ(found[i], brute[i]) << n << " " << k;
      }
      EXPECT_EQ(index.nearest(probe), brute.front());
      ++checked;
    }
  }
  EXPECT_GT(checked, 200);
}

}  // namespace
}  // namespace multigoal::sampling
