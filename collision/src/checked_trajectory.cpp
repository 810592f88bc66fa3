#include "multigoal/collision/checked_trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "multigoal/core/errors.h"

namespace multigoal::collision {
namespace {

// Largest distance of a chord from its arc (rad): R (1 - cos(theta / 2)) ~ c^2 / (8 R) for a
// chord of length c, so chords of at most sqrt(8 R eps) stay within eps.
constexpr double kChordDeviation = 1e-5;
// A blend is never cut into more chords than this (a radius of 1e-6 rad over a turn of pi
// needs one; a blend of a 100 rad path at the largest deviation a few thousand).
constexpr double kMaxChords = 1e5;

kinematics::Configuration configuration(const Eigen::VectorXd& q) {
  if (q.size() != kinematics::kNumJoints) {
    throw InvalidArgument("a checked trajectory needs " + std::to_string(kinematics::kNumJoints) +
                          " joints, got " + std::to_string(q.size()));
  }
  return q;
}

}  // namespace

std::string pieceProblem(const PathReferee& referee, const trajectory::BlendedPath& blended,
                         std::size_t piece) {
  const double length = blended.pieceLength(piece);
  const double radius = blended.pieceRadii().at(piece);
  double chords = 1.0;
  if (radius > 0.0) {
    const double longest = std::sqrt(8.0 * radius * kChordDeviation);
    chords = std::clamp(std::ceil(length / longest), 1.0, kMaxChords);
  }
  const auto n = static_cast<std::size_t>(chords);
  Path points;
  points.reserve(n + 1);
  for (std::size_t i = 0; i <= n; ++i) {
    const double u = length * static_cast<double>(i) / static_cast<double>(n);
    points.push_back(configuration(blended.positionInPiece(piece, u)));
  }
  return referee.reject(points);
}

CheckedTrajectory checkedTimeOptimal(const PathReferee& referee, const trajectory::Waypoints& path,
                                     const Eigen::VectorXd& max_velocity,
                                     const Eigen::VectorXd& max_acceleration,
                                     const trajectory::TimeOptimalOptions& options) {
  CheckedTrajectory out;
  const trajectory::Waypoints w = trajectory::removeRepeatedWaypoints(path);
  Path corners;
  for (const auto& q : w) corners.push_back(configuration(q));
  out.problem = referee.reject(corners);
  if (!out.problem.empty()) return out;

  std::vector<double> asked = options.corner_deviations;
  if (asked.empty()) asked.assign(w.size(), options.max_deviation);
  trajectory::TimeOptimalOptions timing = options;
  timing.corner_deviations = asked;
  // A blend's shape depends only on its corner, its two neighbours and its own deviation, so
  // a blend found clear stays clear while its deviation stays.
  std::vector<bool> clear(w.size(), false);
  std::vector<int> halvings(w.size(), 0);
  for (;;) {
    trajectory::TimeOptimalTrajectory timed(w, max_velocity, max_acceleration, timing);
    const trajectory::BlendedPath& blended = timed.path();
    bool changed = false;
    for (std::size_t p = 0; p < blended.pieces(); ++p) {
      const int corner = blended.pieceCorner(p);
      if (corner < 0 || clear[static_cast<std::size_t>(corner)]) continue;
      const auto c = static_cast<std::size_t>(corner);
      if (pieceProblem(referee, blended, p).empty()) {
        clear[c] = true;
        continue;
      }
      changed = true;
      if (++halvings[c] > kMaxHalvings) {
        timing.corner_deviations[c] = 0.0;  // no blend: the path's checked corner, at rest
        clear[c] = true;
      } else {
        timing.corner_deviations[c] *= 0.5;
      }
    }
    if (!changed) {
      out.trajectory.emplace(std::move(timed));
      break;
    }
  }
  out.corner_deviations = timing.corner_deviations;
  for (std::size_t c = 0; c < w.size(); ++c) {
    if (out.corner_deviations[c] != asked[c]) ++out.corners_shrunk;
    if (out.corner_deviations[c] == 0.0 && asked[c] > 0.0) ++out.corners_stopped;
  }
  return out;
}

CheckedTrajectory executedTrajectory(const PathReferee& referee, const trajectory::Waypoints& path,
                                     const Eigen::VectorXd& max_velocity,
                                     const Eigen::VectorXd& max_acceleration) {
  if (trajectory::removeRepeatedWaypoints(path).size() < 2) return {};
  CheckedTrajectory checked = checkedTimeOptimal(referee, path, max_velocity, max_acceleration);
  if (!checked.trajectory) {
    throw std::logic_error("a reported path fails the exact referee: " + checked.problem);
  }
  return checked;
}

}  // namespace multigoal::collision
