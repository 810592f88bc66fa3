#pragma once
// Nearest neighbours among the vertices of a tree of joint configurations: exact, by Euclidean
// joint-space distance, in nanoflann's k-d tree that grows by merging (sub-trees of 2^i points,
// rebuilt as they fill; Debian's libnanoflann-dev), the configurations kept flat beside it.
//
// Deterministic: no random pivots (OMPL's GNAT draws them from its global generator); equally
// near items come in the order the search meets them, the same for the same insertions.
// nanoflann 1.4's init() copies a tree whose bounding box is not set yet, which GCC 12 reports
// as maybe uninitialised from the inlined header; the box is set before any use.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <nanoflann.hpp>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

#include <cstddef>
#include <memory>
#include <vector>

#include "multigoal/kinematics/ur_model.h"

namespace multigoal::sampling {

template <typename Item>
class JointNearest {
 public:
  static constexpr int kDim = kinematics::kNumJoints;

  JointNearest() : index_(std::make_unique<Index>(kDim, points_, Params(kLeaf))) {}
  JointNearest(const JointNearest&) = delete;
  JointNearest& operator=(const JointNearest&) = delete;

  void add(Item item, const kinematics::Configuration& q) {
    for (int j = 0; j < kDim; ++j) points_.coordinates.push_back(q[j]);
    items_.push_back(item);
    const std::size_t i = items_.size() - 1;
    index_->addPoints(i, i);
  }
  std::size_t size() const { return items_.size(); }

  /// \brief The nearest item; nullptr when there is none.
  Item nearest(const kinematics::Configuration& q) const {
    std::vector<Item> one;
    nearestK(q, 1, one);
    return one.empty() ? nullptr : one.front();
  }

  /// \brief The k nearest items (fewer when there are fewer), nearest first.
  void nearestK(const kinematics::Configuration& q, std::size_t k, std::vector<Item>& out) const {
    out.clear();
    if (k == 0 || items_.empty()) return;
    indices_.resize(k);
    squared_.resize(k);
    nanoflann::KNNResultSet<double, std::size_t> result(k);
    result.init(indices_.data(), squared_.data());
    index_->findNeighbors(result, q.data(), kSearch);
    for (std::size_t i = 0; i < result.size(); ++i) out.push_back(items_[indices_[i]]);
  }

 private:
  // nanoflann's dataset interface over the flat coordinates.
  struct Points {
    std::vector<double> coordinates;  // kDim per item
    std::size_t kdtree_get_point_count() const { return coordinates.size() / kDim; }
    double kdtree_get_pt(std::size_t i, std::size_t d) const { return coordinates[i * kDim + d]; }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  using Metric = nanoflann::L2_Simple_Adaptor<double, Points, double, std::size_t>;
  using Index = nanoflann::KDTreeSingleIndexDynamicAdaptor<Metric, Points, kDim, std::size_t>;
  using Params = nanoflann::KDTreeSingleIndexAdaptorParams;
  static constexpr std::size_t kLeaf = 16;
  // Exact (eps 0), nearest first; nanoflann 1.5 renamed SearchParams.
#if NANOFLANN_VERSION >= 0x150
  inline static const nanoflann::SearchParameters kSearch = nanoflann::SearchParameters(0.0f, true);
#else
  inline static const nanoflann::SearchParams kSearch = nanoflann::SearchParams(32, 0.0f, true);
#endif

  Points points_;
  std::vector<Item> items_;
  std::unique_ptr<Index> index_;
  mutable std::vector<std::size_t> indices_;
  mutable std::vector<double> squared_;
};

}  // namespace multigoal::sampling
