#include "multigoal/core/random.h"

#include <gtest/gtest.h>

#include <vector>

namespace multigoal {
namespace {

TEST(Random, SameSeedSameDrawsAndRanges) {
  Random a(7), b(7), c(8);
  std::vector<double> da, db, dc;
  for (int i = 0; i < 100; ++i) {
    da.push_back(a.uniform());
    db.push_back(b.uniform());
    dc.push_back(c.uniform());
  }
  EXPECT_EQ(da, db);
  EXPECT_NE(da, dc);
  for (double v : da) {
    EXPECT_GE(v, 0.0);
    EXPECT_LT(v, 1.0);
  }
  // mt19937_64 is fixed by the standard: its 10000th output from the default seed is
  // 9981545732273789042, so our mapping is platform-independent too.
  std::mt19937_64 reference;
  reference.discard(9999);
  EXPECT_EQ(reference(), 9981545732273789042ull);
}

TEST(Random, IndexIsUniformEnough) {
  Random r(3);
  std::vector<int> counts(5, 0);
  for (int i = 0; i < 50000; ++i) ++counts[r.index(5)];
  for (int c : counts) EXPECT_NEAR(c, 10000, 400);  // about 4.5 standard deviations
}

}  // namespace
}  // namespace multigoal
