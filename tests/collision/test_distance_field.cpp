#include "multigoal/collision/distance_field.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cone.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>
#include <gtest/gtest.h>

#include <memory>

#include "multigoal/collision/collision_world.h"
#include "multigoal/core/random.h"
#include "multigoal/kinematics/ur_model.h"

namespace multigoal::collision {
namespace {

std::shared_ptr<fcl::CollisionGeometryd> fclShape(const Shape& s) {
  switch (s.type) {
    case Shape::Type::kBox:
      return std::make_shared<fcl::Boxd>(s.size.x(), s.size.y(), s.size.z());
    case Shape::Type::kSphere:
      return std::make_shared<fcl::Sphered>(s.radius);
    case Shape::Type::kCylinder:
      return std::make_shared<fcl::Cylinderd>(s.radius, s.length);
    case Shape::Type::kCapsule:
      return std::make_shared<fcl::Capsuled>(s.radius, s.length);
    case Shape::Type::kCone:
      return std::make_shared<fcl::Coned>(s.radius, s.length);
    case Shape::Type::kMesh:  // tests/collision/test_urdf_fragment.cpp
      break;
  }
  return nullptr;
}

Shape cone(double radius, double length) {
  Shape s;
  s.type = Shape::Type::kCone;
  s.radius = radius;
  s.length = length;
  return s;
}

// Outside a shape, its closed-form signed distance is FCL's distance to a point (a ball of
// radius 1e-6), within 1e-5 m (FCL's GJK tolerance for the round shapes).
TEST(SignedDistance, MatchesFclOutsideEveryShape) {
  const std::vector<Shape> shapes = {Shape::box(0.3, 0.1, 0.05), Shape::sphere(0.07),
                                     Shape::cylinder(0.04, 0.3), Shape::capsule(0.05, 0.2),
                                     cone(0.1, 0.2)};
  Random random(7);
  const auto point = std::make_shared<fcl::Sphered>(1e-6);
  for (const Shape& s : shapes) {
    const fcl::CollisionObjectd object(fclShape(s), fcl::Transform3d::Identity());
    int outside = 0;
    for (int i = 0; i < 400; ++i) {
      const Eigen::Vector3d p(random.uniform(-0.3, 0.3), random.uniform(-0.3, 0.3),
                              random.uniform(-0.3, 0.3));
      const double d = signedDistance(s, p);
      if (d < 1e-3) continue;
      ++outside;
      fcl::Transform3d X = fcl::Transform3d::Identity();
      X.translation() = p;
      const fcl::CollisionObjectd probe(point, X);
      fcl::DistanceRequestd request;
      request.gjk_solver_type = fcl::GST_INDEP;
      fcl::DistanceResultd result;
      fcl::distance(&object, &probe, request, result);
      EXPECT_NEAR(d, result.min_distance + 1e-6, 1e-5)
          << toString(s.type) << " at " << p.transpose();
    }
    EXPECT_GT(outside, 200) << toString(s.type);
  }
}

TEST(SignedDistance, InsideIsTheDepth) {
  EXPECT_NEAR(signedDistance(Shape::box(0.3, 0.1, 0.05), Eigen::Vector3d::Zero()), -0.025, 1e-12);
  EXPECT_NEAR(signedDistance(Shape::box(0.3, 0.1, 0.05), {0.14, 0, 0}), -0.01, 1e-12);
  EXPECT_NEAR(signedDistance(Shape::sphere(0.07), {0.02, 0, 0}), -0.05, 1e-12);
  EXPECT_NEAR(signedDistance(Shape::cylinder(0.04, 0.3), {0.01, 0, 0.1}), -0.03, 1e-12);
  EXPECT_NEAR(signedDistance(Shape::cylinder(0.04, 0.3), {0, 0, 0.14}), -0.01, 1e-12);
  EXPECT_NEAR(signedDistance(Shape::capsule(0.05, 0.2), {0, 0, 0.12}), -0.03, 1e-12);
  // The cone's apex is at +length/2, its base at -length/2.
  EXPECT_NEAR(signedDistance(cone(0.1, 0.2), {0, 0, -0.09}), -0.01, 1e-12);
  EXPECT_GT(signedDistance(cone(0.1, 0.2), {0.09, 0, 0.09}), 0.0);
}

class FieldOfShelf : public ::testing::Test {
 protected:
  FieldOfShelf() {
    // Three thin walls and a bar, like the cubicle shelf's parts.
    auto add = [&](const std::string& id, const Shape& s, const Eigen::Vector3d& at) {
      SceneObject o;
      o.id = id;
      o.shape = s;
      o.X_WS.translation() = at;
      scene_.objects.push_back(o);
    };
    add("back", Shape::box(0.02, 0.8, 0.6), {0.8, 0, 0.3});
    add("shelf", Shape::box(0.35, 0.8, 0.02), {0.6, 0, 0.3});
    add("side", Shape::box(0.35, 0.02, 0.6), {0.6, 0.2, 0.3});
    add("cane", Shape::cylinder(0.005, 0.5), {0.4, -0.2, 0.3});
    for (int i = 0; i < 4; ++i) objects_.push_back(i);
  }
  double exact(const Eigen::Vector3d& p) const {
    double d = 1e9;
    for (const auto& o : scene_.objects)
      d = std::min(d, signedDistance(o.shape, o.X_WS.inverse() * p));
    return d;
  }
  Scene scene_;
  std::vector<int> objects_;
};

// Trilinear interpolation of the distance to one convex object errs by at most about
// h^2 / (8 rho) at clearance rho: under 1.5 mm beyond 2 cm at a 1.5 cm grid. The field is
// within sqrt(3) h of the distance anywhere (the distance is 1-Lipschitz).
TEST_F(FieldOfShelf, InterpolatesTheExactDistance) {
  const double h = 0.015, band = 0.15;
  const DistanceField field(
      scene_, objects_, Eigen::AlignedBox3d(Eigen::Vector3d(-2, -2, -2), Eigen::Vector3d(2, 2, 2)),
      h, band);
  Random random(3);
  double worst_far = 0.0, worst = 0.0;
  int far = 0, close = 0;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d p(random.uniform(0.2, 1.0), random.uniform(-0.5, 0.5),
                            random.uniform(-0.1, 0.7));
    const double d = exact(p);
    if (d > band - 0.03) continue;  // near the band's clamp
    const double e = std::abs(field.distance(p) - d);
    worst = std::max(worst, e);
    if (d > 0.02) {
      worst_far = std::max(worst_far, e);
      ++far;
      close += e < 1.5e-3 ? 1 : 0;
    }
  }
  EXPECT_GT(far, 2000);
  // Where two objects are equally near the distance has a ridge (a kink), which the
  // interpolant rounds off by up to about h / 3; elsewhere the h^2 / (8 rho) bound holds.
  EXPECT_GT(close, 0.97 * far);
  EXPECT_LT(worst_far, h / 3);
  EXPECT_LT(worst, std::sqrt(3.0) * h);
  // Far from everything it reads the band, with no gradient.
  Eigen::Vector3d g;
  EXPECT_EQ(field.distance({-1.5, 0, 0}, &g), band);
  EXPECT_EQ(g.norm(), 0.0);
}

TEST_F(FieldOfShelf, GradientIsTheInterpolantsDerivative) {
  const DistanceField field(
      scene_, objects_, Eigen::AlignedBox3d(Eigen::Vector3d(-2, -2, -2), Eigen::Vector3d(2, 2, 2)),
      0.015, 0.15);
  Random random(4);
  const double step = 1e-7;
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d p(random.uniform(0.3, 0.9), random.uniform(-0.4, 0.4),
                            random.uniform(0.0, 0.6));
    Eigen::Vector3d g;
    field.distance(p, &g);
    for (int a = 0; a < 3; ++a) {
      Eigen::Vector3d e = Eigen::Vector3d::Zero();
      e[a] = step;
      const double numeric = (field.distance(p + e) - field.distance(p - e)) / (2 * step);
      EXPECT_NEAR(g[a], numeric, 1e-4) << p.transpose();
    }
  }
}

// Every point of every body of the UR5 with either tool lies in one of the body's balls.
TEST(CoveringSpheres, CoverEveryBody) {
  for (const char* tool_name : {"gripper", "cutter"}) {
    const RobotGeometry geometry = withTool(robotGeometry("ur5"), tool(tool_name));
    const auto spheres = coveringSpheres(geometry, 0.03);
    Random random(5);
    for (std::size_t b = 0; b < geometry.bodies.size(); ++b) {
      const Body& body = geometry.bodies[b];
      if (body.link == 0) continue;
      const double r = body.shape.boundingRadius();
      int inside = 0;
      for (int i = 0; i < 3000; ++i) {
        const Eigen::Vector3d p_S(random.uniform(-r, r), random.uniform(-r, r),
                                  random.uniform(-r, r));
        if (signedDistance(body.shape, p_S) > 0.0) continue;
        ++inside;
        const Eigen::Vector3d p_L = body.X_LS * p_S;
        bool covered = false;
        for (const auto& s : spheres) {
          covered = covered || (s.body == static_cast<int>(b) &&
                                (p_L - s.centre_L).norm() <= s.radius + 1e-12);
        }
        EXPECT_TRUE(covered) << body.name << " at " << p_S.transpose();
      }
      EXPECT_GT(inside, 0) << body.name;
    }
    EXPECT_LT(spheres.size(), 120u) << tool_name;
  }
}

// A world's field leaves out the objects a body may touch (the cane being cut).
TEST(DistanceFieldOfWorld, LeavesOutAllowedContacts) {
  const auto model = kinematics::urModel("ur5");
  const RobotGeometry geometry = withTool(robotGeometry("ur5"), tool("cutter"));
  Scene scene;
  SceneObject cane;
  cane.id = "cane";
  cane.shape = Shape::cylinder(0.005, 0.3);
  cane.X_WS.translation() << 0.5, 0, 0.3;
  SceneObject post = cane;
  post.id = "post";
  post.X_WS.translation() << 0.5, 0.4, 0.3;
  scene.objects = {cane, post};
  CollisionWorld world(model, geometry, scene, goalsets::jointLimitProfile("vine"));
  world.setAllowedContacts({{"cutter_disc", "cane"}});
  const DistanceField field = distanceField(world);
  EXPECT_NEAR(field.distance({0.5, 0.45, 0.3}), 0.045, 2e-3);  // the post is there
  EXPECT_EQ(field.distance({0.5, 0.0, 0.3}), field.band());    // the cane is not
}

}  // namespace
}  // namespace multigoal::collision
