#pragma once
/// \file
/// \brief A waypoint path turned into straight segments joined by circular blends that stay
/// within a maximum deviation of each interior waypoint (Kunz and Stilman 2012, section III),
/// parameterised by arc length s.

#include <Eigen/Core>
#include <vector>

#include "multigoal/trajectory/path.h"

namespace multigoal::trajectory {

class BlendedPath {
 public:
  /// \brief Throws InvalidArgument for fewer than two distinct waypoints or a deviation <= 0.
  BlendedPath(const Waypoints& waypoints, double max_deviation);

  double length() const { return length_; }
  Eigen::Index joints() const { return joints_; }

  /// \brief q(s), q'(s) = dq/ds (unit length) and q''(s) = d2q/ds2.
  Eigen::VectorXd position(double s) const;
  Eigen::VectorXd tangent(double s) const;
  Eigen::VectorXd curvature(double s) const;

  /// \brief q'(s) and q''(s) written into the caller's vectors (no allocation).
  void derivatives(double s, Eigen::Ref<Eigen::VectorXd> tangent,
                   Eigen::Ref<Eigen::VectorXd> curvature) const;

  /// \brief The arc lengths where one piece ends and the next begins (curvature jumps there).
  std::vector<double> pieceBoundaries() const;

  /// \brief The radius of each piece, in the order of pieceBoundaries() (0 for straight ones).
  std::vector<double> pieceRadii() const;

  /// \brief Whether the piece at s is a circular blend.
  bool isCircular(double s) const;

 private:
  struct Piece {
    double start = 0.0;  // arc length where the piece starts
    double length = 0.0;
    bool circular = false;
    Eigen::VectorXd a;  // linear: start point; circular: centre
    Eigen::VectorXd x;  // linear: unit direction; circular: unit vector centre -> arc start
    Eigen::VectorXd y;  // circular: unit tangent at the arc start
    double radius = 0.0;
  };
  const Piece& pieceAt(double s) const;

  std::vector<Piece> pieces_;
  double length_ = 0.0;
  Eigen::Index joints_ = 0;
};

}  // namespace multigoal::trajectory
