#include "multigoal/optimisation/goal_set_optimiser.h"
#include "multigoal/core/stopwatch.h"

#include <algorithm>
#include <limits>
#include <optional>

#include "multigoal/collision/path_referee.h"
#include "multigoal/core/errors.h"
#include "multigoal/core/random.h"
#include "multigoal/kinematics/forward_kinematics.h"
#include "multigoal/kinematics/inverse_kinematics.h"
#include "multigoal/kinematics/path_length.h"
#include "multigoal/kinematics/pose.h"

namespace multigoal::optimisation {

std::optional<GoalMode> parseGoalMode(const std::string& text) {
  if (text == "discrete") return GoalMode::kDiscrete;
  if (text == "continuous") return GoalMode::kContinuous;
  return std::nullopt;
}

const char* toString(GoalMode mode) {
  return mode == GoalMode::kContinuous ? "continuous" : "discrete";
}

std::string unsupportedMode(Backend backend, GoalMode mode) {
  if (backend == Backend::kCeres && mode == GoalMode::kContinuous) {
    return "ceres solves the discrete mode only (its end point is fixed)";
  }
  return "";
}

std::string recheck(const collision::CollisionWorld& world, const Path& path) {
  return collision::pathProblem(world, path);
}

namespace {

// The initial path's offset configuration: the full approach distance when it is reachable,
// else the farthest of 3/4, 1/2 and 1/4 of it that is.
std::optional<Configuration> approachPoint(const kinematics::UrModel& model, const Configuration& q,
                                           const Pose& X_FT, const Eigen::Vector3d& axis_T,
                                           double distance) {
  for (double f : {1.0, 0.75, 0.5, 0.25}) {
    if (auto c = backedOff(model, q, X_FT, axis_T, f * distance)) return c;
  }
  return std::nullopt;
}

}  // namespace

std::optional<Configuration> backedOff(const kinematics::UrModel& model, const Configuration& q,
                                       const Pose& X_FT, const Eigen::Vector3d& axis_T,
                                       double distance) {
  Pose X_WT = kinematics::flangePose(model, q) * X_FT;
  X_WT.translation() -= distance * (X_WT.linear() * axis_T.normalized());
  const auto ik = kinematics::inverseKinematics(model, X_WT * X_FT.inverse(), q[5]);
  std::optional<Configuration> best;
  double best_distance = std::numeric_limits<double>::infinity();
  for (const Configuration& s : ik) {
    Configuration unwrapped = q;
    for (int j = 0; j < 6; ++j) unwrapped[j] += kinematics::wrapToPi(s[j] - q[j]);
    const double d = (unwrapped - q).norm();
    if (d < best_distance) {
      best_distance = d;
      best = unwrapped;
    }
  }
  return best;
}

namespace {

// Goal configurations closer than this are one (rad; RRTConnect*'s roots use the same).
constexpr double kSameConfiguration = 1e-12;

// The goals in the order the starts try them: nearest to the start first (joint space), or
// as given.
std::vector<std::size_t> startOrder(const goalsets::GoalSet& goals, const Configuration& start,
                                    bool nearest_first) {
  std::vector<std::size_t> order(goals.size());
  for (std::size_t g = 0; g < order.size(); ++g) order[g] = g;
  if (nearest_first) {
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return (goals[a].q - start).squaredNorm() < (goals[b].q - start).squaredNorm();
    });
  }
  return order;
}

// What every start of one call shares.
struct Starts {
  const collision::CollisionWorld& world;
  const Configuration& start;
  const goalsets::GoalSet& goals;
  const OptimiserOptions& options;
  ProblemOptions problem;                  // the distance field built once
  std::optional<Configuration> start_off;  // the approach's backed-off start
};

// One start's problem: towards `goal`, through `initial`'s interior vertices when it is given,
// else through the approach's offsets when there is one.
TrajectoryProblem startProblem(const Starts& s, const goalsets::GoalConfiguration& goal,
                               const Path* initial, const Configuration* via) {
  ProblemOptions po = s.problem;
  if (initial != nullptr) {
    if (initial->size() > 2) po.via.assign(initial->begin() + 1, initial->end() - 1);
  } else if (s.options.approach_distance > 0.0) {
    const auto goal_off = approachPoint(s.world.model(), goal.q, s.options.X_FT,
                                        s.options.approach_axis_T, s.options.approach_distance);
    if (s.start_off) po.via.push_back(*s.start_off);
    if (via) po.via.push_back(*via);
    if (goal_off) po.via.push_back(*goal_off);
  } else if (via) {
    po.via.push_back(*via);
  }
  if (s.options.mode == GoalMode::kDiscrete) return TrajectoryProblem(s.world, s.start, goal.q, po);
  GoalPoseConstraint c;
  c.X_FT = s.options.X_FT;
  c.X_WT = s.goals.flangePoses()[static_cast<std::size_t>(goal.pose_index)] * s.options.X_FT;
  c.free_axis_W = s.options.free_axis_W;
  return TrajectoryProblem(s.world, s.start, c, goal.q, po);
}

// Why a path fails: the dense re-check, and in the continuous mode the end off the goal pose
// (or region) by more than the solver's tolerance. "" when it passes.
std::string pathFailure(const Starts& s, const goalsets::GoalConfiguration& goal, const Path& p) {
  std::string why = recheck(s.world, p);
  if (why.empty() && s.options.mode == GoalMode::kContinuous) {
    const Pose target =
        s.goals.flangePoses()[static_cast<std::size_t>(goal.pose_index)] * s.options.X_FT;
    const Pose tcp = kinematics::flangePose(s.world.model(), p.back()) * s.options.X_FT;
    const bool position = kinematics::translationError(tcp, target) < 1e-4;
    const bool orientation =
        s.options.free_axis_W
            ? tcp.linear().col(1).cross(s.options.free_axis_W->normalized()).norm() < 1e-3
            : kinematics::rotationError(tcp, target) < 1e-3;
    if (!position || !orientation) why = "end point off the goal";
  }
  return why;
}

// One start solved: the solver's result, and the path it gives.
struct StartOutcome {
  SolveResult solve;
  Path path;
  double cost = 0.0;
  std::string failure;  // "" when the path passed
};

// The solver's iterates are not all feasible (an interior-point method's need not be, and one
// stopped at its limit may end in contact): the result is the cheapest iterate that passes the
// re-check. Iterates are kept and re-checked afterwards, cheapest first, so that usually one
// or two re-checks are made rather than one per iteration.
StartOutcome solveStart(const Starts& s, const goalsets::GoalConfiguration& goal,
                        double seconds_left, const Path* initial,
                        const Configuration* via = nullptr) {
  const TrajectoryProblem problem = startProblem(s, goal, initial, via);
  std::vector<std::pair<double, Eigen::VectorXd>> iterates;
  SolverOptions solver = s.options.solver;
  solver.max_seconds = std::min(solver.max_seconds, seconds_left);
  solver.on_iterate = [&](const Eigen::VectorXd& x, double cost) {
    iterates.emplace_back(cost, x);
    return true;
  };
  StartOutcome out;
  out.solve = solve(s.options.backend, problem, problem.initialGuess(), solver);
  out.path = problem.path(out.solve.x);
  out.failure = pathFailure(s, goal, out.path);
  out.cost = out.solve.cost;
  std::stable_sort(iterates.begin(), iterates.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [c, x] : iterates) {
    if (out.failure.empty() && !(c < out.solve.cost)) break;  // the final point is as cheap
    Path candidate = problem.path(x);
    if (pathFailure(s, goal, candidate).empty()) {
      out.path = std::move(candidate);
      out.cost = c;
      out.failure.clear();
      break;
    }
  }
  return out;
}

// A valid configuration about the middle of start and goal: each joint drawn uniformly within
// max(kMinSpread, half the joint's travel) of the midpoint, inside the limits; nullopt when
// kAttempts draws are all invalid.
std::optional<Configuration> randomVia(const collision::CollisionWorld& world,
                                       const Configuration& start, const Configuration& goal,
                                       Random& rng) {
  constexpr double kMinSpread = 0.5;  // rad
  constexpr int kAttempts = 50;
  const Configuration mid = 0.5 * (start + goal);
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    Configuration q;
    for (int j = 0; j < 6; ++j) {
      const double r = std::max(kMinSpread, 0.5 * std::abs(goal[j] - start[j]));
      const double lo = std::max(world.limits().lower[j], mid[j] - r);
      const double hi = std::min(world.limits().upper[j], mid[j] + r);
      q[j] = rng.uniform(lo, hi);
    }
    if (world.isValid(q)) return q;
  }
  return std::nullopt;
}

// The start's outcome counted into the result, which keeps the shortest feasible path.
void record(const StartOutcome& o, const goalsets::GoalConfiguration& goal,
            OptimisationResult& best) {
  best.iterations += o.solve.iterations;
  best.evaluations += o.solve.evaluations;
  best.converged_starts += o.solve.converged ? 1 : 0;
  if (!o.failure.empty()) {
    if (best.status != OptimisationResult::Status::kSolved) {
      best.stop_reason = o.solve.describe() + "; re-check: " + o.failure;
    }
    return;
  }
  ++best.feasible_starts;
  const double length = kinematics::pathLength(o.path);
  if (best.status == OptimisationResult::Status::kSolved && !(length < best.length)) return;
  best.status = OptimisationResult::Status::kSolved;
  best.path = o.path;
  best.length = length;
  best.cost = o.cost;
  best.goal = goal;
  best.stop_reason = o.solve.describe();
}

// The own starts in order: the given initial paths (each to its end's goal), then every goal
// from its own initial path, nearest first (or the cheapest initial path first).
std::vector<std::pair<std::size_t, const Path*>> ownStarts(const Starts& s) {
  const goalsets::GoalSet& goals = s.goals;
  std::vector<std::pair<std::size_t, const Path*>> order;
  for (const Path& p : s.options.initial_paths) {
    if (p.size() < 2) throw InvalidArgument("an initial path needs a start and an end");
    order.emplace_back(goals.nearest(p.back()), &p);
  }
  // A configuration given twice (two IK branches meeting at a singularity, a goal repeated) is
  // one own start, the first copy's, as it is one root in RRTConnect*: a second would solve
  // the same problem again.
  std::vector<std::size_t> own;
  for (const std::size_t g : startOrder(goals, s.start, s.options.nearest_first)) {
    if (std::none_of(own.begin(), own.end(), [&](std::size_t earlier) {
          return (goals[earlier].q - goals[g].q).norm() <= kSameConfiguration;
        })) {
      own.push_back(g);
    }
  }
  if (s.options.cheapest_initial_first) {
    std::vector<double> initial_cost(goals.size(), std::numeric_limits<double>::infinity());
    for (const std::size_t g : own) {
      if (!s.world.isValid(goals[g].q)) continue;
      const TrajectoryProblem p = startProblem(s, goals[g], nullptr, nullptr);
      initial_cost[g] = p.cost(p.initialGuess(), nullptr);
    }
    std::stable_sort(own.begin(), own.end(), [&](std::size_t a, std::size_t b) {
      return initial_cost[a] < initial_cost[b];
    });
  }
  for (const std::size_t g : own) order.emplace_back(g, nullptr);
  return order;
}

// The multi-start loop's state: the result so far, the budget, the bound and the caller's say,
// the same for an own start and a via start.
class MultiStart {
 public:
  MultiStart(const Starts& s, const std::function<bool(const OptimisationResult&)>& after_start)
      : s_(s), after_start_(after_start), rng_(s.options.seed) {
    best_.backend = toString(s.options.backend);
  }

  bool stopped() const { return stopped_; }
  Random& rng() { return rng_; }

  // The seconds left of the budget; none left stops the run (its reason the time budget when
  // nothing was found).
  std::optional<double> timeLeft() {
    const double left = s_.options.max_seconds - clock_.seconds();
    if (left > 0.0) return left;
    if (best_.status != OptimisationResult::Status::kSolved) best_.stop_reason = "time budget";
    stopped_ = true;
    return std::nullopt;
  }

  // Whether a path no shorter than `lower` could still beat the best and the incumbent (always,
  // unless the discrete mode prunes by the bound).
  bool canBeat(double lower) const {
    const bool bounded = s_.options.prune_by_bound && s_.options.mode == GoalMode::kDiscrete;
    return !bounded || lower < std::min(bestLength(), s_.options.incumbent_length);
  }

  // One start to goal `g`, counted (solved only when `solve`: an end point in collision cannot
  // give a feasible result); whether it gave a feasible path.
  bool start(std::size_t g, double left, const Path* initial, const Configuration* via,
             bool solve) {
    ++best_.starts;
    best_.start_goals.push_back(g);
    if (via != nullptr) ++best_.via_starts;
    const int feasible = best_.feasible_starts;
    if (solve) record(solveStart(s_, s_.goals[g], left, initial, via), s_.goals[g], best_);
    return best_.feasible_starts > feasible;
  }

  // After a start: its point of the progress record, then the caller's say; false once stopped.
  bool after() {
    best_.progress.emplace_back(clock_.seconds(), bestLength());
    if (after_start_ && !after_start_(best_)) stopped_ = true;
    return !stopped_;
  }

  OptimisationResult finish() {
    best_.seconds = clock_.seconds();
    if (best_.status == OptimisationResult::Status::kSolved) {
      best_.nearest_goal = s_.goals[s_.goals.nearest(best_.path.back())];
      best_.nearest_goal_distance = (best_.nearest_goal.q - best_.path.back()).norm();
    }
    return std::move(best_);
  }

 private:
  double bestLength() const {
    return best_.status == OptimisationResult::Status::kSolved
               ? best_.length
               : std::numeric_limits<double>::infinity();
  }

  const Starts& s_;
  const std::function<bool(const OptimisationResult&)>& after_start_;
  const Stopwatch clock_;
  Random rng_;
  OptimisationResult best_;
  bool stopped_ = false;  // by the caller or the budget
};

}  // namespace

OptimisationResult optimiseToGoalSet(
    const collision::CollisionWorld& world, const Configuration& start,
    const goalsets::GoalSet& goals, const OptimiserOptions& options,
    const std::function<bool(const OptimisationResult&)>& after_start) {
  if (goals.empty()) throw InvalidArgument("the goal set is empty");
  if (const std::string why = collision::startProblem(world, start); !why.empty()) {
    throw InvalidArgument(why);
  }
  if (const std::string why = unsupportedMode(options.backend, options.mode); !why.empty()) {
    throw InvalidArgument(why);
  }
  Starts starts{world, start, goals, options, options.problem, std::nullopt};
  MultiStart run(starts, after_start);  // its clock counts the distance field's time too
  if (options.use_distance_field && !starts.problem.field) {
    starts.problem.field =
        std::make_shared<collision::DistanceField>(collision::distanceField(world, options.field));
  }
  if (options.approach_distance > 0.0) {
    starts.start_off = approachPoint(world.model(), start, options.X_FT, options.approach_axis_T,
                                     options.approach_distance);
  }
  // Goals whose own start failed, for the via starts after every own start.
  std::vector<std::size_t> failed;
  for (const auto& [g, initial] : ownStarts(starts)) {
    const auto left = run.timeLeft();
    if (!left) break;
    // Every path to this goal is at least as long as the straight line to it.
    if (!run.canBeat((goals[g].q - start).norm())) continue;
    const bool reachable = world.isValid(goals[g].q);
    const bool feasible = run.start(g, *left, initial, nullptr, reachable);
    if (reachable && initial == nullptr && !feasible) failed.push_back(g);
    if (!run.after()) break;
  }
  // A failed own start's straight (or approach) path may pass a thin obstacle on the wrong
  // side, which a local method cannot change: those goals again through random vias, round
  // by round in the same order, each a start of its own. After every own start, so that vias
  // never take the budget of a goal not yet tried (on the vine they did: 12 -> 10 of 25).
  std::vector<bool> solved(goals.size(), false);
  for (int v = 0; !run.stopped() && v < options.random_via_starts; ++v) {
    for (const std::size_t g : failed) {
      if (solved[g]) continue;
      const auto left = run.timeLeft();
      if (!left) break;
      // No path to this goal can beat the best any more: no via is drawn for it.
      if (!run.canBeat((goals[g].q - start).norm())) continue;
      const auto via = randomVia(world, start, goals[g].q, run.rng());
      if (!via) continue;
      // A path through the via is no shorter than the straight lines to it and on.
      if (!run.canBeat((*via - start).norm() + (goals[g].q - *via).norm())) continue;
      solved[g] = run.start(g, *left, nullptr, &*via, true);
      if (!run.after()) break;
    }
  }
  return run.finish();
}

}  // namespace multigoal::optimisation
