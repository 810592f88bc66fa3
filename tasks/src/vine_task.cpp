// The vine-pruning task: procedurally generated grape vines in front of a UR5 that is mounted
// on a flat wall (the plane z = 0 of its base frame, which is why the vine profile limits the
// shoulder lift to [-pi, 0)). World "up" is the base's +x, the vine row runs along y, the vine
// stands about 0.55 m out from the wall. Each vine has a trunk, a two-armed cordon on the
// cordon wire, two foliage wires, and 5-8 canes: curved chains of thin cylinders (4-7 mm radius,
// 0.4-0.9 m long). Cut points are near the head, 3-14 cm along each cane from its base.
//
// A cut's goal region: the cutter's tool centre point at the cut point, the cane along the
// TCP's y axis (so it crosses the saw disc 30 mm from its centre, clear of the 20 mm motor), the
// disc axis perpendicular to the cane, and the rotation about the cane free. As in the paper, a cut
// is kept when 5 distinct collision-free arm poses are found by sampling that rotation; its
// goal is those 5 (pose, IK branch) pairs, 5 x 16 = 80 goal configurations in the vine profile.
// Each cut starts where the previous cut of the vine ended (a home pose for a vine's first).
#include <algorithm>
#include <cmath>

#include "multigoal/core/errors.h"
#include "multigoal/core/random.h"
#include "multigoal/goalsets/equivalent_configurations.h"
#include "multigoal/goalsets/goal_region.h"
#include "multigoal/kinematics/inverse_kinematics.h"
#include "multigoal/tasks/task.h"

namespace multigoal::tasks {
namespace {

constexpr int kPosesPerCut = 5;
constexpr int kAngleSamplesPerCut = 60;
constexpr double kSegmentLength = 0.06;
constexpr double kContactReach = 0.06;  // disc radius 0.045 + margin: cane segments it may touch

collision::SceneObject cylinder(const std::string& id, double radius, const Eigen::Vector3d& a,
                                const Eigen::Vector3d& b) {
  collision::SceneObject o;
  o.id = id;
  o.shape = collision::Shape::cylinder(quantise(radius), quantise((b - a).norm()));
  Pose pose = Pose::Identity();
  pose.translation() = 0.5 * (a + b);
  pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), (b - a).normalized())
                      .toRotationMatrix();
  o.X_WS = quantise(pose);
  return o;
}

struct Cane {
  std::vector<Eigen::Vector3d> points;  // polyline, first point at the cordon
  std::vector<std::string> segment_ids;
};

struct Vine {
  collision::Scene scene;
  std::vector<Cane> canes;
};

Vine makeVine(Random& rng, int index) {
  Vine vine;
  const std::string prefix = "v" + std::to_string(index) + "_";
  vine.scene.name = "vine_" + std::to_string(index);
  auto& objects = vine.scene.objects;
  // Mounting wall: the plane z = 0 of the robot's base, 1 mm behind the base.
  {
    collision::SceneObject wall;
    wall.id = "wall";
    wall.shape = collision::Shape::box(3.0, 3.0, 0.02);
    Pose pose = Pose::Identity();
    pose.translation() << 0.0, 0.0, -0.011;
    wall.X_WS = quantise(pose);
    objects.push_back(wall);
  }
  const Eigen::Vector3d head(rng.uniform(-0.10, 0.0), rng.uniform(-0.15, 0.15),
                             rng.uniform(0.52, 0.60));
  objects.push_back(cylinder(
      prefix + "trunk", 0.03,
      head + Eigen::Vector3d(-0.8, rng.uniform(-0.05, 0.05), rng.uniform(-0.03, 0.03)), head));
  // Cordon: two arms along the row on the cordon wire, each three sagging segments.
  for (int side : {-1, 1}) {
    const double length = rng.uniform(0.35, 0.5);
    Eigen::Vector3d a = head;
    for (int s = 1; s <= 3; ++s) {
      const double t = s / 3.0;
      Eigen::Vector3d b =
          head + Eigen::Vector3d(-0.02 * std::sin(M_PI * t) + rng.uniform(-0.01, 0.01),
                                 side * length * t, rng.uniform(-0.01, 0.01));
      objects.push_back(
          cylinder(prefix + "cordon" + (side < 0 ? "L" : "R") + std::to_string(s), 0.018, a, b));
      a = b;
    }
  }
  // Trellis wires along the row: the cordon wire and two foliage wires behind the canes.
  const double wire_x[3] = {head.x() - 0.02, head.x() + 0.30, head.x() + 0.55};
  const double wire_z[3] = {head.z(), head.z() + 0.03, head.z() + 0.03};
  for (int w = 0; w < 3; ++w) {
    objects.push_back(cylinder(prefix + "wire" + std::to_string(w), 0.002,
                               Eigen::Vector3d(wire_x[w], -1.2, wire_z[w]),
                               Eigen::Vector3d(wire_x[w], 1.2, wire_z[w])));
  }
  // Canes from spurs along the cordon, left to right.
  const int count = 5 + static_cast<int>(rng.index(4));
  std::vector<double> spurs;
  for (int c = 0; c < count; ++c) spurs.push_back(rng.uniform(-0.4, 0.4));
  std::sort(spurs.begin(), spurs.end());
  for (int c = 0; c < count; ++c) {
    Cane cane;
    Eigen::Vector3d p =
        head + Eigen::Vector3d(0.02, spurs[static_cast<std::size_t>(c)], rng.uniform(-0.02, 0.02));
    Eigen::Vector3d d =
        Eigen::Vector3d(1.0, rng.uniform(-0.5, 0.5), rng.uniform(-0.3, 0.3)).normalized();
    const double length = rng.uniform(0.4, 0.9);
    const double r0 = rng.uniform(0.004, 0.007);
    const int segments = static_cast<int>(std::ceil(length / kSegmentLength));
    cane.points.push_back(p);
    for (int s = 0; s < segments; ++s) {
      d = (d + Eigen::Vector3d(rng.uniform(-0.05, 0.1), rng.uniform(-0.15, 0.15),
                               rng.uniform(-0.08, 0.08)))
              .normalized();
      if (d.x() < 0.3) d = (d + Eigen::Vector3d(0.3, 0, 0)).normalized();
      const Eigen::Vector3d q = p + kSegmentLength * d;
      const double radius = r0 * (1.0 - 0.4 * s / std::max(1, segments - 1));
      const std::string id = prefix + "cane" + std::to_string(c) + "_" + std::to_string(s);
      objects.push_back(cylinder(id, radius, p, q));
      cane.segment_ids.push_back(id);
      cane.points.push_back(q);
      p = q;
    }
    vine.canes.push_back(cane);
  }
  return vine;
}

struct Cut {
  std::vector<goalsets::GoalPose> poses;
  RegionDescription region;
  std::vector<std::pair<std::string, std::string>> contacts;
};

// The cut goal region at arc length s along the cane, and the arm poses sampled from it.
bool makeCut(const TaskContext& context, collision::CollisionWorld& world, const Cane& cane,
             double s, std::uint64_t seed, Cut& cut) {
  const auto segment = static_cast<std::size_t>(std::min<double>(
      std::floor(s / kSegmentLength), static_cast<double>(cane.segment_ids.size() - 1)));
  const Eigen::Vector3d a = cane.points[segment];
  const Eigen::Vector3d b = cane.points[segment + 1];
  const Eigen::Vector3d tangent = (b - a).normalized();
  const Eigen::Vector3d point = a + (s - kSegmentLength * static_cast<double>(segment)) * tangent;

  // Nominal TCP frame: y along the cane, z (disc axis) perpendicular to it, as close to the
  // wall normal as it can be; the rotation about y (the cane) is free.
  const Eigen::Vector3d z =
      (Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ().dot(tangent) * tangent).normalized();
  Eigen::Matrix3d r;
  r.col(1) = tangent;
  r.col(2) = z;
  r.col(0) = tangent.cross(z);
  goalsets::GoalRegion region;
  region.nominal.linear() = r;
  region.nominal.translation() = point;
  region.free_axis_W = tangent;
  cut.region.nominal = quantise(region.nominal);
  cut.region.free_axis_W = tangent;

  cut.contacts.clear();
  for (std::size_t i = 0; i < cane.segment_ids.size(); ++i) {
    const Eigen::Vector3d mid = 0.5 * (cane.points[i] + cane.points[i + 1]);
    if ((mid - point).norm() < kContactReach + 0.5 * kSegmentLength) {
      cut.contacts.emplace_back("cutter_disc", cane.segment_ids[i]);
    }
  }
  world.setAllowedContacts(cut.contacts);

  cut.poses.clear();
  Random rng(seed);
  const auto samples = region.sample(kAngleSamplesPerCut, seed, 0.02);
  for (const Pose& sample : samples) {
    const Pose X_WT = quantise(sample);
    const kinematics::IkSolutions ik =
        kinematics::inverseKinematics(context.model, X_WT * context.tool.X_FT.inverse());
    // Branches in a seeded random order; the first collision-free one is this sample's arm pose.
    std::vector<int> order(static_cast<std::size_t>(ik.count));
    for (int i = 0; i < ik.count; ++i) order[static_cast<std::size_t>(i)] = i;
    for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng.index(i)]);
    for (int i : order) {
      const auto equivalents =
          goalsets::equivalentConfigurations(ik.q[static_cast<std::size_t>(i)], context.limits);
      if (equivalents.empty() || !world.isValid(equivalents.front())) continue;
      cut.poses.push_back({X_WT, ik.branch[static_cast<std::size_t>(i)]});
      break;
    }
    if (static_cast<int>(cut.poses.size()) == kPosesPerCut) return true;
  }
  return false;
}

// A home pose clear of the vine: the first of a few folded poses that is valid.
bool homeConfiguration(const collision::CollisionWorld& world, Configuration& home) {
  const double candidates[][6] = {{0.0, -2.2, 2.4, -1.8, -1.5708, 0.0},
                                  {0.0, -2.6, 2.6, -1.6, -1.5708, 0.0},
                                  {1.5708, -2.2, 2.4, -1.8, -1.5708, 0.0},
                                  {0.0, -1.9, 2.2, -2.0, -1.5708, 0.0}};
  for (const auto& c : candidates) {
    Configuration q;
    for (int i = 0; i < 6; ++i) q[i] = c[i];
    if (world.isValid(q)) {
      home = quantise(q);
      return true;
    }
  }
  return false;
}

}  // namespace

Task generateVineTask(std::uint64_t seed, int cuts, const ReachabilityCheck& check) {
  Task t;
  t.name = "vine";
  t.robot = "ur5";
  t.tool = "cutter";
  t.profile = "vine";
  t.generator = "vine seed " + std::to_string(seed);
  if (check.reachable) t.generator += "; " + check.description;
  const TaskContext context = loadContext(t);
  Random rng(seed);
  int total = 0;
  for (int v = 0; total < cuts; ++v) {
    if (v > 1000) throw InvalidArgument("vine generator: too few usable cuts");
    Vine vine = makeVine(rng, v);
    collision::CollisionWorld world(context.model, context.geometry, vine.scene, context.limits);
    Configuration start;
    if (!homeConfiguration(world, start)) continue;
    std::vector<std::pair<std::string, std::string>> previous_contacts;
    std::vector<Query> queries;
    for (std::size_t c = 0;
         c < vine.canes.size() && total + static_cast<int>(queries.size()) < cuts; ++c) {
      for (double s : {rng.uniform(0.03, 0.06), rng.uniform(0.09, 0.14)}) {
        if (total + static_cast<int>(queries.size()) >= cuts) break;
        Cut cut;
        if (!makeCut(context, world, vine.canes[c], s, rng.engine()(), cut)) continue;
        Query q;
        q.id = "vine" + std::to_string(v) + "_cane" + std::to_string(c) + "_" +
               std::to_string(queries.size());
        q.scene = static_cast<int>(t.scenes.size());
        q.start = start;
        q.goal_poses = cut.poses;
        q.has_region = true;
        q.region = cut.region;
        q.allowed_contacts = cut.contacts;
        for (const auto& pc : previous_contacts) {
          if (std::find(q.allowed_contacts.begin(), q.allowed_contacts.end(), pc) ==
              q.allowed_contacts.end()) {
            q.allowed_contacts.push_back(pc);
          }
        }
        // The start must be valid with this query's contacts; the next cut starts at this
        // cut's valid goal configuration closest to this start.
        world.setAllowedContacts(q.allowed_contacts);
        if (!world.isValid(q.start)) continue;
        const goalsets::GoalSet goals = goalsets::computeGoalConfigurations(
            context.model, context.limits, q.goal_poses, context.tool.X_FT);
        if (check.reachable && !check.reachable(world, q.start, goals)) continue;
        const goalsets::GoalSet ranked = goals.closest(q.start, goals.size());
        bool advanced = false;
        for (const auto& g : ranked) {
          if (world.isValid(g.q)) {
            start = quantise(g.q);
            advanced = world.isValid(start);
            if (advanced) break;
          }
        }
        if (!advanced) continue;
        queries.push_back(q);
        previous_contacts = cut.contacts;
      }
    }
    if (queries.empty()) continue;
    total += static_cast<int>(queries.size());
    t.scenes.push_back(vine.scene);
    for (auto& q : queries) t.queries.push_back(q);
  }
  return t;
}

}  // namespace multigoal::tasks
