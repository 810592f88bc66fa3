#pragma once
/// \file
/// \brief The exact referee of returned paths: FCL's shapes as they are (no padding), checks
/// 2 mm apart. A path that the planners' checker (padded bodies, 1 cm apart, or the sphere
/// checker) accepts always passes, so a rejection here is a bug to count and show, never a
/// path to report.

#include <string>
#include <vector>

#include "multigoal/collision/collision_world.h"

namespace multigoal::collision {

/// \brief "" when every waypoint and segment of `path` is valid in `world` (its checker,
/// padding and motion resolution as set); otherwise what is wrong and where ("waypoint 3:
/// forearm - shelf_wall_1", "segment 2 is in collision").
std::string pathProblem(const CollisionWorld& world, const Path& path);

class PathReferee {
 public:
  /// \brief The world's robot, scene, limits and allowed contacts, checked by FCL.
  explicit PathReferee(const CollisionWorld& world, double resolution = 0.002);

  /// \brief pathProblem() in the exact world.
  std::string reject(const Path& path) const;

  const CollisionWorld& world() const { return exact_; }

 private:
  CollisionWorld exact_;
};

}  // namespace multigoal::collision
