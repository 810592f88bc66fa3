#pragma once
/// \file
/// \brief The length of a joint-space path, the metric every planner, the optimiser and the
/// comparison report: the sum of the Euclidean distances between consecutive configurations
/// (rad). Angles are never wrapped: a joint turned through 2 pi has moved 2 pi.

#include <vector>

namespace multigoal::kinematics {

/// \brief For any vector of Eigen vectors (Configuration, Eigen::VectorXd); 0 for fewer than
/// two points. Sums in order, so that a path's length is the same number on every route.
template <class Point>
double pathLength(const std::vector<Point>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

}  // namespace multigoal::kinematics
