#include "multigoal/trajectory/blended_path.h"

#include <algorithm>
#include <cmath>

#include "multigoal/core/errors.h"

namespace multigoal::trajectory {

namespace {

Waypoints distinctWaypoints(const Waypoints& input) {
  Waypoints w = removeRepeatedWaypoints(input);
  if (w.size() < 2) {
    throw InvalidArgument("a path needs at least two distinct waypoints, got " +
                          std::to_string(w.size()));
  }
  return w;
}

}  // namespace

BlendedPath::BlendedPath(const Waypoints& input, double max_deviation) {
  if (!(max_deviation >= 0.0)) {
    throw InvalidArgument("maximum deviation must be zero or positive");
  }
  const Waypoints w = distinctWaypoints(input);
  build(w, std::vector<double>(w.size(), max_deviation));
}

BlendedPath::BlendedPath(const Waypoints& input, const std::vector<double>& deviations) {
  const Waypoints w = distinctWaypoints(input);
  if (deviations.size() != w.size()) {
    throw InvalidArgument("corner deviations: " + std::to_string(deviations.size()) +
                          " entries for a path of " + std::to_string(w.size()) +
                          " distinct waypoints");
  }
  for (double d : deviations) {
    if (!(d >= 0.0)) throw InvalidArgument("corner deviations must be zero or positive");
  }
  build(w, deviations);
}

void BlendedPath::build(const Waypoints& w, const std::vector<double>& deviations) {
  joints_ = w.front().size();

  // Blend at each interior waypoint: the arc touches both segments at distance `reach` from
  // the waypoint; `reach` is capped at half of each neighbouring segment and by the deviation
  // (the arc's midpoint lies max_deviation from the waypoint at most).
  const std::size_t n = w.size();
  std::vector<double> reach(n, 0.0);
  std::vector<Piece> blends(n);
  std::vector<bool> sharp(n, false);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Eigen::VectorXd in = (w[i] - w[i - 1]).normalized();
    const Eigen::VectorXd out = (w[i + 1] - w[i]).normalized();
    const double cos_angle = std::clamp(in.dot(out), -1.0, 1.0);
    const double angle = std::acos(cos_angle);
    if (angle < 1e-9) continue;  // straight on: no blend
    const double half = 0.5 * angle;
    const double deviation_reach = deviations[i] * std::sin(half) / (1.0 - std::cos(half));
    const double r =
        std::min({0.5 * (w[i] - w[i - 1]).norm(), 0.5 * (w[i + 1] - w[i]).norm(), deviation_reach});
    const double radius = r / std::tan(half);
    if (!(radius >= kMinBlendRadius)) {  // too small to follow in arc length: stop there
      sharp[i] = true;
      continue;
    }
    reach[i] = r;
    Piece& b = blends[i];
    b.circular = true;
    b.radius = radius;
    b.corner = static_cast<int>(i);
    const Eigen::VectorXd bisector = (out - in).normalized();
    b.a = w[i] + bisector * (b.radius / std::cos(half));
    const Eigen::VectorXd arc_start = w[i] - reach[i] * in;
    b.x = (arc_start - b.a).normalized();
    b.y = in;
    b.length = angle * b.radius;
  }
  double s = 0.0;
  bool pending_sharp = false;  // a sharp corner whose line was too short to keep
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Eigen::VectorXd dir = (w[i + 1] - w[i]).normalized();
    Piece line;
    line.a = w[i] + reach[i] * dir;
    line.x = dir;
    line.length = (w[i + 1] - w[i]).norm() - reach[i] - reach[i + 1];
    line.start = s;
    line.sharp_start = sharp[i] || pending_sharp;
    pending_sharp = false;
    if (line.length > 1e-12) {
      pieces_.push_back(line);
      s += line.length;
    } else {
      pending_sharp = line.sharp_start;
    }
    if (i + 2 < n && blends[i + 1].circular) {
      Piece b = blends[i + 1];
      b.start = s;
      b.sharp_start = pending_sharp;
      pending_sharp = false;
      pieces_.push_back(b);
      s += b.length;
    }
  }
  length_ = s;
}

const BlendedPath::Piece& BlendedPath::pieceAt(double s) const {
  auto it = std::upper_bound(pieces_.begin(), pieces_.end(), s,
                             [](double value, const Piece& p) { return value < p.start; });
  if (it != pieces_.begin()) --it;
  return *it;
}

Eigen::VectorXd BlendedPath::position(double s) const {
  const Piece& p = pieceAt(s);
  return positionInPiece(static_cast<std::size_t>(&p - pieces_.data()), s - p.start);
}

Eigen::VectorXd BlendedPath::positionInPiece(std::size_t piece, double u) const {
  const Piece& p = pieces_.at(piece);
  u = std::clamp(u, 0.0, p.length);
  if (!p.circular) return p.a + u * p.x;
  const double phi = u / p.radius;
  return p.a + p.radius * (std::cos(phi) * p.x + std::sin(phi) * p.y);
}

Eigen::VectorXd BlendedPath::tangent(double s) const {
  const Piece& p = pieceAt(s);
  if (!p.circular) return p.x;
  const double phi = std::clamp(s - p.start, 0.0, p.length) / p.radius;
  return -std::sin(phi) * p.x + std::cos(phi) * p.y;
}

Eigen::VectorXd BlendedPath::curvature(double s) const {
  const Piece& p = pieceAt(s);
  if (!p.circular) return Eigen::VectorXd::Zero(joints_);
  const double phi = std::clamp(s - p.start, 0.0, p.length) / p.radius;
  return (-1.0 / p.radius) * (std::cos(phi) * p.x + std::sin(phi) * p.y);  // as derivativesInPiece
}

void BlendedPath::derivatives(double s, Eigen::Ref<Eigen::VectorXd> tangent,
                              Eigen::Ref<Eigen::VectorXd> curvature) const {
  const Piece& p = pieceAt(s);
  derivativesInPiece(static_cast<std::size_t>(&p - pieces_.data()), s - p.start, tangent,
                     curvature);
}

void BlendedPath::derivativesInPiece(std::size_t piece, double u,
                                     Eigen::Ref<Eigen::VectorXd> tangent,
                                     Eigen::Ref<Eigen::VectorXd> curvature) const {
  const Piece& p = pieces_.at(piece);
  if (!p.circular) {
    tangent = p.x;
    curvature.setZero();
    return;
  }
  const double phi = std::clamp(u, 0.0, p.length) / p.radius;
  const double c = std::cos(phi), sn = std::sin(phi);
  tangent = -sn * p.x + c * p.y;
  curvature = (-1.0 / p.radius) * (c * p.x + sn * p.y);
}

bool BlendedPath::isCircular(double s) const { return pieceAt(s).circular; }

std::vector<bool> BlendedPath::pieceStartsSharp() const {
  std::vector<bool> out;
  for (const auto& p : pieces_) out.push_back(p.sharp_start);
  return out;
}

std::vector<double> BlendedPath::pieceRadii() const {
  std::vector<double> out;
  for (const auto& p : pieces_) out.push_back(p.circular ? p.radius : 0.0);
  return out;
}

std::vector<double> BlendedPath::pieceBoundaries() const {
  std::vector<double> out;
  for (const auto& p : pieces_) out.push_back(p.start);
  out.push_back(length_);
  return out;
}

}  // namespace multigoal::trajectory
