// The sphere checker's SIMD kernel: one configuration per vector lane. Compiled once per
// instruction set by Highway's foreach_target and dispatched at run time.

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "sphere_kernel.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
// Highway's headers must follow foreach_target.h.
#include <hwy/contrib/math/math-inl.h>
#include <hwy/highway.h>

#include <algorithm>
#include <vector>

#include "sphere_model.h"

HWY_BEFORE_NAMESPACE();
namespace multigoal::collision::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using D = hn::ScalableTag<float>;
using V = hn::Vec<D>;
using M = hn::Mask<D>;

// Scratch layout, in vectors of L floats: 7 frames of 12 (x, y, z axes and origin, 3 each),
// then a centre (3 vectors) per body, per cluster and per ball.
struct Scratch {
  std::uint8_t* placed;  // per cluster: 1 centre placed, 2 balls placed too
  float* frames;
  float* bodies;
  float* clusters;
  float* balls;
  float* segment;  // a capsule's end points, 6 vectors
  std::size_t lanes;
};

HWY_INLINE void storeFrame(D d, float* f, const V* x, const V* y, const V* z, const V* p) {
  const std::size_t L = hn::Lanes(d);
  for (std::size_t k = 0; k < 3; ++k) {
    hn::Store(x[k], d, f + (0 + k) * L);
    hn::Store(y[k], d, f + (3 + k) * L);
    hn::Store(z[k], d, f + (6 + k) * L);
    hn::Store(p[k], d, f + (9 + k) * L);
  }
}

// Frames 0..6 of the DH chain for the batch's configurations.
HWY_INLINE void forwardKinematics(D d, const SphereModel& m, const V* q, const Scratch& s) {
  V x[3] = {hn::Set(d, 1.0f), hn::Zero(d), hn::Zero(d)};
  V y[3] = {hn::Zero(d), hn::Set(d, 1.0f), hn::Zero(d)};
  V z[3] = {hn::Zero(d), hn::Zero(d), hn::Set(d, 1.0f)};
  V p[3] = {hn::Zero(d), hn::Zero(d), hn::Zero(d)};
  storeFrame(d, s.frames, x, y, z, p);
  for (int j = 0; j < 6; ++j) {
    const V c = hn::Cos(d, q[j]);
    const V sn = hn::Sin(d, q[j]);
    const V dj = hn::Set(d, m.d[j]);
    const V aj = hn::Set(d, m.a[j]);
    V nx[3], ny[3];
    for (int k = 0; k < 3; ++k) {
      nx[k] = hn::MulAdd(c, x[k], hn::Mul(sn, y[k]));
      ny[k] = hn::NegMulAdd(sn, x[k], hn::Mul(c, y[k]));
      p[k] = hn::MulAdd(aj, nx[k], hn::MulAdd(dj, z[k], p[k]));
    }
    for (int k = 0; k < 3; ++k) {
      x[k] = nx[k];
      if (m.alpha_sign[j] > 0) {  // Rx(pi/2): y' = z, z' = -y
        y[k] = z[k];
        z[k] = hn::Neg(ny[k]);
      } else if (m.alpha_sign[j] < 0) {  // Rx(-pi/2): y' = -z, z' = y
        y[k] = hn::Neg(z[k]);
        z[k] = ny[k];
      } else {
        y[k] = ny[k];
      }
    }
    storeFrame(d, s.frames + static_cast<std::size_t>(j + 1) * 12 * hn::Lanes(d), x, y, z, p);
  }
}

// A point given in link frame `link`, in the world, stored as 3 vectors at `out`.
HWY_INLINE void place(D d, const Scratch& s, int link, const float* c, float* out) {
  const std::size_t L = hn::Lanes(d);
  const float* f = s.frames + static_cast<std::size_t>(link) * 12 * L;
  const V cx = hn::Set(d, c[0]), cy = hn::Set(d, c[1]), cz = hn::Set(d, c[2]);
  for (std::size_t k = 0; k < 3; ++k) {
    V w = hn::Load(d, f + (9 + k) * L);
    w = hn::MulAdd(hn::Load(d, f + (0 + k) * L), cx, w);
    w = hn::MulAdd(hn::Load(d, f + (3 + k) * L), cy, w);
    w = hn::MulAdd(hn::Load(d, f + (6 + k) * L), cz, w);
    hn::Store(w, d, out + k * L);
  }
}

// Lanes where the ball (centre at `c`, 3 vectors, radius r) meets scene object o.
HWY_INLINE M ballMeetsObject(D d, const SphereModel& m, std::size_t o, const float* c, V r) {
  const std::size_t L = hn::Lanes(d);
  const float* oc = &m.object_centre[3 * o];
  const V px = hn::Sub(hn::Load(d, c), hn::Set(d, oc[0]));
  const V py = hn::Sub(hn::Load(d, c + L), hn::Set(d, oc[1]));
  const V pz = hn::Sub(hn::Load(d, c + 2 * L), hn::Set(d, oc[2]));
  const float* ax = &m.object_axes[9 * o];
  const float* half = &m.object_half[3 * o];
  const V zero = hn::Zero(d);
  auto along = [&](int k) {  // coordinate along the object's axis k
    return hn::MulAdd(
        px, hn::Set(d, ax[3 * k]),
        hn::MulAdd(py, hn::Set(d, ax[3 * k + 1]), hn::Mul(pz, hn::Set(d, ax[3 * k + 2]))));
  };
  switch (m.object_type[o]) {
    case kBoxObject: {
      V sq = zero;
      for (int k = 0; k < 3; ++k) {
        const V e = hn::Max(hn::Sub(hn::Abs(along(k)), hn::Set(d, half[k])), zero);
        sq = hn::MulAdd(e, e, sq);
      }
      return hn::Lt(sq, hn::Mul(r, r));
    }
    case kSphereObject: {
      const V reach = hn::Add(r, hn::Set(d, m.object_radius[o]));
      const V sq = hn::MulAdd(px, px, hn::MulAdd(py, py, hn::Mul(pz, pz)));
      return hn::Lt(sq, hn::Mul(reach, reach));
    }
    case kCapsuleObject: {
      const V h = hn::Set(d, half[2]);
      const V t = hn::Clamp(along(2), hn::Neg(h), h);
      const V ex = hn::NegMulAdd(t, hn::Set(d, ax[6]), px);
      const V ey = hn::NegMulAdd(t, hn::Set(d, ax[7]), py);
      const V ez = hn::NegMulAdd(t, hn::Set(d, ax[8]), pz);
      const V reach = hn::Add(r, hn::Set(d, m.object_radius[o]));
      const V sq = hn::MulAdd(ex, ex, hn::MulAdd(ey, ey, hn::Mul(ez, ez)));
      return hn::Lt(sq, hn::Mul(reach, reach));
    }
    default: {  // cylinder (and a cone's bounding cylinder)
      const V t = along(2);
      const V all = hn::MulAdd(px, px, hn::MulAdd(py, py, hn::Mul(pz, pz)));
      const V radial_sq = hn::Max(hn::NegMulAdd(t, t, all), zero);
      const V dz = hn::Max(hn::Sub(hn::Abs(t), hn::Set(d, half[2])), zero);
      const V dr = hn::Max(hn::Sub(hn::Sqrt(radial_sq), hn::Set(d, m.object_radius[o])), zero);
      const V sq = hn::MulAdd(dr, dr, hn::Mul(dz, dz));
      return hn::Lt(sq, hn::Mul(r, r));
    }
  }
}

// Lanes where the ball (centre c, radius r) meets the capsule with end points at seg (2 x 3
// vectors), radius R, 1 / length^2 = inv: distance from the centre to the segment.
HWY_INLINE M ballMeetsSegment(D d, const float* c, V r, const float* seg, V R, V inv) {
  const std::size_t L = hn::Lanes(d);
  V w[3], u[3];
  V dot = hn::Zero(d);
  for (std::size_t k = 0; k < 3; ++k) {
    const V p0 = hn::Load(d, seg + k * L);
    u[k] = hn::Sub(hn::Load(d, seg + (3 + k) * L), p0);
    w[k] = hn::Sub(hn::Load(d, c + k * L), p0);
    dot = hn::MulAdd(w[k], u[k], dot);
  }
  const V t = hn::Clamp(hn::Mul(dot, inv), hn::Zero(d), hn::Set(d, 1.0f));
  V sq = hn::Zero(d);
  for (std::size_t k = 0; k < 3; ++k) {
    const V e = hn::NegMulAdd(t, u[k], w[k]);
    sq = hn::MulAdd(e, e, sq);
  }
  const V reach = hn::Add(r, R);
  return hn::Lt(sq, hn::Mul(reach, reach));
}

HWY_INLINE M ballsMeet(D d, const float* a, V ra, const float* b, V rb) {
  const std::size_t L = hn::Lanes(d);
  const V dx = hn::Sub(hn::Load(d, a), hn::Load(d, b));
  const V dy = hn::Sub(hn::Load(d, a + L), hn::Load(d, b + L));
  const V dz = hn::Sub(hn::Load(d, a + 2 * L), hn::Load(d, b + 2 * L));
  const V reach = hn::Add(ra, rb);
  return hn::Lt(hn::MulAdd(dx, dx, hn::MulAdd(dy, dy, hn::Mul(dz, dz))), hn::Mul(reach, reach));
}

// What one batch found: lanes where some ball meets something (`hit`), and lanes where a
// ball inside the padded body does (`sure`, a subset).
struct Found {
  M hit;
  M sure;
};

// One batch of configurations.
HWY_INLINE Found checkBatch(D d, const SphereModel& m, const V* q, const Scratch& s) {
  const std::size_t L = hn::Lanes(d);
  forwardKinematics(d, m, q, s);
  const std::size_t bodies = m.bodies();
  for (std::size_t b = 0; b < bodies; ++b) {
    place(d, s, m.body_link[b], &m.body_centre[3 * b], s.bodies + 3 * b * L);
  }
  std::fill(s.placed, s.placed + m.clusters(), std::uint8_t{0});
  // Cluster centres of a body, and a cluster's balls, placed when first needed.
  auto placeClusters = [&](std::size_t b) {
    const int first = m.body_first_cluster[b];
    if (m.body_clusters[b] == 0 || s.placed[first] != 0) return;
    for (int c = first; c < first + m.body_clusters[b]; ++c) {
      const auto uc = static_cast<std::size_t>(c);
      place(d, s, m.body_link[b], &m.cluster_centre[3 * uc], s.clusters + 3 * uc * L);
      s.placed[uc] = 1;
    }
  };
  auto placeBalls = [&](std::size_t b, std::size_t c) {
    if (s.placed[c] == 2) return;
    s.placed[c] = 2;
    const int fb = m.cluster_first_ball[c];
    for (int k = fb; k < fb + m.cluster_balls[c]; ++k) {
      const auto uk = static_cast<std::size_t>(k);
      place(d, s, m.body_link[b], &m.ball_centre[3 * uk], s.balls + 3 * uk * L);
    }
  };
  Found f{hn::FirstN(d, 0), hn::FirstN(d, 0)};
  // A ball's test: `outer` where the ball meets it; then, where it does, the inner ball's.
  auto record = [&](M outer, float inner_radius, auto&& test_inner) {
    if (hn::AllFalse(d, outer)) return;
    f.hit = hn::Or(f.hit, outer);
    if (inner_radius > 0.0f) f.sure = hn::Or(f.sure, hn::And(outer, test_inner(inner_radius)));
  };
  auto balls = [&](std::size_t c) {
    return std::make_pair(m.cluster_first_ball[c], m.cluster_first_ball[c] + m.cluster_balls[c]);
  };

  // The scene: objects whose boxes meet the box of a body's bounding ball over the lanes.
  const std::size_t objects = m.objects();
  for (std::size_t b = 0; b < bodies; ++b) {
    if (m.body_link[b] == 0) continue;  // static: tested as an object
    const float* c = s.bodies + 3 * b * L;
    const float r = m.body_radius[b];
    float lo[3], hi[3];
    for (std::size_t k = 0; k < 3; ++k) {
      const V v = hn::Load(d, c + k * L);
      lo[k] = hn::GetLane(hn::MinOfLanes(d, v)) - r;
      hi[k] = hn::GetLane(hn::MaxOfLanes(d, v)) + r;
    }
    const V rb = hn::Set(d, r);
    for (std::size_t o = 0; o < objects; ++o) {
      if (m.allowed[b * objects + o]) continue;
      const float* omin = &m.object_min[3 * o];
      const float* omax = &m.object_max[3 * o];
      if (omin[0] > hi[0] || omax[0] < lo[0] || omin[1] > hi[1] || omax[1] < lo[1] ||
          omin[2] > hi[2] || omax[2] < lo[2]) {
        continue;
      }
      const M near = hn::AndNot(f.sure, ballMeetsObject(d, m, o, c, rb));
      if (hn::AllFalse(d, near)) continue;
      placeClusters(b);
      for (int ci = m.body_first_cluster[b]; ci < m.body_first_cluster[b] + m.body_clusters[b];
           ++ci) {
        const auto uc = static_cast<std::size_t>(ci);
        const M cn = hn::And(near, ballMeetsObject(d, m, o, s.clusters + 3 * uc * L,
                                                   hn::Set(d, m.cluster_radius[uc])));
        if (hn::AllFalse(d, cn)) continue;
        placeBalls(b, uc);
        const auto [first, last] = balls(uc);
        for (int i = first; i < last; ++i) {
          const auto ui = static_cast<std::size_t>(i);
          const float* bc = s.balls + 3 * ui * L;
          record(hn::And(cn, ballMeetsObject(d, m, o, bc, hn::Set(d, m.ball_radius[ui]))),
                 m.ball_inner_radius[ui],
                 [&](float radius) { return ballMeetsObject(d, m, o, bc, hn::Set(d, radius)); });
        }
      }
      if (hn::AllTrue(d, f.sure)) return f;
    }
  }
  // Self-collision: body balls, then clusters, then balls (or a capsule's exact shape).
  for (std::size_t p = 0; p < m.pair_a.size(); ++p) {
    const auto a = static_cast<std::size_t>(m.pair_a[p]);
    const auto b = static_cast<std::size_t>(m.pair_b[p]);
    const M near =
        hn::AndNot(f.sure, ballsMeet(d, s.bodies + 3 * a * L, hn::Set(d, m.body_radius[a]),
                                     s.bodies + 3 * b * L, hn::Set(d, m.body_radius[b])));
    if (hn::AllFalse(d, near)) continue;
    placeClusters(a);
    const int capsule = m.body_capsule[b];
    if (capsule >= 0) {
      // a's balls against b's exact capsule.
      const auto uc = static_cast<std::size_t>(capsule);
      place(d, s, m.body_link[b], &m.capsule_from[3 * uc], s.segment);
      place(d, s, m.body_link[b], &m.capsule_to[3 * uc], s.segment + 3 * L);
      const V R = hn::Set(d, m.capsule_radius[uc]);
      const V R_inner = hn::Set(d, m.capsule_inner_radius[uc]);
      const V inv = hn::Set(d, m.capsule_inverse_length_sq[uc]);
      for (int ca = m.body_first_cluster[a]; ca < m.body_first_cluster[a] + m.body_clusters[a];
           ++ca) {
        const auto uca = static_cast<std::size_t>(ca);
        const M cn =
            hn::And(near, ballMeetsSegment(d, s.clusters + 3 * uca * L,
                                           hn::Set(d, m.cluster_radius[uca]), s.segment, R, inv));
        if (hn::AllFalse(d, cn)) continue;
        placeBalls(a, uca);
        const auto [first, last] = balls(uca);
        for (int i = first; i < last; ++i) {
          const auto ui = static_cast<std::size_t>(i);
          const float* c = s.balls + 3 * ui * L;
          record(
              hn::And(cn, ballMeetsSegment(d, c, hn::Set(d, m.ball_radius[ui]), s.segment, R, inv)),
              m.ball_inner_radius[ui], [&](float r) {
                return ballMeetsSegment(d, c, hn::Set(d, r), s.segment, R_inner, inv);
              });
        }
      }
    } else {
      placeClusters(b);
      for (int ca = m.body_first_cluster[a]; ca < m.body_first_cluster[a] + m.body_clusters[a];
           ++ca) {
        const auto uca = static_cast<std::size_t>(ca);
        const V rca = hn::Set(d, m.cluster_radius[uca]);
        for (int cb = m.body_first_cluster[b]; cb < m.body_first_cluster[b] + m.body_clusters[b];
             ++cb) {
          const auto ucb = static_cast<std::size_t>(cb);
          const M cn =
              hn::And(near, ballsMeet(d, s.clusters + 3 * uca * L, rca, s.clusters + 3 * ucb * L,
                                      hn::Set(d, m.cluster_radius[ucb])));
          if (hn::AllFalse(d, cn)) continue;
          placeBalls(a, uca);
          placeBalls(b, ucb);
          const auto [fa, la] = balls(uca);
          const auto [fb, lb] = balls(ucb);
          for (int i = fa; i < la; ++i) {
            const auto ui = static_cast<std::size_t>(i);
            const float* ci = s.balls + 3 * ui * L;
            const V ri = hn::Set(d, m.ball_radius[ui]);
            for (int j = fb; j < lb; ++j) {
              const auto uj = static_cast<std::size_t>(j);
              const float* cj = s.balls + 3 * uj * L;
              const float inner_j = m.ball_inner_radius[uj];
              record(hn::And(cn, ballsMeet(d, ci, ri, cj, hn::Set(d, m.ball_radius[uj]))),
                     inner_j > 0.0f ? m.ball_inner_radius[ui] : 0.0f, [&](float r) {
                       return ballsMeet(d, ci, hn::Set(d, r), cj, hn::Set(d, inner_j));
                     });
            }
          }
        }
      }
    }
    if (hn::AllTrue(d, f.sure)) return f;
  }

  return f;
}

std::int64_t CheckConfigurations(const SphereModel& m, const float* q, std::size_t n,
                                 std::size_t stride, bool stop_at_contact, unsigned char* verdicts,
                                 float* scratch) {
  const D d;
  const std::size_t L = hn::Lanes(d);
  Scratch s;
  s.lanes = L;
  s.frames = scratch;
  s.bodies = s.frames + 7 * 12 * L;
  s.clusters = s.bodies + 3 * m.bodies() * L;
  s.balls = s.clusters + 3 * m.clusters() * L;
  s.segment = s.balls + 3 * m.balls() * L;
  static thread_local std::vector<std::uint8_t> placed;
  placed.resize(m.clusters());
  s.placed = placed.data();
  for (std::size_t i = 0; i < n; i += L) {
    V qv[6];
    for (std::size_t j = 0; j < 6; ++j) qv[j] = hn::LoadU(d, q + j * stride + i);
    const Found f = checkBatch(d, m, qv, s);
    alignas(64) std::uint8_t hit[64] = {}, sure[64] = {};
    hn::StoreMaskBits(d, f.hit, hit);
    hn::StoreMaskBits(d, f.sure, sure);
    std::int64_t first_contact = -1;
    for (std::size_t k = 0; k < L && i + k < n; ++k) {
      const bool h = (hit[k / 8] >> (k % 8)) & 1, c = (sure[k / 8] >> (k % 8)) & 1;
      verdicts[i + k] = c ? kContactVerdict : (h ? kUncertainVerdict : kFreeVerdict);
      if (c && first_contact < 0) first_contact = static_cast<std::int64_t>(i + k);
    }
    if (stop_at_contact && first_contact >= 0) return first_contact;
  }
  return -1;
}

void PlaceBalls(const SphereModel& m, const float* q, float* centres, float* scratch) {
  const D d;
  const std::size_t L = hn::Lanes(d);
  Scratch s;
  s.frames = scratch;
  V qv[6];
  for (std::size_t j = 0; j < 6; ++j) qv[j] = hn::Set(d, q[j]);
  forwardKinematics(d, m, qv, s);
  float* out = s.frames + 7 * 12 * L;  // 3 vectors
  for (std::size_t b = 0; b < m.bodies(); ++b) {
    for (int c = m.body_first_cluster[b]; c < m.body_first_cluster[b] + m.body_clusters[b]; ++c) {
      const auto uc = static_cast<std::size_t>(c);
      for (int k = m.cluster_first_ball[uc]; k < m.cluster_first_ball[uc] + m.cluster_balls[uc];
           ++k) {
        const auto uk = static_cast<std::size_t>(k);
        place(d, s, m.body_link[b], &m.ball_centre[3 * uk], out);
        for (std::size_t a = 0; a < 3; ++a) centres[3 * uk + a] = out[a * L];
      }
    }
  }
}

std::size_t KernelLanes() { return hn::Lanes(D()); }

const char* KernelTarget() { return hwy::TargetName(HWY_TARGET); }

}  // namespace HWY_NAMESPACE
}  // namespace multigoal::collision::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace multigoal::collision::detail {

HWY_EXPORT(CheckConfigurations);
HWY_EXPORT(KernelLanes);
HWY_EXPORT(PlaceBalls);

void placeBalls(const SphereModel& model, const float* q, float* centres, float* scratch) {
  HWY_DYNAMIC_DISPATCH(PlaceBalls)(model, q, centres, scratch);
}
HWY_EXPORT(KernelTarget);

std::int64_t checkConfigurations(const SphereModel& model, const float* q, std::size_t n,
                                 std::size_t stride, bool stop_at_contact, unsigned char* verdicts,
                                 float* scratch) {
  return HWY_DYNAMIC_DISPATCH(CheckConfigurations)(model, q, n, stride, stop_at_contact, verdicts,
                                                   scratch);
}

std::size_t kernelLanes() { return HWY_DYNAMIC_DISPATCH(KernelLanes)(); }

const char* kernelTarget() { return HWY_DYNAMIC_DISPATCH(KernelTarget)(); }

}  // namespace multigoal::collision::detail
#endif
