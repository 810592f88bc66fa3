#pragma once
/// \file
/// \brief RRTConnect* with integrated short-cutting (RRTConnect*+S), planning to a whole goal
/// set. S. Paulin, T. Botterill, R. Green, X. Chen, "Integrating asymptotically-optimal path
/// planning with local optimization", arXiv 1708.06056; the bidirectional RRT* of S. Klemm et
/// al., "RRT*-Connect: Faster, asymptotically optimal motion planning", IEEE ROBIO 2015.
///
/// Two RRT* trees, one rooted at the start and one rooted at every distinct collision-free goal
/// configuration from the outset (unlike OMPL's RRTConnect, which adds goal roots only while its
/// goal tree is small), grow towards the same samples with choose-parent and rewiring over the k
/// nearest (k = ceil(e (1 + 1/d) log n), OMPL's RRT* rule), and connect greedily as in RRTConnect.
/// Once a path exists, samples come from the union of the informed ellipsoids of the start and
/// each goal (uniformly: an ellipsoid is picked by volume and a sample kept with probability one
/// over the number of ellipsoids that contain it), and new vertices whose heuristic cost
/// (|x - start| + min_g |x - g|) cannot beat the best path are rejected. Whenever the best cost
/// has dropped by more than `improvement_threshold` (relative) since the last short-cut, the
/// best path is short-cut for `shortcut_iterations` tries and its vertices are inserted into
/// the start tree with RRT*'s own insertion, each one's neighbourhood widened to include the
/// previous path vertex (a vertex the tree has already keeps its route, as cheap or cheaper),
/// so that the tree holds a path no longer than the short-cut one and cannot degrade another
/// path. Path cost is Euclidean joint-space length; angles are never wrapped.
///
/// Every random choice comes from the planner's own seeded generator: with an iteration budget
/// a run is bit-identical for a seed, in a fresh process or the hundredth run of one. For that
/// a tree holds each configuration once (a short-cut path's vertex that the tree has already
/// is that vertex): a vertex and its copy would tie in every nearest-neighbour query. The
/// neighbours come from a k-d tree (nanoflann's; OMPL's GNAT drew its pivots from OMPL's global
/// generator, and broke ties by them and by address).

#include <ompl/base/Planner.h>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include "multigoal/core/random.h"
#include "multigoal/kinematics/types.h"

namespace multigoal::sampling {

template <typename Item>
class JointNearest;

class RRTConnectStar : public ompl::base::Planner {
 public:
  struct Options {
    /// \brief Largest extension (rad). OMPL's default, 0.2 x the space's extent, is 5.8 rad
    /// here and makes every choose-parent and rewire check a long motion; 0.5 rad finds
    /// first solutions sooner (measured: docs/benchmarks.md).
    double range = 0.5;
    bool shortcut = true;                 ///< Integrated short-cutting (+S).
    double improvement_threshold = 0.01;  ///< Relative cost drop that triggers a short-cut.
    int shortcut_iterations = 100;
    bool informed = true;
    /// \brief In the greedy connect, add vertices as RRTConnect does (the nearest vertex as
    /// parent, no rewiring); they are rewired later as neighbours of RRT* insertions.
    bool lazy_connect = true;
    /// \brief Until the first solution, extend as RRTConnect does too; RRT* insertion (choose
    /// parent, rewire) starts with the first path. The trees' early vertices are rewired by
    /// later insertions, so the path still converges.
    bool lazy_until_solution = true;
    /// \brief Short-cut a new connection to a goal whenever it is the cheapest so far to that
    /// goal (by `improvement_threshold`) and the goal's lower bound |start - g| could beat the
    /// best path, not only the best path: a raw tree path to another goal is typically 1.5-3
    /// times its short-cut length, so without this the first goal short-cut keeps the lead.
    bool shortcut_each_goal = true;
    /// \brief Spread the goal side's effort over the goals: each iteration picks one goal
    /// (with probability proportional to 1 / its rank among the goals that can still beat the
    /// best path), samples from its informed ellipsoid once a path exists, and extends and
    /// connects from the vertices grown from that goal's root. Without it the goal tree grows
    /// from wherever one root first got out of its narrow place (a bin, the canes) and the
    /// other roots never do (measured: docs/benchmarks.md).
    bool allocate_goals = true;
    std::uint64_t seed = 1;
    std::uint64_t max_iterations = 0;     ///< 0: stop only on the termination condition.
    bool stop_at_first_solution = false;  ///< Return as soon as a path exists.
  };

  /// \brief What the planner did with its iterations, counted (not timed), for explaining
  /// its anytime behaviour. Reset by clear(); summed over solve() calls.
  struct Statistics {
    std::uint64_t samples = 0;             ///< Samples drawn (uniform or informed).
    std::uint64_t informed_rejected = 0;   ///< Informed draws that found no sample (100 tries).
    std::uint64_t heuristic_rejected = 0;  ///< Extensions whose new state cannot beat the best.
    std::uint64_t state_invalid = 0;       ///< Extensions to a state in collision.
    std::uint64_t no_parent = 0;           ///< RRT* insertions without a valid parent motion.
    std::uint64_t pruned = 0;            ///< RRT* insertions whose cost-to-come + bound cannot win.
    std::uint64_t start_vertices = 0;    ///< Vertices of the start tree (its root included).
    std::uint64_t goal_vertices = 0;     ///< Vertices of the goal tree (its roots included).
    std::uint64_t goal_extensions = 0;   ///< Extensions of the goal tree tried.
    std::uint64_t connect_attempts = 0;  ///< Greedy connections begun.
    std::uint64_t connections = 0;       ///< Greedy connections that reached the other tree.
    std::uint64_t shortcuts_tried = 0;   ///< Short-cut motions checked.
    std::uint64_t shortcuts_accepted = 0;
    std::uint64_t rewires = 0;         ///< Vertices given a cheaper parent.
    std::uint64_t motion_checks = 0;   ///< Motions handed to the motion validator.
    std::uint64_t best_shortcuts = 0;  ///< Short-cuts of the best path.
    std::uint64_t goal_shortcuts = 0;  ///< Short-cuts of a connection to another goal.
    /// \brief Vertices of the goal tree by the goal they descend from (index in the distinct
    /// valid goals, nearest first as ranked).
    std::vector<std::uint64_t> goal_root_vertices;
  };

  RRTConnectStar(const ompl::base::SpaceInformationPtr& si, Options options);
  ~RRTConnectStar() override;

  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;
  void setup() override;
  /// \brief Both trees: the start root as the start vertex, every goal root as a goal vertex,
  /// the start tree's edges from parent to child and the goal tree's from child to parent (as
  /// OMPL's RRTConnect exports its trees), vertex tag 1 for the start tree and 2 for the goal
  /// tree. The states belong to the planner and live until clear() or its destruction.
  void getPlannerData(ompl::base::PlannerData& data) const override;

  double bestCost() const;
  /// \brief Index (in the goal states) of the goal the best path ends at, or -1.
  int bestGoal() const;
  std::uint64_t iterations() const { return iterations_; }
  /// \brief The iteration budget (Options::max_iterations) for the next solve() calls: a run
  /// continues from its trees when solve() is called again.
  void setMaxIterations(std::uint64_t iterations) { options_.max_iterations = iterations; }
  /// \brief Adds `path` to the trees as the planner adds its own short-cut paths: its vertices
  /// go into the start tree by RRT* insertion (each may take a cheaper parent), and its end
  /// joins the goal root there. The next solve() goes on from it: when it is the best path,
  /// the informed samples and pruning are bounded by its length, and it is short-cut in turn
  /// once the best cost has dropped by `improvement_threshold` since the last short-cut. No
  /// intermediate solution is reported (the path is the caller's). False, with nothing added,
  /// before the first solve() (no trees), or when the path does not run from the start (within
  /// 1e-12) to a valid goal configuration of the problem, or one of its motions is invalid.
  bool addPath(const kinematics::Path& path);
  /// \brief When the first path was found (s of solve() time, summed over calls), or -1; also
  /// the progress property "time to first solution REAL".
  double timeToFirstSolution() const { return first_solution_time_; }
  /// \brief The counters of the run so far (goal_root_vertices recounted on each call).
  Statistics statistics() const;

 private:
  struct Motion;
  struct Tree;
  struct Connection {
    Motion* start_side;
    Motion* goal_side;
  };
  enum class Extension { kTrapped, kAdvanced, kReached };

  Extension extend(Tree& tree, const kinematics::Configuration& target, Motion** added,
                   bool lazy = false);
  Motion* insert(Tree& tree, const kinematics::Configuration& q, Motion* must_consider, bool prune);
  void rewire(Tree& tree, Motion* m, const std::vector<Motion*>& neighbours,
              const std::vector<signed char>& known);
  void updateCosts(Motion* m);
  // Moves n (not the root) under `parent` at `cost`, with its subtree's costs and goal.
  void reparent(Motion* n, Motion* parent, double cost);
  std::vector<Motion*> near(Tree& tree, const kinematics::Configuration& q);
  bool motionValid(const kinematics::Configuration& a, const kinematics::Configuration& b) const;
  double heuristic(const kinematics::Configuration& q) const;
  bool sample(kinematics::Configuration& q);
  void refreshBest();
  kinematics::Path bestPath() const;
  kinematics::Path pathOf(const Connection& c) const;
  Motion* rootOf(Motion* m) const;
  void shortcutAndInsert(const Connection& c);
  Motion* addVertex(Tree& tree, std::unique_ptr<Motion> m);
  int pickGoal();
  bool sampleEllipsoid(std::size_t goal, kinematics::Configuration& q);
  kinematics::Path shortcutPath(kinematics::Path path);
  bool insertPath(const kinematics::Path& path, Motion* goal_root);
  int rankOf(int goal_index) const;
  // The steps of solve(): the trees rooted at the start and every valid goal (once, at the
  // first call; false without a start); one iteration's extend and greedy connect, returning
  // the index of the connection it made or -1; the short-cut the iteration's outcome calls
  // for; the best path handed to the ProblemDefinition.
  bool plantTrees();
  int extendAndConnect(Tree*& a, Tree*& b, const ompl::base::PlannerTerminationCondition& ptc,
                       const std::function<double()>& elapsed);
  void shortcutAfter(int fresh, double before);
  void publishBestPath();
  void reportImprovement() const;

  Options options_;
  Random rng_;
  std::unique_ptr<Tree> start_tree_;
  std::unique_ptr<Tree> goal_tree_;
  std::vector<Connection> connections_;
  int best_connection_ = -1;
  double best_cost_;
  std::vector<kinematics::Configuration> goals_;  // distinct valid goal configurations
  std::vector<int> goal_index_;                   // their indices in the goal states (a
                                                  // repeated one's: its first copy's)
  std::vector<int> goal_rank_;                    // their ranks
  // Per goal root, the goal-tree vertices grown from it (by the root they were added under).
  std::vector<std::unique_ptr<JointNearest<Motion*>>> root_nn_;
  int focus_ = -1;                          // the goal this iteration works on, or -1
  std::vector<double> goal_bound_;          // |start - g|: no path to g is shorter
  std::vector<double> goal_shortcut_cost_;  // raw cost of the last path to g short-cut
  kinematics::Configuration start_;
  Eigen::Matrix<double, kinematics::kNumJoints, 1> lower_, upper_;
  std::uint64_t iterations_ = 0;
  double first_solution_time_ = -1.0;
  double solve_seconds_ = 0.0;  // time spent in solve() so far
  double last_shortcut_cost_ = std::numeric_limits<double>::infinity();
  bool start_extends_ = true;  // the start tree extends next
  double range_ = 0.0;
  mutable Statistics stats_;
  // The OMPL states getPlannerData exported, one per vertex, kept for the PlannerData's sake.
  mutable std::vector<std::pair<const Motion*, ompl::base::State*>> exported_;
  void freeExported();
};

}  // namespace multigoal::sampling
