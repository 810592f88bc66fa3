#include "multigoal/planners/hybrid_planner.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include <ompl/base/ScopedState.h>

#include "multigoal/core/errors.h"
#include "multigoal/core/stopwatch.h"
#include "multigoal/kinematics/path_length.h"
#include "multigoal/planners/registry.h"
#include "multigoal/sampling/ompl_adapters.h"
#include "multigoal/sampling/rrt_connect_star.h"

namespace multigoal::planners {

using sampling::fromConfiguration;
using sampling::GoalSetStates;
using sampling::toConfiguration;
namespace ob = ompl::base;

HybridPlanner::HybridPlanner(const ob::SpaceInformationPtr& si,
                             std::shared_ptr<const collision::CollisionWorld> world,
                             optimisation::OptimiserOptions optimiser, HybridOptions hybrid,
                             std::uint64_t seed, const Budget& budget)
    : ob::Planner(si, hybridName(optimiser.mode, optimiser.backend)),
      world_(std::move(world)),
      optimiser_(std::move(optimiser)),
      hybrid_(std::move(hybrid)),
      seed_(seed),
      budget_(budget),
      best_cost_(std::numeric_limits<double>::infinity()) {
  for (const auto& [what, f] :
       {std::pair{"seed", hybrid_.seed_fraction}, std::pair{"refine", hybrid_.refine_fraction}}) {
    if (!(f > 0.0 && f <= 1.0)) {
      throw InvalidArgument(std::string("hybrid: ") + what + " fraction " + std::to_string(f) +
                            " is not in (0, 1]");
    }
  }
  if (budget_.isUnbounded()) throw InvalidArgument("hybrid: a bounded budget is needed to split");
  plannerId(hybrid_.seeder, Family::kSampling);  // an unknown seeder fails here, not in solve()
  specs_.recognizedGoal = ob::GOAL_STATES;
  specs_.optimizingPaths = true;
  addPlannerProgressProperty("best cost REAL", [this] { return std::to_string(best_cost_); });
  addPlannerProgressProperty("time to first solution REAL",
                             [this] { return std::to_string(first_solution_time_); });
}

void HybridPlanner::clear() {
  ob::Planner::clear();
  forgetRun();
}

void HybridPlanner::forgetRun() {
  improvements_.clear();
  final_ = {};
  sampled_ = {};
  shortcut_ = {};
  optimised_ = {};
  best_cost_ = std::numeric_limits<double>::infinity();
  first_solution_time_ = -1.0;
}

// One solve(): the phases of the hybrid as members, over the planner's record and one count of
// the iterations spent (the seeder's and the optimiser's).
class HybridPlanner::Run {
 public:
  Run(HybridPlanner& hybrid, const ob::PlannerTerminationCondition& ptc, const GoalSetStates& goal,
      kinematics::Configuration start)
      : h_(hybrid),
        ptc_(ptc),
        goal_(goal),
        start_(std::move(start)),
        by_iterations_(h_.budget_.byIterations()),
        max_iterations_(h_.budget_.iterations()),
        seconds_(h_.budget_.seconds()),
        outer_(h_.pdef_->getIntermediateSolutionCallback()) {
    PlannerSettings settings;
    settings.seed = h_.seed_;
    settings.budget = h_.budget_;
    seeder_ = makePlanner(plannerId(h_.hybrid_.seeder, Family::kSampling), h_.si_, settings);
    seeder_->setProblemDefinition(h_.pdef_);
    seeder_->setup();
    own_iterations_ = seeder_->params().hasParam("max_iterations");
  }

  // 1. The seeder, until it has a path and has spent its share of the budget.
  void sample() {
    const auto share_iterations = static_cast<std::uint64_t>(
        std::ceil(h_.hybrid_.seed_fraction * static_cast<double>(max_iterations_)));
    const double share_seconds = h_.hybrid_.seed_fraction * seconds_;
    if (by_iterations_ && own_iterations_) {
      runSeeder(share_iterations, never);
      if (!found() && !ptc_()) runSeeder(max_iterations_, [] { return true; });
    } else {
      runSeeder(max_iterations_, [&] {
        return by_iterations_ ? evaluations_ >= share_iterations : elapsed() >= share_seconds;
      });
    }
    takeSolution();
    h_.sampled_ = {elapsed(), seederIterations(), sampledPath()};
    if (h_.first_solution_time_ < 0.0 && !h_.improvements_.empty()) {
      h_.first_solution_time_ = h_.improvements_.front().time;
    }
  }

  // 2. The optimiser from the sampled path first, then from the goals that could beat it.
  void optimise() {
    if (h_.sampled_.path.empty() || !budgetLeft()) return;
    optimisation::OptimiserOptions options = h_.optimiser_;
    options.initial_paths = {h_.sampled_.path};
    // The sampled path is the phase's way round obstacles: no random-via restarts, whose
    // paths are long and could not beat it.
    options.random_via_starts = 0;
    if (h_.hybrid_.refine_cost_weight >= 0.0 && optimisation::takesConstraints(options.backend)) {
      options.solver.use_constraints = true;
      options.problem.obstacle_weight = h_.hybrid_.refine_cost_weight;
      options.problem.self_weight = h_.hybrid_.refine_cost_weight;
    }
    options.incumbent_length = h_.best_cost_;
    options.max_seconds = std::numeric_limits<double>::infinity();
    if (!by_iterations_) {
      options.max_seconds = std::min(h_.hybrid_.refine_fraction * seconds_, seconds_ - elapsed());
    }
    const std::uint64_t share_limit =
        std::min(max_iterations_,
                 h_.sampled_.iterations +
                     static_cast<std::uint64_t>(std::ceil(h_.hybrid_.refine_fraction *
                                                          static_cast<double>(max_iterations_))));
    h_.optimised_ = optimisation::optimiseToGoalSet(
        *h_.world_, start_, goal_.goalSet(), options,
        [&](const optimisation::OptimisationResult& so_far) {
          h_.optimised_.iterations = so_far.iterations;  // spent() counts them from here
          if (so_far.status == optimisation::OptimisationResult::Status::kSolved &&
              so_far.length < h_.best_cost_) {
            improved(so_far.length, so_far.path);
            optimiser_best_ = true;
          }
          return !ptc_() && (!by_iterations_ || spent() < share_limit);
        });
  }

  // 2b. The optimiser's path, when it is the best, short-cut as the seeder short-cuts its own:
  // with time left on a time budget, whatever an iteration budget has left (its motion checks
  // are not iterations).
  void shortcut() {
    if (!optimiser_best_ || ptc_() || (!by_iterations_ && elapsed() >= seconds_)) return;
    auto geometric = sampling::geometricPath(h_.si_, h_.improvements_.back().path);
    // Stream 2^33: apart from the state samplers' streams and RRTConnect+S's simplifier's.
    sampling::SeededSimplifier simplifier(h_.si_, h_.pdef_->getGoal(),
                                          sampling::omplSeed(h_.seed_, std::uint64_t{1} << 33));
    simplifier.shortcutPath(*geometric);
    simplifier.reduceVertices(*geometric);
    kinematics::Path path = sampling::toPath(geometric->getStates());
    h_.shortcut_ = {elapsed(), spent(), path};
    const double length = kinematics::pathLength(path);
    if (length < h_.best_cost_ * (1.0 - 1e-12)) improved(length, std::move(path));
  }

  // 3. The seeder again, with what is left. Its tree goes on from the best path: an RRTConnect*
  // seeder takes the optimiser's path when it is the best, so that its informed samples and
  // short-cuts work on that path rather than on its own longer one.
  void resume() {
    if (h_.sampled_.path.empty() || !budgetLeft()) return;
    if (auto* star = dynamic_cast<sampling::RRTConnectStar*>(seeder_.get());
        star != nullptr && optimiser_best_ && h_.hybrid_.hand_back) {
      star->addPath(h_.improvements_.back().path);
    }
    runSeeder(max_iterations_ - std::min(max_iterations_, optimiserIterations()), never);
    takeSolution();
  }

  // The run's end: its time, iterations and best path, which the problem then holds alone.
  ob::PlannerStatus finish() {
    h_.final_.time = elapsed();
    h_.final_.iterations = spent();
    if (!h_.improvements_.empty()) h_.final_.path = h_.improvements_.back().path;
    h_.pdef_->clearSolutionPaths();
    if (h_.final_.path.empty()) return ob::PlannerStatus::TIMEOUT;
    h_.pdef_->addSolutionPath(sampling::geometricPath(h_.si_, h_.final_.path), false, 0.0,
                              h_.getName());
    return ob::PlannerStatus::EXACT_SOLUTION;
  }

  // The seeder's improvements while it runs, recorded and told on as the hybrid's.
  void listen(const std::vector<const ob::State*>& states, const ob::Cost cost) {
    // Shorter than the best by more than rounding: a handed path's tree cost is its length.
    if (!(cost.value() < h_.best_cost_ * (1.0 - 1e-12))) return;
    if (kinematics::Path path = wholePath(states); !path.empty()) {
      improved(cost.value(), std::move(path));
    }
  }

 private:
  static bool never() { return false; }
  double elapsed() const { return clock_.seconds(); }
  std::uint64_t seederIterations() const {
    if (!own_iterations_) return evaluations_;
    return std::stoull(seeder_->getPlannerProgressProperties().at("iterations INTEGER")());
  }
  std::uint64_t optimiserIterations() const {
    return static_cast<std::uint64_t>(std::max(0, h_.optimised_.iterations));
  }
  std::uint64_t spent() const { return seederIterations() + optimiserIterations(); }
  bool found() const { return !h_.improvements_.empty() || h_.pdef_->hasExactSolution(); }
  bool budgetLeft() const {
    return !ptc_() && (by_iterations_ ? spent() < max_iterations_ : elapsed() < seconds_);
  }

  // A path from the start to a goal of the set (reported paths may come goal first, and some
  // planners leave out an end), oriented start first; empty if it is not one.
  template <class States>
  kinematics::Path wholePath(const States& states) const {
    kinematics::Path path = sampling::toPath(states);
    if (!path.empty() && path.front() != start_) std::reverse(path.begin(), path.end());
    if (path.size() < 2 || path.front() != start_) return kinematics::Path{};
    ob::ScopedState<> end(h_.si_);
    fromConfiguration(path.back(), end.get());
    if (goal_.indexOf(end.get()) < 0) return kinematics::Path{};
    return path;
  }
  kinematics::Path sampledPath() const {
    if (!h_.pdef_->hasExactSolution()) return kinematics::Path{};
    auto* solution = h_.pdef_->getSolutionPath()->as<ompl::geometric::PathGeometric>();
    return wholePath(solution->getStates());
  }

  // An improvement, recorded and then told to the problem's callback as the hybrid's, at the
  // iterations spent so far.
  void improved(double cost, kinematics::Path path) {
    h_.best_cost_ = cost;
    h_.improvements_.push_back({elapsed(), spent(), std::move(path)});
    sampling::reportIntermediateSolution(
        h_, outer_, *sampling::geometricPath(h_.si_, h_.improvements_.back().path), cost);
  }

  // The seeder's path once its solve() returns (RRTConnect* adds it then), when it is new and
  // shorter than the best (the tree's cost of the same path can differ in the last place).
  void takeSolution() {
    kinematics::Path path = sampledPath();
    if (path.empty() || (!h_.improvements_.empty() && h_.improvements_.back().path == path)) {
      return;
    }
    const double length = kinematics::pathLength(path);
    if (length < h_.best_cost_ * (1.0 - 1e-12)) improved(length, std::move(path));
  }

  // The seeder runs until `enough` once it has a path, or to the budget: the time budget, or
  // `limit` iterations in its own count; its tree carries over between solve() calls.
  template <class Enough>
  void runSeeder(std::uint64_t limit, const Enough& enough) {
    if (by_iterations_ && own_iterations_) {
      seeder_->params().setParam("max_iterations", std::to_string(limit));
    }
    if (seeder_origin_ < 0.0) seeder_origin_ = elapsed();
    seeder_->solve(ob::PlannerTerminationCondition([&] {
      if (ptc_() || (found() && enough())) return true;
      if (!by_iterations_) return elapsed() >= seconds_;
      return !own_iterations_ && ++evaluations_ > limit;
    }));
    // The seeder's own clock of its first path (RRTConnect*: found, before its short-cuts, in
    // solve() time summed over its calls, as plan() reads it), on this planner's clock.
    const auto& properties = seeder_->getPlannerProgressProperties();
    if (const auto first = properties.find("time to first solution REAL");
        h_.first_solution_time_ < 0.0 && first != properties.end()) {
      const double t = std::stod(first->second());
      if (t >= 0.0) h_.first_solution_time_ = seeder_origin_ + t;
    }
  }

  HybridPlanner& h_;
  const ob::PlannerTerminationCondition& ptc_;
  const GoalSetStates& goal_;
  const kinematics::Configuration start_;
  const bool by_iterations_;
  const std::uint64_t max_iterations_;
  const double seconds_;
  const ob::ReportIntermediateSolutionFn outer_;
  const Stopwatch clock_;
  ob::PlannerPtr seeder_;
  bool own_iterations_ = false;
  std::uint64_t evaluations_ = 0;
  double seeder_origin_ = -1.0;  // when the seeder's clock began, on this planner's
  bool optimiser_best_ = false;  // whether the optimiser's path is the best so far
};

ob::PlannerStatus HybridPlanner::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  const auto* goal = dynamic_cast<const GoalSetStates*>(pdef_->getGoal().get());
  if (goal == nullptr) return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
  const ob::State* start_state = pis_.nextStart();
  if (start_state == nullptr) return ob::PlannerStatus::INVALID_START;
  forgetRun();
  pdef_->clearSolutionPaths();  // what the problem holds is the seeder's from here on
  Run run(*this, ptc, *goal, toConfiguration(start_state));
  const sampling::IntermediateSolutionScope listen(
      *pdef_, [&run](const ob::Planner*, const std::vector<const ob::State*>& states,
                     const ob::Cost cost) { run.listen(states, cost); });
  run.sample();
  run.optimise();
  run.shortcut();
  run.resume();
  return run.finish();
}

}  // namespace multigoal::planners
