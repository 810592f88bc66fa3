#include "multigoal/collision/sphere_checker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "multigoal/collision/collision_world.h"
#include "multigoal/collision/distance_field.h"
#include "multigoal/collision/sphere_cover.h"
#include "multigoal/core/errors.h"
#include "multigoal/core/random.h"
#include "multigoal/tasks/task.h"

namespace multigoal::collision {
namespace {

using kinematics::Configuration;

// A uniform point in the shape, by rejection from its bounding box.
Eigen::Vector3d pointIn(const Shape& s, Random& rng) {
  Eigen::Vector3d half = Eigen::Vector3d::Constant(s.radius);
  if (s.type == Shape::Type::kBox) half = 0.5 * s.size;
  if (s.type == Shape::Type::kCylinder || s.type == Shape::Type::kCone) half.z() = 0.5 * s.length;
  if (s.type == Shape::Type::kCapsule) half.z() = 0.5 * s.length + s.radius;
  for (;;) {
    const Eigen::Vector3d p(rng.uniform(-half.x(), half.x()), rng.uniform(-half.y(), half.y()),
                            rng.uniform(-half.z(), half.z()));
    if (signedDistance(s, p) <= 0.0) return p;
  }
}

Eigen::Vector3d unitVector(Random& rng) {
  Eigen::Vector3d v(rng.normal(), rng.normal(), rng.normal());
  return v.normalized();
}

struct ShapeCase {
  const char* name;
  Shape shape;
};

// Every shape point in a ball, every ball point within the protrusion of the shape. Points on
// the surface are the hard ones: interior points are drawn, then pushed out to the surface.
TEST(SphereCover, HoldsTheShapeAndStaysWithinItsProtrusion) {
  Shape cone;
  cone.type = Shape::Type::kCone;
  cone.radius = 0.03;
  cone.length = 0.08;
  const ShapeCase cases[] = {
      {"palm box", Shape::box(0.06, 0.11, 0.07)},
      {"finger box", Shape::box(0.02, 0.015, 0.11)},
      {"long cylinder", Shape::cylinder(0.02, 0.14)},
      {"disc", Shape::cylinder(0.045, 0.003)},
      {"squat cylinder", Shape::cylinder(0.075, 0.07)},
      {"capsule", Shape::capsule(0.045, 0.39225)},
      {"sphere", Shape::sphere(0.05)},
      {"cone", cone},
  };
  Random rng(7);
  for (const auto& c : cases) {
    for (double protrusion : {0.002, 0.004, 0.01}) {
      const std::vector<Ball> balls = coverShape(c.shape, protrusion, protrusion);
      ASSERT_FALSE(balls.empty());
      int uncovered = 0;
      for (int i = 0; i < 4000; ++i) {
        Eigen::Vector3d p = pointIn(c.shape, rng);
        if (i % 2 == 1) {
          // March outward to the surface (the last point inside).
          const Eigen::Vector3d u = unitVector(rng);
          for (double step = 0.01; step > 1e-7; step *= 0.5) {
            while (signedDistance(c.shape, p + step * u) <= 0.0) p += step * u;
          }
        }
        bool inside = false;
        for (const Ball& b : balls) inside = inside || (p - b.centre).norm() <= b.radius + 1e-12;
        uncovered += inside ? 0 : 1;
      }
      EXPECT_EQ(uncovered, 0) << c.name << " protrusion " << protrusion;
      double worst = -1.0;
      for (const Ball& b : balls) {
        for (int k = 0; k < 40; ++k) {
          worst = std::max(worst, signedDistance(c.shape, b.centre + b.radius * unitVector(rng)));
        }
      }
      EXPECT_LE(worst, protrusion + 1e-12) << c.name << " protrusion " << protrusion;
      if (protrusion == 0.004) std::printf("%s: %zu balls at 4 mm\n", c.name, balls.size());
    }
  }
  EXPECT_THROW(coverShape(Shape::sphere(0.1), 0.0), InvalidArgument);
}

class Checker : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    for (const char* name : {"cubicle", "vine"}) {
      tasks_.push_back(tasks::task(name));
      contexts_.push_back(tasks::loadContext(tasks_.back()));
    }
  }
  // Query k of a task: FCL's world, and the same world with the sphere checker.
  static std::pair<CollisionWorld, CollisionWorld> worlds(std::size_t task, std::size_t k) {
    CollisionWorld fcl = tasks::collisionWorld(tasks_[task], contexts_[task], k);
    CollisionWorld spheres = fcl;
    spheres.setChecker(CollisionWorld::Checker::kSpheres);
    return {fcl, spheres};
  }
  static Configuration randomIn(const CollisionWorld& w, Random& rng) {
    Configuration q;
    for (int j = 0; j < 6; ++j) q[j] = rng.uniform(w.limits().lower[j], w.limits().upper[j]);
    return q;
  }
  static std::vector<tasks::Task> tasks_;
  static std::vector<tasks::TaskContext> contexts_;
};
std::vector<tasks::Task> Checker::tasks_;
std::vector<tasks::TaskContext> Checker::contexts_;

// How far the padded bodies (grown by the padding in every direction) are from touching,
// by FCL's exact distances of the bodies as they are: negative means in contact. A static
// body is not padded.
double paddedClearance(const CollisionWorld& exact, double padding, const Configuration& q) {
  double least = std::numeric_limits<double>::infinity();
  for (const auto& d : exact.bodyDistances(q)) {
    if (exact.geometry().bodies[static_cast<std::size_t>(d.body)].link == 0) continue;
    least = std::min(least, d.distance - padding);
  }
  for (const auto& d : exact.selfDistances(q, 0.05)) {
    const int la = exact.geometry().bodies[static_cast<std::size_t>(d.body_a)].link;
    const int lb = exact.geometry().bodies[static_cast<std::size_t>(d.body_b)].link;
    least = std::min(least, d.distance - padding * ((la > 0 ? 1 : 0) + (lb > 0 ? 1 : 0)));
  }
  return least;
}

// The kernel's single-precision forward kinematics against double precision: the margin
// (2e-5 m) holds what it covers with room to spare.
TEST_F(Checker, SinglePrecisionBallCentresAreWithinTheMargin) {
  for (std::size_t t = 0; t < 2; ++t) {
    const auto [fcl, spheres] = worlds(t, 0);
    const SphereChecker& s = *spheres.sphereChecker();
    Random rng(3);
    double worst = 0.0;
    for (int i = 0; i < 20000; ++i) {
      Configuration q;
      for (int j = 0; j < 6; ++j) q[j] = rng.uniform(-2.0 * M_PI, 2.0 * M_PI);
      const auto f = s.ballCentres(q);
      const auto d = s.ballCentresDouble(q);
      ASSERT_EQ(f.size(), d.size());
      for (std::size_t k = 0; k < f.size(); ++k) {
        worst = std::max(worst, (f[k].cast<double>() - d[k]).norm());
      }
    }
    std::printf("%s: largest single-precision ball-centre error %.2g m\n", tasks_[t].name.c_str(),
                worst);
    EXPECT_LT(worst, 5e-6);
  }
}

// The claims the planners rely on, on 1,000,000 configurations per task over 10 of its
// queries' scenes: a "free" verdict is free for the padded bodies and a "contact" verdict is a
// contact (FCL's exact distances of the bodies as they are, less the padding); only the
// "uncertain" ones go to FCL, and they are few among the configurations FCL calls free
// (target 2% cubicle, 5% vine). The world with the spheres answers as FCL does, but where FCL
// grows a padded box or cylinder as a box or cylinder (its corners reach past the padding).
TEST_F(Checker, FreeAndContactVerdictsAreRightAndFewAreLeftToFcl) {
  using Verdict = SphereChecker::Verdict;
  const double limit[] = {0.02, 0.05};
  for (std::size_t t = 0; t < 2; ++t) {
    long fcl_free = 0, uncertain_free = 0, wrong_free = 0, wrong_contact = 0, exact_checks = 0;
    long differ = 0, corners = 0, misses = 0;
    const std::size_t queries = tasks_[t].queries.size();
    for (std::size_t k = 0; k < queries; k += queries / 10) {
      auto [fcl, spheres] = worlds(t, k);
      CollisionWorld exact = fcl;
      exact.setPadding(0.0);
      Random rng(100 + k);
      std::vector<Configuration> qs(100000);
      for (auto& q : qs) q = randomIn(fcl, rng);
      std::vector<Verdict> verdicts(qs.size());
      spheres.sphereChecker()->classify(qs.data(), qs.size(), verdicts.data());
      std::vector<unsigned char> valid;
      spheres.areValid(qs, valid);
      for (std::size_t i = 0; i < qs.size(); ++i) {
        const bool f = fcl.isValid(qs[i]);
        fcl_free += f ? 1 : 0;
        if (f && verdicts[i] == Verdict::kUncertain) ++uncertain_free;
        // FCL's answer settles it where it agrees with the verdict's claim.
        if ((verdicts[i] == Verdict::kFree && !f) || (verdicts[i] == Verdict::kContact && f)) {
          ++exact_checks;
          const double clearance = paddedClearance(exact, fcl.padding(), qs[i]);
          if (verdicts[i] == Verdict::kFree && clearance < -1e-5) ++wrong_free;
          if (verdicts[i] == Verdict::kContact && clearance > 1e-5) ++wrong_contact;
        }
        if ((valid[i] != 0) != f) {
          // Where the world and FCL disagree, FCL's exact distances side with the world: free
          // where FCL's boxy padding reaches past the padding, in contact where FCL's collision
          // test misses a thin disc (libccd) that its distance finds.
          ++differ;
          const double clearance = paddedClearance(exact, fcl.padding(), qs[i]);
          if (valid[i] ? clearance >= -1e-5 : clearance <= 1e-5) ++(valid[i] ? corners : misses);
        }
      }
    }
    const double rate = static_cast<double>(uncertain_free) / static_cast<double>(fcl_free);
    std::printf(
        "%s: %ld of 1,000,000 free for FCL, %.2f%% of them uncertain for the spheres; %ld "
        "verdicts checked by exact distances; the world's answer differs from FCL's %ld times: "
        "%ld free where FCL's boxy padding is not, %ld contacts FCL's collision test misses\n",
        tasks_[t].name.c_str(), fcl_free, 100.0 * rate, exact_checks, differ, corners, misses);
    EXPECT_EQ(wrong_free, 0) << tasks_[t].name;
    EXPECT_EQ(wrong_contact, 0) << tasks_[t].name;
    EXPECT_EQ(differ, corners + misses) << tasks_[t].name;
    EXPECT_LE(rate, limit[t]) << tasks_[t].name;
  }
}

// Motions valid for the spheres at 1 cm between checks are valid everywhere between them:
// the bodies as they are, checked by FCL every 2 mm.
TEST_F(Checker, MotionsAreValidBetweenTheirChecks) {
  for (std::size_t t = 0; t < 2; ++t) {
    auto [fcl, spheres] = worlds(t, 5);
    CollisionWorld dense = fcl;
    dense.setPadding(0.0);
    dense.setMotionResolution(0.002);
    Random rng(11);
    int valid = 0;
    for (int i = 0; i < 3000; ++i) {
      const Configuration a = randomIn(fcl, rng);
      if (!spheres.isValid(a)) continue;
      Configuration b = a;
      for (int j = 0; j < 6; ++j) b[j] += rng.uniform(-0.4, 0.4);
      if (!spheres.isMotionValid(a, b)) continue;
      ++valid;
      EXPECT_TRUE(dense.isMotionValid(a, b)) << tasks_[t].name << " motion " << i;
    }
    std::printf("%s: %d valid motions re-checked densely\n", tasks_[t].name.c_str(), valid);
    EXPECT_GE(valid, 100);
  }
}

// Two routes to one answer: the SIMD kernel in float and the scalar double-precision pass
// over the same balls; batches and single checks agree, and a stop at the first certain
// contact finds one.
TEST_F(Checker, KernelBatchesSingleChecksAndTheScalarRouteAgree) {
  using Verdict = SphereChecker::Verdict;
  for (std::size_t t = 0; t < 2; ++t) {
    auto [fcl, spheres] = worlds(t, 3);
    const SphereChecker& s = *spheres.sphereChecker();
    Random rng(5);
    std::vector<Configuration> qs(5000);
    for (auto& q : qs) q = randomIn(fcl, rng);
    std::vector<Verdict> batch(qs.size());
    s.classify(qs.data(), qs.size(), batch.data());
    int disagree = 0, contacts = 0;
    for (std::size_t i = 0; i < qs.size(); ++i) {
      EXPECT_EQ(s.classify(qs[i]), batch[i]);
      const auto c = s.contacts(qs[i]);
      disagree += (c.scene.empty() && c.self.empty()) != (batch[i] == Verdict::kFree) ? 1 : 0;
      contacts += batch[i] == Verdict::kContact ? 1 : 0;
    }
    EXPECT_LE(disagree, 1) << "float and double differ only within the rounding margin";
    EXPECT_GT(contacts, 1000);
    std::vector<Verdict> seen(qs.size());
    const long first = s.firstContact(qs.data(), qs.size(), seen.data());
    ASSERT_GE(first, 0);
    EXPECT_EQ(batch[static_cast<std::size_t>(first)], Verdict::kContact);
    for (std::size_t i = 0; i <= static_cast<std::size_t>(first); ++i) EXPECT_EQ(seen[i], batch[i]);
  }
}

TEST_F(Checker, TheFoldedElbowIsAlwaysInCollision) {
  auto [fcl, spheres] = worlds(0, 0);
  Random rng(9);
  for (int i = 0; i < 1000; ++i) {
    Configuration q = randomIn(fcl, rng);
    q[2] = (i % 2 ? 1.0 : -1.0) * (M_PI - 1e-3);
    EXPECT_FALSE(spheres.isValid(q));
  }
}

TEST_F(Checker, AQueryHoldsLessThanAMegabyte) {
  for (std::size_t t = 0; t < 2; ++t) {
    auto [fcl, spheres] = worlds(t, 0);
    const SphereChecker& s = *spheres.sphereChecker();
    std::printf("%s: %zu balls, %zu lanes (%s), %zu bytes\n", tasks_[t].name.c_str(), s.ballCount(),
                s.lanes(), s.target().c_str(), s.bytes());
    EXPECT_LT(s.bytes(), 1u << 20);
  }
}

}  // namespace
}  // namespace multigoal::collision
