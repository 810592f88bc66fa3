#include "multigoal/collision/path_referee.h"

namespace multigoal::collision {

PathReferee::PathReferee(const CollisionWorld& world, double resolution) : exact_(world) {
  exact_.setChecker(CollisionWorld::Checker::kFcl);
  exact_.setPadding(0.0);
  exact_.setMotionResolution(resolution);
}

std::string pathProblem(const CollisionWorld& world, const Path& path) {
  for (std::size_t i = 0; i < path.size(); ++i) {
    const ValidityReport report = world.check(path[i], false);
    if (!report.valid) return "waypoint " + std::to_string(i) + ": " + report.describe();
  }
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (!world.isMotionValid(path[i - 1], path[i])) {
      return "segment " + std::to_string(i) + " is in collision";
    }
  }
  return "";
}

std::string PathReferee::reject(const Path& path) const { return pathProblem(exact_, path); }

}  // namespace multigoal::collision
