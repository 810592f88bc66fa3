#include "multigoal/sampling/rrt_connect_star.h"
#include "multigoal/core/stopwatch.h"

#include <unordered_map>

#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathGeometric.h>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "joint_nearest.h"
#include "multigoal/sampling/ompl_adapters.h"

namespace multigoal::sampling {
namespace ob = ompl::base;
using kinematics::Configuration;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// Vertices closer than this are one configuration (pathOf joins the trees at such a pair).
constexpr double kSameConfiguration = 1e-12;
}  // namespace

struct RRTConnectStar::Motion {
  Configuration q;
  Motion* parent = nullptr;
  double cost = 0.0;  // path length to the tree's root
  std::vector<Motion*> children;
  int root = -1;  // goal tree: which goal this vertex descends from
};

struct RRTConnectStar::Tree {
  bool is_start = true;
  std::vector<std::unique_ptr<Motion>> motions;
  JointNearest<Motion*> nn;
  Motion* add(std::unique_ptr<Motion> m) {
    Motion* raw = m.get();
    motions.push_back(std::move(m));
    nn.add(raw, raw->q);
    return raw;
  }
};

RRTConnectStar::RRTConnectStar(const ob::SpaceInformationPtr& si, Options options)
    : ob::Planner(si, options.shortcut ? "RRTConnect*+S" : "RRTConnect*"),
      options_(options),
      rng_(options.seed),
      best_cost_(kInf) {
  specs_.approximateSolutions = false;
  specs_.optimizingPaths = true;
  specs_.recognizedGoal = ob::GOAL_STATES;
  specs_.directed = false;
  // Its settings as OMPL parameters: ompl::tools::Benchmark logs them, and the factory sets the
  // range by name as for OMPL's planners.
  params_.declareParam<double>(
      "range", [this](double v) { options_.range = v; }, [this] { return options_.range; });
  params_.declareParam<bool>(
      "shortcut", [this](bool v) { options_.shortcut = v; }, [this] { return options_.shortcut; });
  params_.declareParam<double>(
      "improvement_threshold", [this](double v) { options_.improvement_threshold = v; },
      [this] { return options_.improvement_threshold; });
  params_.declareParam<int>(
      "shortcut_iterations", [this](int v) { options_.shortcut_iterations = v; },
      [this] { return options_.shortcut_iterations; });
  params_.declareParam<bool>(
      "informed", [this](bool v) { options_.informed = v; }, [this] { return options_.informed; });
  params_.declareParam<bool>(
      "allocate_goals", [this](bool v) { options_.allocate_goals = v; },
      [this] { return options_.allocate_goals; });
  params_.declareParam<bool>(
      "shortcut_each_goal", [this](bool v) { options_.shortcut_each_goal = v; },
      [this] { return options_.shortcut_each_goal; });
  params_.declareParam<unsigned long>(
      "seed",
      [this](unsigned long v) {
        options_.seed = v;
        rng_ = Random(v);
      },
      [this] { return static_cast<unsigned long>(options_.seed); });
  params_.declareParam<unsigned long>(
      "max_iterations", [this](unsigned long v) { options_.max_iterations = v; },
      [this] { return static_cast<unsigned long>(options_.max_iterations); });
  addPlannerProgressProperty("best cost REAL", [this] { return std::to_string(bestCost()); });
  addPlannerProgressProperty("goal rank INTEGER", [this] {
    return std::to_string(best_connection_ < 0 ? 0 : rankOf(bestGoal()));
  });
  addPlannerProgressProperty("iterations INTEGER", [this] { return std::to_string(iterations_); });
  addPlannerProgressProperty("time to first solution REAL",
                             [this] { return std::to_string(first_solution_time_); });
}

RRTConnectStar::~RRTConnectStar() { freeExported(); }

void RRTConnectStar::freeExported() {
  for (const auto& [motion, state] : exported_) si_->freeState(state);
  exported_.clear();
}

void RRTConnectStar::setup() {
  ob::Planner::setup();
  range_ = options_.range;
  const auto* space = si_->getStateSpace()->as<ob::RealVectorStateSpace>();
  const auto& bounds = space->getBounds();
  for (int i = 0; i < kinematics::kNumJoints; ++i) {
    lower_[i] = bounds.low[static_cast<std::size_t>(i)];
    upper_[i] = bounds.high[static_cast<std::size_t>(i)];
  }
}

void RRTConnectStar::clear() {
  ob::Planner::clear();
  freeExported();
  start_tree_.reset();
  goal_tree_.reset();
  connections_.clear();
  best_connection_ = -1;
  best_cost_ = kInf;
  goals_.clear();
  goal_index_.clear();
  goal_rank_.clear();
  goal_bound_.clear();
  goal_shortcut_cost_.clear();
  root_nn_.clear();
  focus_ = -1;
  iterations_ = 0;
  first_solution_time_ = -1.0;
  solve_seconds_ = 0.0;
  last_shortcut_cost_ = std::numeric_limits<double>::infinity();
  start_extends_ = true;
  rng_ = Random(options_.seed);
  stats_ = Statistics{};
}

double RRTConnectStar::bestCost() const { return best_cost_; }

int RRTConnectStar::bestGoal() const {
  if (best_connection_ < 0) return -1;
  const Motion* m = connections_[static_cast<std::size_t>(best_connection_)].goal_side;
  return goal_index_[static_cast<std::size_t>(m->root)];
}

RRTConnectStar::Statistics RRTConnectStar::statistics() const {
  Statistics s = stats_;
  s.start_vertices = start_tree_ ? start_tree_->motions.size() : 0;
  s.goal_vertices = goal_tree_ ? goal_tree_->motions.size() : 0;
  s.goal_root_vertices.assign(goals_.size(), 0);
  if (goal_tree_) {
    for (const auto& m : goal_tree_->motions)
      ++s.goal_root_vertices[static_cast<std::size_t>(m->root)];
  }
  return s;
}

int RRTConnectStar::rankOf(int goal_index) const {
  for (std::size_t i = 0; i < goal_index_.size(); ++i) {
    if (goal_index_[i] == goal_index) return goal_rank_[i];
  }
  return 0;
}

bool RRTConnectStar::motionValid(const Configuration& a, const Configuration& b) const {
  ob::State* s1 = si_->allocState();
  ob::State* s2 = si_->allocState();
  fromConfiguration(a, s1);
  fromConfiguration(b, s2);
  ++stats_.motion_checks;
  const bool valid = si_->checkMotion(s1, s2);
  si_->freeState(s1);
  si_->freeState(s2);
  return valid;
}

double RRTConnectStar::heuristic(const Configuration& q) const {
  double to_goal = kInf;
  for (const auto& g : goals_) to_goal = std::min(to_goal, (q - g).norm());
  return (q - start_).norm() + to_goal;
}

namespace {

// A uniform point of the prolate hyperspheroid {x : |x - f1| + |x - f2| <= c}: a uniform point
// of the unit ball, scaled to the semi-axes c/2 and sqrt(c^2 - d^2)/2 and turned onto the focal
// axis by a Householder reflection (a spheroid's orientation about its axis does not matter).
Configuration spheroidPoint(const Configuration& f1, const Configuration& f2, double c,
                            Random& rng) {
  const int n = kinematics::kNumJoints;
  Eigen::Matrix<double, kinematics::kNumJoints, 1> ball;
  for (int i = 0; i < n; ++i) ball[i] = rng.normal();
  ball *= std::pow(rng.uniform(), 1.0 / n) / ball.norm();
  const double d = (f2 - f1).norm();
  const Configuration axis = d > 0.0 ? Configuration((f2 - f1) / d) : Configuration::UnitX();
  Configuration v = Configuration::UnitX() - axis;
  Configuration x;
  x[0] = 0.5 * c * ball[0];
  const double minor = 0.5 * std::sqrt(std::max(0.0, c * c - d * d));
  for (int i = 1; i < n; ++i) x[i] = minor * ball[i];
  if (v.norm() > 1e-12) {
    v.normalize();
    x = x - 2.0 * v * v.dot(x);
  }
  return Configuration(0.5 * (f1 + f2) + x);
}

}  // namespace

bool RRTConnectStar::sampleEllipsoid(std::size_t goal, Configuration& q) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    q = spheroidPoint(start_, goals_[goal], best_cost_, rng_);
    if ((q.array() >= lower_.array()).all() && (q.array() < upper_.array()).all()) return true;
  }
  ++stats_.informed_rejected;
  return false;
}

// The goal to work on: the i-th nearest goal that can still beat the best path (they are a
// prefix of goals_, nearest first) with probability proportional to 1 / (i + 1).
int RRTConnectStar::pickGoal() {
  std::size_t n = 0;
  while (n < goals_.size() && goal_bound_[n] < best_cost_) ++n;
  if (n == 0) return -1;
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) total += 1.0 / static_cast<double>(i + 1);
  double pick = rng_.uniform() * total;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    pick -= 1.0 / static_cast<double>(i + 1);
    if (pick < 0.0) return static_cast<int>(i);
  }
  return static_cast<int>(n - 1);
}

bool RRTConnectStar::sample(Configuration& q) {
  ++stats_.samples;
  auto uniform = [&] {
    for (int i = 0; i < kinematics::kNumJoints; ++i) q[i] = rng_.uniform(lower_[i], upper_[i]);
  };
  if (!options_.informed || !std::isfinite(best_cost_)) {
    uniform();
    return true;
  }
  if (focus_ >= 0) return sampleEllipsoid(static_cast<std::size_t>(focus_), q);
  // Union of the prolate hyperspheroids {x : |x - start| + |x - g| <= c_best}.
  const double c = best_cost_;
  const int n = kinematics::kNumJoints;
  std::vector<double> weight(goals_.size(), 0.0);
  double total = 0.0;
  for (std::size_t g = 0; g < goals_.size(); ++g) {
    const double d = (goals_[g] - start_).norm();
    if (d >= c) continue;
    // Volume up to a constant: semi-axes c/2 and (sqrt(c^2 - d^2)/2)^(n-1).
    weight[g] = 0.5 * c * std::pow(0.5 * std::sqrt(c * c - d * d), n - 1);
    total += weight[g];
  }
  if (total <= 0.0) {
    uniform();
    return true;
  }
  for (int attempt = 0; attempt < 100; ++attempt) {
    double pick = rng_.uniform() * total;
    std::size_t g = 0;
    while (g + 1 < goals_.size() && pick >= weight[g]) pick -= weight[g++];
    if (weight[g] <= 0.0) continue;
    q = spheroidPoint(start_, goals_[g], c, rng_);
    if ((q.array() < lower_.array()).any() || (q.array() >= upper_.array()).any()) continue;
    int containing = 0;
    for (std::size_t h = 0; h < goals_.size(); ++h) {
      if (weight[h] > 0.0 && (q - start_).norm() + (q - goals_[h]).norm() <= c) ++containing;
    }
    if (containing > 0 && rng_.uniform() * containing < 1.0) return true;
  }
  ++stats_.informed_rejected;
  return false;
}

std::vector<RRTConnectStar::Motion*> RRTConnectStar::near(Tree& tree, const Configuration& q) {
  const double n = static_cast<double>(tree.motions.size());
  const double k_rrg = std::exp(1.0) * (1.0 + 1.0 / kinematics::kNumJoints);
  const auto k = static_cast<std::size_t>(std::ceil(k_rrg * std::log(n + 1.0)));
  std::vector<Motion*> out;
  tree.nn.nearestK(q, k, out);
  return out;
}

void RRTConnectStar::updateCosts(Motion* m) {
  for (Motion* c : m->children) {
    c->cost = m->cost + (c->q - m->q).norm();
    c->root = m->root;
    updateCosts(c);
  }
}

// RRT* insertion of q: the parent is the neighbour (or `must_consider`) that gives the lowest
// cost through a valid motion; then the neighbours are rewired through the new vertex.
//
// A tree holds each configuration once: when a vertex at q exists (a short-cut path keeps
// vertices of the path it came from, and ends at its goal), it is the answer, given the
// cheaper parent when one of the neighbours offers it. A second copy would be a tie in every
// later nearest-neighbour query, and GNAT breaks ties in its traversal order, which follows
// pivots drawn from OMPL's global generator rather than the planner's seed: a run would not
// repeat within one process.
RRTConnectStar::Motion* RRTConnectStar::insert(Tree& tree, const Configuration& q,
                                               Motion* must_consider, bool prune) {
  std::vector<Motion*> neighbours = near(tree, q);
  if (must_consider != nullptr &&
      std::find(neighbours.begin(), neighbours.end(), must_consider) == neighbours.end()) {
    neighbours.push_back(must_consider);
  }
  Motion* same = nullptr;
  for (Motion* n : neighbours) {
    if ((n->q - q).norm() <= kSameConfiguration) {
      same = n;
      break;
    }
  }
  const Configuration& at = same != nullptr ? same->q : q;
  auto descendsFromSame = [same](const Motion* n) {
    for (const Motion* p = n; p != nullptr; p = p->parent) {
      if (p == same) return true;
    }
    return false;
  };
  std::vector<std::size_t> order(neighbours.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::vector<double> through(neighbours.size());
  for (std::size_t i = 0; i < neighbours.size(); ++i) {
    through[i] = neighbours[i]->cost + (neighbours[i]->q - at).norm();
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return through[a] < through[b]; });
  std::vector<signed char> known(neighbours.size(), 0);  // 1 valid, -1 invalid
  Motion* parent = nullptr;
  double cost = kInf;
  for (std::size_t i : order) {
    if (same != nullptr) {
      if (through[i] >= same->cost - 1e-12) break;  // no cheaper parent than its own
      if (descendsFromSame(neighbours[i])) continue;
    }
    const bool valid = motionValid(neighbours[i]->q, at);
    known[i] = valid ? 1 : -1;
    if (valid) {
      parent = neighbours[i];
      cost = through[i];
      break;
    }
  }
  if (same != nullptr) {
    if (parent != nullptr) {
      reparent(same, parent, cost);
      rewire(tree, same, neighbours, known);
    }
    return same;
  }
  if (parent == nullptr) {
    ++stats_.no_parent;
    return nullptr;
  }
  if (prune && std::isfinite(best_cost_)) {
    // Its cost so far plus an admissible estimate of the rest cannot beat the best path.
    double rest = (q - start_).norm();
    if (tree.is_start) {
      rest = kInf;
      for (const auto& g : goals_) rest = std::min(rest, (q - g).norm());
    }
    if (cost + rest >= best_cost_) {
      ++stats_.pruned;
      return nullptr;
    }
  }
  auto m = std::make_unique<Motion>();
  m->q = q;
  m->parent = parent;
  m->cost = cost;
  m->root = parent->root;
  Motion* added = addVertex(tree, std::move(m));
  parent->children.push_back(added);
  rewire(tree, added, neighbours, known);
  return added;
}

void RRTConnectStar::rewire(Tree& tree, Motion* m, const std::vector<Motion*>& neighbours,
                            const std::vector<signed char>& known) {
  (void)tree;
  for (std::size_t i = 0; i < neighbours.size(); ++i) {
    Motion* n = neighbours[i];
    if (n == m->parent) continue;
    const double through = m->cost + (n->q - m->q).norm();
    if (through >= n->cost - 1e-12) continue;
    if (known[i] < 0) continue;
    if (known[i] == 0 && !motionValid(m->q, n->q)) continue;
    // Never make a vertex its own ancestor.
    bool ancestor = false;
    for (Motion* p = m; p != nullptr; p = p->parent) ancestor = ancestor || p == n;
    if (ancestor) continue;
    reparent(n, m, through);
    ++stats_.rewires;
  }
}

void RRTConnectStar::reparent(Motion* n, Motion* parent, double cost) {
  auto& siblings = n->parent->children;
  siblings.erase(std::find(siblings.begin(), siblings.end(), n));
  n->parent = parent;
  n->cost = cost;
  n->root = parent->root;
  parent->children.push_back(n);
  updateCosts(n);
}

RRTConnectStar::Motion* RRTConnectStar::addVertex(Tree& tree, std::unique_ptr<Motion> m) {
  Motion* raw = tree.add(std::move(m));
  if (!tree.is_start && options_.allocate_goals) {
    // Indexed under the goal it was grown for (its root may change with rewiring later).
    root_nn_[static_cast<std::size_t>(focus_ >= 0 ? focus_ : raw->root)]->add(raw, raw->q);
  }
  return raw;
}

RRTConnectStar::Extension RRTConnectStar::extend(Tree& tree, const Configuration& target,
                                                 Motion** added, bool lazy) {
  if (!tree.is_start) ++stats_.goal_extensions;
  // The goal side grows from the focus goal's own vertices.
  Motion* nearest = !tree.is_start && focus_ >= 0
                        ? root_nn_[static_cast<std::size_t>(focus_)]->nearest(target)
                        : tree.nn.nearest(target);
  const double d = (target - nearest->q).norm();
  const bool reach = d <= range_;
  const Configuration q =
      reach ? target : Configuration(nearest->q + (target - nearest->q) * (range_ / d));
  if (options_.informed && std::isfinite(best_cost_) && heuristic(q) >= best_cost_) {
    ++stats_.heuristic_rejected;
    return Extension::kTrapped;
  }
  ob::State* s = si_->allocState();
  fromConfiguration(q, s);
  const bool valid = si_->isValid(s);
  si_->freeState(s);
  if (!valid) {
    ++stats_.state_invalid;
    return Extension::kTrapped;
  }
  if (lazy) {
    if (d <= kSameConfiguration) {  // the tree holds the target already (see insert)
      *added = nearest;
      return Extension::kReached;
    }
    if (!motionValid(nearest->q, q)) return Extension::kTrapped;
    auto lazy_motion = std::make_unique<Motion>();
    lazy_motion->q = q;
    lazy_motion->parent = nearest;
    lazy_motion->cost = nearest->cost + (q - nearest->q).norm();
    lazy_motion->root = nearest->root;
    Motion* m = addVertex(tree, std::move(lazy_motion));
    nearest->children.push_back(m);
    *added = m;
    return reach ? Extension::kReached : Extension::kAdvanced;
  }
  Motion* m = insert(tree, q, nearest, options_.informed);
  if (m == nullptr) return Extension::kTrapped;
  *added = m;
  return reach ? Extension::kReached : Extension::kAdvanced;
}

void RRTConnectStar::refreshBest() {
  best_connection_ = -1;
  best_cost_ = kInf;
  for (std::size_t i = 0; i < connections_.size(); ++i) {
    const double c = connections_[i].start_side->cost + connections_[i].goal_side->cost;
    if (c < best_cost_) {
      best_cost_ = c;
      best_connection_ = static_cast<int>(i);
    }
  }
}

Path RRTConnectStar::bestPath() const {
  if (best_connection_ < 0) return {};
  return pathOf(connections_[static_cast<std::size_t>(best_connection_)]);
}

RRTConnectStar::Motion* RRTConnectStar::rootOf(Motion* m) const {
  while (m->parent != nullptr) m = m->parent;
  return m;
}

Path RRTConnectStar::pathOf(const Connection& c) const {
  Path path;
  for (const Motion* m = c.start_side; m != nullptr; m = m->parent) path.push_back(m->q);
  std::reverse(path.begin(), path.end());
  const Motion* m = c.goal_side;
  if ((m->q - path.back()).norm() < 1e-12) m = m->parent;
  for (; m != nullptr; m = m->parent) path.push_back(m->q);
  return path;
}

// Random short-cuts between two points anywhere on the path (by arc length): a valid straight
// motion replaces what lies between them when it is shorter.
Path RRTConnectStar::shortcutPath(Path path) {
  for (int it = 0; it < options_.shortcut_iterations && path.size() > 2; ++it) {
    std::vector<double> at(path.size(), 0.0);
    for (std::size_t i = 1; i < path.size(); ++i)
      at[i] = at[i - 1] + (path[i] - path[i - 1]).norm();
    const double total = at.back();
    double s1 = rng_.uniform(0.0, total), s2 = rng_.uniform(0.0, total);
    if (s1 > s2) std::swap(s1, s2);
    auto locate = [&](double s, std::size_t& seg) {
      seg = static_cast<std::size_t>(std::upper_bound(at.begin(), at.end(), s) - at.begin()) - 1;
      seg = std::min(seg, path.size() - 2);
      const double len = at[seg + 1] - at[seg];
      const double t = len > 0.0 ? (s - at[seg]) / len : 0.0;
      return Configuration(path[seg] + t * (path[seg + 1] - path[seg]));
    };
    std::size_t i1, i2;
    const Configuration a = locate(s1, i1);
    const Configuration b = locate(s2, i2);
    if (i1 == i2) continue;  // same segment: already straight
    if ((b - a).norm() >= s2 - s1 - 1e-9) continue;
    ++stats_.shortcuts_tried;
    if (!motionValid(a, b)) continue;
    ++stats_.shortcuts_accepted;
    Path shorter(path.begin(), path.begin() + static_cast<long>(i1) + 1);
    if ((a - shorter.back()).norm() > 1e-12) shorter.push_back(a);
    shorter.push_back(b);
    for (std::size_t i = i2 + 1; i < path.size(); ++i) {
      if ((path[i] - shorter.back()).norm() > 1e-12) shorter.push_back(path[i]);
    }
    path = std::move(shorter);
  }
  return path;
}

// InsertPath (Paulin et al., Fig. 4): each vertex of the path enters the start tree by RRT*
// insertion with the previous path vertex among its candidate parents (a vertex the tree has
// already keeps its own route, as cheap or cheaper), so the tree holds a path at most as long,
// and the path's end is connected to `goal_root`. False if a vertex finds no valid parent,
// which a path of valid motions cannot.
bool RRTConnectStar::insertPath(const Path& path, Motion* goal_root) {
  Motion* previous = start_tree_->motions.front().get();
  for (std::size_t i = 1; i < path.size(); ++i) {
    Motion* m = insert(*start_tree_, path[i], previous, false);
    if (m == nullptr) return false;
    previous = m;
  }
  connections_.push_back({previous, goal_root});
  return true;
}

bool RRTConnectStar::addPath(const Path& path) {
  if (!start_tree_ || path.size() < 2 || !((path.front() - start_).norm() <= kSameConfiguration)) {
    return false;
  }
  Motion* goal_root = nullptr;
  for (const auto& m : goal_tree_->motions) {
    if (m->parent == nullptr && (m->q - path.back()).norm() <= kSameConfiguration) {
      goal_root = m.get();
      break;
    }
  }
  if (goal_root == nullptr) return false;
  // Every motion first, so that a path is taken whole or not at all (a vertex the tree has
  // already would be taken without the motion to it; isMotionValid refuses NaN).
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (!motionValid(path[i - 1], path[i])) return false;
  }
  if (!insertPath(path, goal_root)) return false;
  refreshBest();
  publishBestPath();
  return true;
}

// Short-cuts the path of a connection and inserts it into the start tree (a new connection).
void RRTConnectStar::shortcutAndInsert(const Connection& c) {
  Motion* goal_root = rootOf(c.goal_side);
  const double raw = c.start_side->cost + c.goal_side->cost;
  double& last = goal_shortcut_cost_[static_cast<std::size_t>(goal_root->root)];
  last = std::min(last, raw);
  insertPath(shortcutPath(pathOf(c)), goal_root);
}

bool RRTConnectStar::plantTrees() {
  const ob::State* start_state = pis_.nextStart();
  if (start_state == nullptr) return false;
  start_ = toConfiguration(start_state);
  const auto* goal = pdef_->getGoal()->as<ob::GoalStates>();
  const auto* tagged = dynamic_cast<const GoalSetStates*>(pdef_->getGoal().get());
  std::vector<std::pair<double, std::size_t>> by_distance;
  for (std::size_t i = 0; i < goal->getStateCount(); ++i) {
    by_distance.emplace_back(
        (toConfiguration(goal->getState(static_cast<unsigned>(i))) - start_).norm(), i);
  }
  std::stable_sort(by_distance.begin(), by_distance.end());
  std::vector<int> local_rank(goal->getStateCount());
  for (std::size_t r = 0; r < by_distance.size(); ++r) {
    local_rank[by_distance[r].second] = static_cast<int>(r + 1);
  }
  start_tree_ = std::make_unique<Tree>();
  goal_tree_ = std::make_unique<Tree>();
  goal_tree_->is_start = false;
  auto root = std::make_unique<Motion>();
  root->q = start_;
  start_tree_->add(std::move(root));
  // Roots nearest first: they are activated in this order. A goal set may hold one
  // configuration twice (two IK branches meet at a singularity): it is one root, the first
  // one's, since two roots there would tie in every nearest-neighbour query (see the header).
  for (const auto& [distance, i] : by_distance) {
    const ob::State* s = goal->getState(static_cast<unsigned>(i));
    if (!si_->isValid(s)) continue;  // goal configurations in collision are no roots
    const Configuration q = toConfiguration(s);
    if (std::any_of(goals_.begin(), goals_.end(), [&](const Configuration& earlier) {
          return (earlier - q).norm() <= kSameConfiguration;
        })) {
      continue;
    }
    auto g = std::make_unique<Motion>();
    g->q = q;
    g->root = static_cast<int>(goals_.size());
    goals_.push_back(g->q);
    goal_index_.push_back(static_cast<int>(i));
    const int tag_rank = tagged != nullptr ? tagged->goalSet()[i].rank : 0;
    goal_rank_.push_back(tag_rank > 0 ? tag_rank : local_rank[i]);
    goal_bound_.push_back(distance);
    goal_shortcut_cost_.push_back(kInf);
    goal_tree_->motions.push_back(std::move(g));
  }
  for (const auto& g : goal_tree_->motions) goal_tree_->nn.add(g.get(), g->q);
  root_nn_.clear();
  if (options_.allocate_goals) {
    for (std::size_t g = 0; g < goals_.size(); ++g) {
      root_nn_.push_back(std::make_unique<JointNearest<Motion*>>());
      root_nn_.back()->add(goal_tree_->motions[g].get(), goal_tree_->motions[g]->q);
    }
  }
  return true;
}

int RRTConnectStar::extendAndConnect(Tree*& a, Tree*& b, const ob::PlannerTerminationCondition& ptc,
                                     const std::function<double()>& elapsed) {
  Configuration target;
  if (!sample(target)) return -1;
  int fresh = -1;
  Motion* added = nullptr;
  const bool lazy = options_.lazy_until_solution && connections_.empty();
  if (extend(*a, target, &added, lazy) != Extension::kTrapped) {
    // Greedy connect of the other tree towards the new vertex.
    Motion* other = nullptr;
    ++stats_.connect_attempts;
    Extension e = Extension::kAdvanced;
    while (e == Extension::kAdvanced && !ptc) {
      Motion* step = nullptr;
      e = extend(*b, added->q, &step, options_.lazy_connect);
      if (step != nullptr) other = step;
    }
    if (e == Extension::kReached && other != nullptr) {
      connections_.push_back(a->is_start ? Connection{added, other} : Connection{other, added});
      ++stats_.connections;
      fresh = static_cast<int>(connections_.size()) - 1;
      if (first_solution_time_ < 0.0) first_solution_time_ = elapsed();
    }
  }
  std::swap(a, b);
  start_extends_ = !start_extends_;
  return fresh;
}

void RRTConnectStar::shortcutAfter(int fresh, double before) {
  // The cost at the last short-cut carries over between solve() calls, so that a run in
  // slices is the same run.
  double& last_shortcut_cost = last_shortcut_cost_;
  if (options_.shortcut && best_connection_ >= 0 &&
      (!std::isfinite(last_shortcut_cost) ||
       (last_shortcut_cost - best_cost_) / last_shortcut_cost > options_.improvement_threshold)) {
    ++stats_.best_shortcuts;
    shortcutAndInsert(connections_[static_cast<std::size_t>(best_connection_)]);
    refreshBest();
    last_shortcut_cost = best_cost_;
  } else if (options_.shortcut && options_.shortcut_each_goal && fresh >= 0 &&
             fresh != best_connection_) {
    // A new connection to a goal that could still win: short-cut it when it is the cheapest
    // path to its goal so far.
    const Connection c = connections_[static_cast<std::size_t>(fresh)];
    const auto g = static_cast<std::size_t>(c.goal_side->root);
    const double raw = c.start_side->cost + c.goal_side->cost;
    const double keep = 1.0 - options_.improvement_threshold;
    if (goal_bound_[g] < best_cost_ * keep && raw < goal_shortcut_cost_[g] * keep) {
      ++stats_.goal_shortcuts;
      shortcutAndInsert(c);
      refreshBest();
      if (best_cost_ < before) last_shortcut_cost = best_cost_;
    }
  }
}

void RRTConnectStar::publishBestPath() {
  pdef_->clearSolutionPaths();
  pdef_->addSolutionPath(geometricPath(si_, bestPath()), false, 0.0, getName());
}

// OMPL's road for an anytime planner's improvements, as RRT* and BIT* take it: the problem's
// intermediate-solution callback with the new best path, start first, and its length.
void RRTConnectStar::reportImprovement() const {
  if (pdef_->getIntermediateSolutionCallback()) {
    reportIntermediateSolution(*this, *pdef_, *geometricPath(si_, bestPath()), best_cost_);
  }
}

ob::PlannerStatus RRTConnectStar::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  const Stopwatch clock;
  // Times are since the first solve() call's start, summed over calls: a run in slices (the
  // comparison's checkpoints) keeps one clock.
  const double offset = solve_seconds_;
  const std::function<double()> elapsed = [&] { return offset + clock.seconds(); };
  struct AddToClock {
    double& total;
    const Stopwatch& clock;
    ~AddToClock() { total += clock.seconds(); }
  } add_to_clock{solve_seconds_, clock};
  if (!start_tree_ && !plantTrees()) return ob::PlannerStatus::INVALID_START;
  // No valid goal configuration: nothing to grow, now or in a later call.
  if (goals_.empty()) return ob::PlannerStatus::INVALID_GOAL;

  // Which tree extends next carries over between solve() calls too.
  Tree* a = start_extends_ ? start_tree_.get() : goal_tree_.get();
  Tree* b = start_extends_ ? goal_tree_.get() : start_tree_.get();
  while (!ptc && (options_.max_iterations == 0 || iterations_ < options_.max_iterations) &&
         !(options_.stop_at_first_solution && best_connection_ >= 0)) {
    ++iterations_;
    focus_ = options_.allocate_goals ? pickGoal() : -1;
    const int fresh = extendAndConnect(a, b, ptc, elapsed);
    const double before = best_cost_;
    refreshBest();
    shortcutAfter(fresh, before);
    if (best_cost_ < before) {
      reportImprovement();
    }
  }
  if (best_connection_ < 0) return ob::PlannerStatus::TIMEOUT;
  publishBestPath();
  return ob::PlannerStatus::EXACT_SOLUTION;
}

void RRTConnectStar::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  if (!start_tree_) return;
  // One state per vertex, made once: vertices keep their configuration for the tree's life.
  std::unordered_map<const Motion*, ob::State*> state;
  for (const auto& [motion, s] : exported_) state.emplace(motion, s);
  auto stateOf = [&](const Motion* m) {
    auto [it, fresh] = state.emplace(m, nullptr);
    if (fresh) {
      it->second = si_->allocState();
      fromConfiguration(m->q, it->second);
      exported_.emplace_back(m, it->second);
    }
    return it->second;
  };
  for (const Tree* tree : {start_tree_.get(), goal_tree_.get()}) {
    const int tag = tree->is_start ? 1 : 2;
    for (const auto& m : tree->motions) {
      const ob::PlannerDataVertex v(stateOf(m.get()), tag);
      if (m->parent == nullptr) {
        if (tree->is_start) {
          data.addStartVertex(v);
        } else {
          data.addGoalVertex(v);
        }
      } else {
        const ob::PlannerDataVertex p(stateOf(m->parent), tag);
        if (tree->is_start) {
          data.addEdge(p, v);
        } else {
          data.addEdge(v, p);
        }
      }
    }
  }
}

}  // namespace multigoal::sampling
