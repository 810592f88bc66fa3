#include "multigoal/trajectory/time_optimal.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "multigoal/core/errors.h"

namespace multigoal::trajectory {
namespace {

constexpr double kHuge = 1e12;        // stands in for "no bound" on path acceleration
constexpr double kTangentEps = 1e-9;  // joints barely moving along the path bound nothing
constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

// The grid. A straight piece is one cell: its bounds are constant, so its fastest profile
// (accelerate, cruise, decelerate) is known in closed form. A blend of radius R is cut into
// cells no longer than min(path_step, R / 100), so q' and q'' turn by at most 0.01 rad in
// a cell.
//
// Per cell, admissible path accelerations at x = sdot^2 (x at the cell's start) are
// lo(x) <= u <= hi(x), lo = max_c (-A_c - B_c x), hi = min_c (A_c - B_c x). Each joint j
// gives three constraints: -a_j <= q'_j u + q''_j x <= a_j at the cell's start, and the
// same at its middle and end, where x is x + ds u and x + 2 ds u, i.e. with q'_j + ds q''_j
// and q'_j + 2 ds q''_j in place of q'_j. Straight cells have B = 0. The rows are not stored:
// each pass computes a cell's from the path's derivatives at its ends and middle, so memory
// is the cells' alone, a few doubles each.
struct TimeOptimalTrajectory::PhaseGrid {
  struct GridCell {
    double u0, u1;        // where the cell starts and ends in its piece's own arc length
    double cap;           // velocity and acceleration limit curves, the lower of both ends
    std::uint32_t piece;  // fewer pieces than kMaxCells
    bool straight;
    bool rest;  // starts at a sharp corner: passed at rest
  };
  std::vector<GridCell> cells;
};

namespace {

// A cell's constraint rows, those of joints that move along it (the others bound nothing).
struct Rows {
  static constexpr int kMax = 48;  // 3 per joint, at most 16 joints
  int n = 0;
  double A[kMax], B[kMax];
  double hi(double x) const {
    double v = kHuge;
    for (int c = 0; c < n; ++c) v = std::min(v, A[c] - B[c] * x);
    return v;
  }
  double lo(double x) const {
    double v = -kHuge;
    for (int c = 0; c < n; ++c) v = std::max(v, -A[c] - B[c] * x);
    return v;
  }
};

// The path's derivatives at a cell's start (slot 0), middle (1) and end (2; blends only),
// walking the cells either way: consecutive cells of a blend share an end, the same arc length
// computed the same way, whose derivatives are reused rather than evaluated again. On a blend's
// arc q' = -sin(phi) x + cos(phi) y and q'' = -(cos(phi) x + sin(phi) y) / R are linear in
// (cos, sin), so the middle's are the ends' sum over 2 cos(dphi / 2), one cosine a blend
// (its cells are of one length) instead of a sine and a cosine a cell.
class CellDerivatives {
 public:
  CellDerivatives(const BlendedPath& path, Eigen::Index m)
      : path_(path),
        radii_(path.pieceRadii()),
        d1_(3, Eigen::VectorXd(m)),
        d2_(3, Eigen::VectorXd(m)) {}

  void of(std::size_t piece, double u0, double u1, bool straight) {
    if (straight) {
      evaluate(0, piece, u0);
      known_ = false;
      return;
    }
    const bool same = known_ && piece == piece_;
    if (same && u0 == end_) {  // forward: the last end is this start
      swap(0, 2);
      evaluate(2, piece, u1);
    } else if (same && u1 == start_) {  // backward: the last start is this end
      swap(0, 2);
      evaluate(0, piece, u0);
    } else {
      evaluate(0, piece, u0);
      evaluate(2, piece, u1);
    }
    if (piece != half_piece_) {
      half_ = 0.5 / std::cos(0.5 * (u1 - u0) / radii_[piece]);
      half_piece_ = piece;
    }
    d1_[1] = half_ * (d1_[0] + d1_[2]);
    d2_[1] = half_ * (d2_[0] + d2_[2]);
    known_ = true;
    piece_ = piece;
    start_ = u0;
    end_ = u1;
  }
  const Eigen::VectorXd& d1(int slot) const { return d1_[static_cast<std::size_t>(slot)]; }
  const Eigen::VectorXd& d2(int slot) const { return d2_[static_cast<std::size_t>(slot)]; }

 private:
  void evaluate(int slot, std::size_t piece, double u) {
    const auto k = static_cast<std::size_t>(slot);
    path_.derivativesInPiece(piece, u, d1_[k], d2_[k]);
  }
  void swap(int a, int b) {
    d1_[static_cast<std::size_t>(a)].swap(d1_[static_cast<std::size_t>(b)]);
    d2_[static_cast<std::size_t>(a)].swap(d2_[static_cast<std::size_t>(b)]);
  }
  const BlendedPath& path_;
  const std::vector<double> radii_;
  std::vector<Eigen::VectorXd> d1_, d2_;
  bool known_ = false;
  std::size_t piece_ = 0, half_piece_ = static_cast<std::size_t>(-1);
  double start_ = 0.0, end_ = 0.0;
  double half_ = 0.5;  // 1 / (2 cos(dphi / 2)) of half_piece_'s cells
};

// The rows of a cell of length ds from the derivatives at its start, middle and end.
void cellRows(const CellDerivatives& d, bool straight, double ds,
              const Eigen::VectorXd& max_acceleration, Rows& r) {
  r.n = 0;
  const Eigen::VectorXd &d1 = d.d1(0), &d2 = d.d2(0);
  for (Eigen::Index j = 0; j < d1.size(); ++j) {
    const int ends = straight ? 1 : 3;
    const double tangents[3] = {d1[j], straight ? 0.0 : d.d1(1)[j] + ds * d.d2(1)[j],
                                straight ? 0.0 : d.d1(2)[j] + 2.0 * ds * d.d2(2)[j]};
    const double curvatures[3] = {d2[j], straight ? 0.0 : d.d2(1)[j], straight ? 0.0 : d.d2(2)[j]};
    for (int e = 0; e < ends; ++e) {
      if (std::abs(tangents[e]) <= kTangentEps) continue;
      const double inverse = 1.0 / tangents[e];  // one division a row
      r.A[r.n] = max_acceleration[j] * std::abs(inverse);
      r.B[r.n] = straight ? 0.0 : curvatures[e] * inverse;
      ++r.n;
    }
  }
}

}  // namespace

TimeOptimalTrajectory::PhaseGrid TimeOptimalTrajectory::buildGrid(
    const TimeOptimalOptions& options) const {
  const Eigen::Index m = path_.joints();
  PhaseGrid phase;
  std::vector<PhaseGrid::GridCell>& grid = phase.cells;
  const auto bounds = path_.pieceBoundaries();
  const auto radii = path_.pieceRadii();
  const auto sharp = path_.pieceStartsSharp();
  auto cellsOf = [&](std::size_t p) {
    const double len = path_.pieceLength(p);
    return radii[p] == 0.0
               ? 1
               : static_cast<int>(std::ceil(len / std::min(options.path_step, 0.01 * radii[p])));
  };
  std::size_t total_cells = 0;
  for (std::size_t p = 0; p + 1 < bounds.size(); ++p) {
    total_cells += static_cast<std::size_t>(cellsOf(p));
  }
  if (total_cells > kMaxCells) {
    throw InvalidArgument("the path needs " + std::to_string(total_cells) +
                          " phase-plane cells, more than the limit of " +
                          std::to_string(kMaxCells) + " (about " + std::to_string(kBytesPerCell) +
                          " bytes each)");
  }
  grid.reserve(total_cells);
  Eigen::VectorXd d1(m), d2(m), d1r(m), d2r(m);
  for (std::size_t p = 0; p + 1 < bounds.size(); ++p) {
    // In the piece's own arc length, so that its two ends are evaluated in it exactly.
    const double len = path_.pieceLength(p);
    const bool straight = radii[p] == 0.0;
    const int count = cellsOf(p);
    path_.derivativesInPiece(p, 0.0, d1, d2);
    double cap_start = capFrom(d1, d2, !straight);
    for (int c = 0; c < count; ++c) {
      const double u0 = len * c / count;
      const double u1 = c + 1 == count ? len : len * (c + 1) / count;
      path_.derivativesInPiece(p, u1, d1r, d2r);
      const double cap_end = capFrom(d1r, d2r, !straight);
      grid.push_back({u0, u1, std::min(cap_start, cap_end), static_cast<std::uint32_t>(p), straight,
                      c == 0 && sharp[p]});
      cap_start = cap_end;
    }
  }
  return phase;
}

std::vector<double> TimeOptimalTrajectory::backwardPass(const PhaseGrid& phase) const {
  const auto& grid = phase.cells;
  const std::size_t n = grid.size();
  CellDerivatives d(path_, path_.joints());
  Rows r;
  // Backward from rest at the end: x_max[k], the highest x at the start of cell k from which
  // the rest of the path can still be followed within the limits. With u = lo_k(x), the
  // condition x + 2 ds lo_k(x) <= x_max[k + 1] is one linear bound on x per constraint.
  std::vector<double> x_max(n + 1, 0.0);
  for (std::size_t k = n; k-- > 0;) {
    const PhaseGrid::GridCell& g = grid[k];
    const double ds = g.u1 - g.u0;
    d.of(g.piece, g.u0, g.u1, g.straight);
    cellRows(d, g.straight, ds, max_acceleration_, r);
    double bound = g.cap * g.cap;
    if (k > 0) bound = std::min(bound, grid[k - 1].cap * grid[k - 1].cap);
    for (int c = 0; c < r.n; ++c) {
      const double slope = 1.0 - 2.0 * ds * r.B[c];
      if (slope > 0.0) bound = std::min(bound, (x_max[k + 1] + 2.0 * ds * r.A[c]) / slope);
    }
    if (!g.straight) {
      // The cell's own acceleration limit: some u satisfies every row while lo(x) <= hi(x),
      // i.e. -A_c - B_c x <= A_d - B_d x for every pair, x <= (A_c + A_d) / |B_c - B_d|. The
      // caps at the cell's ends use the exact q' there; the rows at its middle and end use q'
      // shifted by the speed change across the cell, and can close first near a switching
      // point. g(x) = hi(x) - lo(x) is concave with g(0) > 0, so where the rows still meet at
      // x = bound no pair's quotient is below it, and the pairs need not be visited (most
      // cells, away from switching points); else each pair once, dividing only where the
      // quotient may lower the bound.
      if (r.lo(bound) <= r.hi(bound)) {
        x_max[k] = g.rest ? 0.0 : std::max(0.0, bound);
        continue;
      }
      for (int c = 0; c < r.n; ++c) {
        for (int e = c + 1; e < r.n; ++e) {
          const double gap = std::abs(r.B[c] - r.B[e]);
          const double room = r.A[c] + r.A[e];
          if (gap > 0.0 && room < bound * gap) bound = std::min(bound, room / gap);
        }
      }
    }
    x_max[k] = g.rest ? 0.0 : std::max(0.0, bound);
  }
  return x_max;
}

void TimeOptimalTrajectory::forwardPass(const PhaseGrid& phase, const std::vector<double>& x_max) {
  const auto& grid = phase.cells;
  const std::size_t n = grid.size();
  CellDerivatives d(path_, path_.joints());
  Rows r;
  // Forward from rest at the largest admissible acceleration below the backward curve.
  cells_.reserve(n);
  double x = 0.0;
  double t = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const PhaseGrid::GridCell& g = grid[k];
    Cell c{};
    c.piece = g.piece;
    c.u0 = g.u0;
    c.ds = g.u1 - g.u0;
    c.t0 = t;
    c.v0 = std::sqrt(x);
    d.of(g.piece, g.u0, g.u1, g.straight);
    cellRows(d, g.straight, c.ds, max_acceleration_, r);
    if (g.straight) {
      // Accelerate at A, cruise at the cap, decelerate at A to the highest admissible end.
      const double a = std::min(r.hi(0.0), kHuge);
      const double x_end = std::min({x_max[k + 1], x + 2.0 * a * c.ds, g.cap * g.cap});
      c.v1 = std::sqrt(x_end);
      c.accel = c.decel = a;
      const double peak2 = std::min(g.cap * g.cap, 0.5 * (x + x_end) + a * c.ds);
      c.peak = std::sqrt(std::max({peak2, x, x_end}));
      c.t_accel = (c.peak - c.v0) / a;
      c.t_decel = (c.peak - c.v1) / a;
      const double cruise =
          c.ds - (c.peak * c.peak - x) / (2 * a) - (c.peak * c.peak - x_end) / (2 * a);
      c.t_cruise = c.peak > 0.0 ? std::max(0.0, cruise) / c.peak : 0.0;
      x = x_end;
    } else {
      double u = std::min(r.hi(x), (x_max[k + 1] - x) / (2.0 * c.ds));
      u = std::max(u, r.lo(x));  // below lo only by rounding
      const double x_end = std::min(std::max(0.0, x + 2.0 * c.ds * u), x_max[k + 1]);
      u = (x_end - x) / (2.0 * c.ds);
      c.v1 = std::sqrt(x_end);
      const double duration = 2.0 * c.ds / std::max(c.v0 + c.v1, 1e-300);
      if (u >= 0.0) {
        c.accel = u;
        c.decel = 0.0;
        c.peak = c.v1;
        c.t_accel = duration;
      } else {
        c.accel = 0.0;
        c.decel = -u;
        c.peak = c.v0;
        c.t_decel = duration;
      }
      x = x_end;
    }
    t += c.t_accel + c.t_cruise + c.t_decel;
    cells_.push_back(c);
  }
  duration_ = t;
}

TimeOptimalTrajectory::TimeOptimalTrajectory(const Waypoints& waypoints,
                                             const Eigen::VectorXd& max_velocity,
                                             const Eigen::VectorXd& max_acceleration,
                                             const TimeOptimalOptions& options)
    : path_(options.corner_deviations.empty() ? BlendedPath(waypoints, options.max_deviation)
                                              : BlendedPath(waypoints, options.corner_deviations)),
      max_velocity_(max_velocity),
      max_acceleration_(max_acceleration) {
  const Eigen::Index m = path_.joints();
  if (max_velocity.size() != m || max_acceleration.size() != m) {
    throw InvalidArgument("limits have " + std::to_string(max_velocity.size()) + " and " +
                          std::to_string(max_acceleration.size()) + " entries for a path of " +
                          std::to_string(m) + " joints");
  }
  if (!(max_velocity.minCoeff() >= kMinLimit) || !(max_acceleration.minCoeff() >= kMinLimit) ||
      !(max_velocity.maxCoeff() <= kMaxLimit) || !(max_acceleration.maxCoeff() <= kMaxLimit)) {
    throw InvalidArgument("velocity and acceleration limits must lie in [1e-6, 1e6]");
  }
  if (!(options.path_step > 0.0)) throw InvalidArgument("path_step must be positive");
  if (m > 16) throw InvalidArgument("at most 16 joints");

  const PhaseGrid grid = buildGrid(options);
  forwardPass(grid, backwardPass(grid));
  // No joint is faster than its limit, so the path's length takes at least L / |vmax|.
  if (!std::isfinite(duration_) ||
      !(duration_ >= path_.length() / max_velocity_.norm() * (1.0 - 1e-9))) {
    throw std::logic_error("time parameterisation gave " + std::to_string(duration_) +
                           " s for a path of " + std::to_string(path_.length()) + " rad");
  }
  checkLimits();
}

void TimeOptimalTrajectory::checkLimits() const {
  // A second route to the limits: the joint velocities and accelerations at both ends of every
  // cell, from the path's derivatives and the cell's own profile (not from the constraint rows
  // the passes used). Within a blend cell they hold to O(cell^2), checked by the tests.
  const Eigen::Index m = path_.joints();
  Eigen::VectorXd d1(m), d2(m);
  constexpr double kRelative = 1e-6;
  auto check = [&](const Cell& c, double u, double sdot, double sddot, const char* where,
                   std::size_t k) {
    path_.derivativesInPiece(c.piece, c.u0 + u, d1, d2);
    for (Eigen::Index j = 0; j < m; ++j) {
      const double v = std::abs(d1[j] * sdot);
      const double a = std::abs(d1[j] * sddot + d2[j] * sdot * sdot);
      if (!(v <= max_velocity_[j] * (1.0 + kRelative)) ||
          !(a <= max_acceleration_[j] * (1.0 + kRelative))) {
        throw std::logic_error("time parameterisation breaks joint " + std::to_string(j + 1) +
                               "'s limits at the " + where + " of cell " + std::to_string(k + 1) +
                               " (velocity " + std::to_string(v) + ", acceleration " +
                               std::to_string(a) + ")");
      }
    }
  };
  for (std::size_t k = 0; k < cells_.size(); ++k) {
    const Cell& c = cells_[k];
    const double first = c.t_accel > 0.0 ? c.accel : (c.t_cruise > 0.0 ? 0.0 : -c.decel);
    const double last = c.t_decel > 0.0 ? -c.decel : (c.t_cruise > 0.0 ? 0.0 : c.accel);
    check(c, 0.0, c.v0, first, "start", k);
    check(c, c.ds, c.v1, last, "end", k);
    if (c.t_cruise > 0.0) check(c, 0.5 * c.ds, c.peak, 0.0, "cruise", k);
  }
}

double TimeOptimalTrajectory::speedCap(double s) const {
  Eigen::VectorXd d1(path_.joints()), d2(path_.joints());
  path_.derivatives(s, d1, d2);
  return capFrom(d1, d2, path_.isCircular(s));
}

double TimeOptimalTrajectory::capFrom(const Eigen::VectorXd& d1, const Eigen::VectorXd& d2,
                                      bool circular) const {
  double cap = kInf;
  for (Eigen::Index j = 0; j < d1.size(); ++j) {
    if (std::abs(d1[j]) > kTangentEps) cap = std::min(cap, max_velocity_[j] / std::abs(d1[j]));
  }
  if (!circular) return cap;
  // Acceleration limit curve: the largest sdot at which some sddot satisfies every joint's
  // bound -a_j <= q'_j sddot + q''_j sdot^2 <= a_j (pairs of joints whose intervals for
  // sddot stop overlapping, and joints that do not move along the path). The squared cap is
  // kept, one sqrt at the end.
  double cap2 = cap * cap;
  double room[16], ratio[16];
  int moving = 0;
  for (Eigen::Index i = 0; i < d1.size() && moving < 16; ++i) {
    if (std::abs(d1[i]) <= kTangentEps) {
      if (std::abs(d2[i]) > 0.0) cap2 = std::min(cap2, max_acceleration_[i] / std::abs(d2[i]));
      continue;
    }
    const double inverse = 1.0 / d1[i];
    room[moving] = max_acceleration_[i] * std::abs(inverse);
    ratio[moving] = d2[i] * inverse;
    ++moving;
  }
  for (int i = 0; i < moving; ++i) {
    for (int j = i + 1; j < moving; ++j) {
      const double gap = std::abs(ratio[i] - ratio[j]);
      if (gap > 0.0) cap2 = std::min(cap2, (room[i] + room[j]) / gap);
    }
  }
  return std::sqrt(cap2);
}

TrajectorySample TimeOptimalTrajectory::sample(double t) const {
  t = std::clamp(t, 0.0, duration_);
  auto it = std::upper_bound(cells_.begin(), cells_.end(), t,
                             [](double value, const Cell& c) { return value < c.t0; });
  if (it != cells_.begin()) --it;
  const Cell& c = *it;
  double tau = t - c.t0;
  double ds = 0.0, sdot = 0.0, sddot = 0.0;  // ds: distance into the cell
  if (tau <= c.t_accel) {
    sdot = c.v0 + c.accel * tau;
    ds += c.v0 * tau + 0.5 * c.accel * tau * tau;
    sddot = c.accel;
  } else {
    ds += 0.5 * (c.v0 + c.peak) * c.t_accel;
    tau -= c.t_accel;
    if (tau <= c.t_cruise) {
      sdot = c.peak;
      ds += c.peak * tau;
    } else {
      ds += c.peak * c.t_cruise;
      tau = std::min(tau - c.t_cruise, c.t_decel);
      sdot = std::max(0.0, c.peak - c.decel * tau);
      ds += c.peak * tau - 0.5 * c.decel * tau * tau;
      sddot = -c.decel;
    }
  }
  // In the cell's own piece: a global arc length at a piece's end may round into the next.
  const double u = c.u0 + std::clamp(ds, 0.0, c.ds);
  TrajectorySample out;
  out.t = t;
  out.q = path_.positionInPiece(c.piece, u);
  Eigen::VectorXd d1(path_.joints()), d2(path_.joints());
  path_.derivativesInPiece(c.piece, u, d1, d2);
  out.qd = d1 * sdot;
  out.qdd = d1 * sddot + d2 * (sdot * sdot);
  return out;
}

std::vector<TrajectorySample> TimeOptimalTrajectory::sampleAtRate(double rate_hz) const {
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz)) {
    throw InvalidArgument("sample rate must be positive");
  }
  const double count = std::floor(duration_ * rate_hz) + 2.0;
  if (!(count <= static_cast<double>(kMaxSamples))) {
    throw InvalidArgument("sampling " + std::to_string(duration_) + " s at " +
                          std::to_string(rate_hz) + " Hz gives more than " +
                          std::to_string(kMaxSamples) + " samples");
  }
  std::vector<TrajectorySample> out;
  out.reserve(static_cast<std::size_t>(count));
  const double dt = 1.0 / rate_hz;
  for (long k = 0;; ++k) {
    const double t = static_cast<double>(k) * dt;
    if (t >= duration_ - 1e-12) break;
    out.push_back(sample(t));
  }
  out.push_back(sample(duration_));
  return out;
}

}  // namespace multigoal::trajectory
