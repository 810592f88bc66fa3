#pragma once
/// \file
/// \brief A waypoint path turned into straight segments joined by circular blends that stay
/// within a maximum deviation of each interior waypoint (Kunz and Stilman 2012, section III),
/// parameterised by arc length s.
///
/// A blend whose radius would be below kMinBlendRadius is not made: the corner stays sharp
/// and a trajectory must pass it at rest (the limit of a vanishing blend, whose speed cap
/// sqrt(a R) goes to zero). Arc length is a double of the order of the path's length, so a
/// blend of 1e-18 rad would fall between two representable values of s and vanish, leaving a
/// corner taken at full speed; 1e-6 rad is far below any arm's repeatability and leaves the
/// shortest blend cell (R / 100) ten million ulps long on a path of 100 rad. Near-reversals
/// (a turn of almost pi) give such radii at any deviation, and a deviation of 0 asks for
/// sharp corners everywhere.

#include <Eigen/Core>
#include <vector>

#include "multigoal/trajectory/path.h"

namespace multigoal::trajectory {

/// \brief The smallest blend radius made (rad); smaller ones leave the corner sharp.
inline constexpr double kMinBlendRadius = 1e-6;

class BlendedPath {
 public:
  /// \brief Throws InvalidArgument for fewer than two distinct waypoints or a deviation that
  /// is negative or NaN. A deviation of 0 leaves every corner sharp.
  BlendedPath(const Waypoints& waypoints, double max_deviation);

  /// \brief The same with a deviation of its own at each corner: `deviations[i]` for waypoint i
  /// of the path with repeats removed (removeRepeatedWaypoints), one entry per waypoint (the
  /// ends' are unused). Throws InvalidArgument for a wrong count or an entry that is negative
  /// or NaN.
  BlendedPath(const Waypoints& waypoints, const std::vector<double>& deviations);

  double length() const { return length_; }
  Eigen::Index joints() const { return joints_; }

  /// \brief q(s), q'(s) = dq/ds (unit length) and q''(s) = d2q/ds2.
  Eigen::VectorXd position(double s) const;
  Eigen::VectorXd tangent(double s) const;
  Eigen::VectorXd curvature(double s) const;

  /// \brief q'(s) and q''(s) written into the caller's vectors (no allocation).
  void derivatives(double s, Eigen::Ref<Eigen::VectorXd> tangent,
                   Eigen::Ref<Eigen::VectorXd> curvature) const;

  /// \brief The same in piece `piece`'s own arc length u in [0, its length]: exact at the
  /// piece's ends however long the path (a global s near a piece's end may round into the
  /// next piece once ulp(s) exceeds the distance to it).
  void derivativesInPiece(std::size_t piece, double u, Eigen::Ref<Eigen::VectorXd> tangent,
                          Eigen::Ref<Eigen::VectorXd> curvature) const;
  Eigen::VectorXd positionInPiece(std::size_t piece, double u) const;

  /// \brief The arc lengths where one piece ends and the next begins (curvature jumps there).
  std::vector<double> pieceBoundaries() const;

  /// \brief The number of pieces and the length of one (exact, not a difference of arc
  /// lengths).
  std::size_t pieces() const { return pieces_.size(); }
  double pieceLength(std::size_t piece) const { return pieces_.at(piece).length; }

  /// \brief The radius of each piece, in the order of pieceBoundaries() (0 for straight ones).
  std::vector<double> pieceRadii() const;

  /// \brief For each piece, in the order of pieceRadii(), whether the tangent jumps where it
  /// starts (a sharp corner, to be passed at rest).
  std::vector<bool> pieceStartsSharp() const;

  /// \brief The waypoint (of the path with repeats removed) whose corner piece `piece` blends,
  /// or -1 for a straight piece.
  int pieceCorner(std::size_t piece) const { return pieces_.at(piece).corner; }

  /// \brief Whether the piece at s is a circular blend.
  bool isCircular(double s) const;

 private:
  struct Piece {
    double start = 0.0;  // arc length where the piece starts
    double length = 0.0;
    bool circular = false;
    bool sharp_start = false;  // the previous piece meets this one at an angle
    Eigen::VectorXd a;         // linear: start point; circular: centre
    Eigen::VectorXd x;         // linear: unit direction; circular: unit vector centre -> arc start
    Eigen::VectorXd y;         // circular: unit tangent at the arc start
    double radius = 0.0;
    int corner = -1;  // circular: the waypoint it blends
  };
  void build(const Waypoints& distinct, const std::vector<double>& deviations);
  const Piece& pieceAt(double s) const;

  std::vector<Piece> pieces_;
  double length_ = 0.0;
  Eigen::Index joints_ = 0;
};

}  // namespace multigoal::trajectory
