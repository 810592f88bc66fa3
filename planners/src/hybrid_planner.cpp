#include "multigoal/planners/hybrid_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>

#include <ompl/base/ScopedState.h>

#include "multigoal/core/errors.h"
#include "multigoal/kinematics/path_length.h"
#include "multigoal/planners/registry.h"
#include "multigoal/sampling/ompl_adapters.h"
#include "multigoal/sampling/planner_factory.h"
#include "multigoal/sampling/rrt_connect_star.h"

namespace multigoal::planners {

using sampling::fromConfiguration;
using sampling::GoalSetStates;
using sampling::toConfiguration;
namespace ob = ompl::base;

HybridPlanner::HybridPlanner(const ob::SpaceInformationPtr& si,
                             std::shared_ptr<const collision::CollisionWorld> world,
                             optimisation::OptimiserOptions optimiser, HybridOptions hybrid,
                             std::uint64_t seed, std::uint64_t max_iterations)
    : ob::Planner(si, hybridName(optimiser.mode, optimiser.backend)),
      world_(std::move(world)),
      optimiser_(std::move(optimiser)),
      hybrid_(std::move(hybrid)),
      seed_(seed),
      max_iterations_(max_iterations),
      best_cost_(std::numeric_limits<double>::infinity()) {
  for (const auto& [what, f] :
       {std::pair{"seed", hybrid_.seed_fraction}, std::pair{"refine", hybrid_.refine_fraction}}) {
    if (!(f > 0.0 && f <= 1.0)) {
      throw InvalidArgument(std::string("hybrid: ") + what + " fraction " + std::to_string(f) +
                            " is not in (0, 1]");
    }
  }
  if (max_iterations_ == 0 && !std::isfinite(optimiser_.max_seconds)) {
    throw InvalidArgument("hybrid: a budget is needed to split (max_seconds or iterations)");
  }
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

ob::PlannerStatus HybridPlanner::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  const auto* goal = dynamic_cast<const GoalSetStates*>(pdef_->getGoal().get());
  if (goal == nullptr) return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
  const ob::State* start_state = pis_.nextStart();
  if (start_state == nullptr) return ob::PlannerStatus::INVALID_START;
  const kinematics::Configuration start = toConfiguration(start_state);
  forgetRun();
  pdef_->clearSolutionPaths();  // what the problem holds is the seeder's from here on
  const auto begin = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  };
  const bool by_iterations = max_iterations_ > 0;

  // The sampling phase, on this planner's problem: its improvements are the hybrid's, recorded
  // and told on to the problem's callback as this planner's.
  const ob::PlannerPtr seeder = sampling::makePlanner(hybrid_.seeder, si_, seed_, max_iterations_);
  seeder->setProblemDefinition(pdef_);
  seeder->setup();
  const bool own_iterations = seeder->params().hasParam("max_iterations");
  std::uint64_t evaluations = 0;
  const auto seederIterations = [&]() -> std::uint64_t {
    if (!own_iterations) return evaluations;
    return std::stoull(seeder->getPlannerProgressProperties().at("iterations INTEGER")());
  };
  const auto optimiserIterations = [&] {
    return static_cast<std::uint64_t>(std::max(0, optimised_.iterations));
  };
  const auto spent = [&] { return seederIterations() + optimiserIterations(); };
  // A path from the start to a goal of the set (reported paths may come goal first, and some
  // planners leave out an end), oriented start first; empty if it is not one.
  const auto wholePath = [&](const auto& states) {
    kinematics::Path path = sampling::toPath(states);
    if (!path.empty() && path.front() != start) std::reverse(path.begin(), path.end());
    if (path.size() < 2 || path.front() != start) return kinematics::Path{};
    ob::ScopedState<> end(si_);
    fromConfiguration(path.back(), end.get());
    if (goal->indexOf(end.get()) < 0) return kinematics::Path{};
    return path;
  };
  const auto sampledPath = [&] {
    if (!pdef_->hasExactSolution()) return kinematics::Path{};
    auto* solution = pdef_->getSolutionPath()->as<ompl::geometric::PathGeometric>();
    return wholePath(solution->getStates());
  };
  // An improvement, recorded and then told to the problem's callback as this planner's, at the
  // iterations spent so far (the seeder's and the optimiser's).
  const auto outer = pdef_->getIntermediateSolutionCallback();
  const auto improved = [&](double cost, kinematics::Path path) {
    best_cost_ = cost;
    improvements_.push_back({elapsed(), spent(), std::move(path)});
    sampling::reportIntermediateSolution(
        *this, outer, *sampling::geometricPath(si_, improvements_.back().path), cost);
  };
  // The seeder's path once its solve() returns (RRTConnect* adds it then), when it is new and
  // shorter than the best (the tree's cost of the same path can differ in the last place).
  const auto takeSolution = [&] {
    kinematics::Path path = sampledPath();
    if (path.empty() || (!improvements_.empty() && improvements_.back().path == path)) return;
    const double length = kinematics::pathLength(path);
    if (length < best_cost_ * (1.0 - 1e-12)) improved(length, std::move(path));
  };
  const sampling::IntermediateSolutionScope listen(
      *pdef_,
      [&](const ob::Planner*, const std::vector<const ob::State*>& states, const ob::Cost cost) {
        // Shorter than the best by more than rounding: a handed path's tree cost is its length.
        if (!(cost.value() < best_cost_ * (1.0 - 1e-12))) return;
        if (kinematics::Path path = wholePath(states); !path.empty()) {
          improved(cost.value(), std::move(path));
        }
      });
  // The seeder runs until `enough` once it has a path, or to the budget: the time budget, or
  // `limit` iterations in its own count; its tree carries over between solve() calls.
  const auto found = [&] { return !improvements_.empty() || pdef_->hasExactSolution(); };
  double seeder_origin = -1.0;  // when the seeder's clock began, on this planner's
  const auto runSeeder = [&](std::uint64_t limit, const std::function<bool()>& enough) {
    if (by_iterations && own_iterations) {
      seeder->params().setParam("max_iterations", std::to_string(limit));
    }
    if (seeder_origin < 0.0) seeder_origin = elapsed();
    seeder->solve(ob::PlannerTerminationCondition([&] {
      if (ptc() || (found() && enough())) return true;
      if (!by_iterations) return elapsed() >= optimiser_.max_seconds;
      return !own_iterations && ++evaluations > limit;
    }));
    // The seeder's own clock of its first path (RRTConnect*: found, before its short-cuts, in
    // solve() time summed over its calls, as sampling::plan reads it), on this planner's clock.
    const auto& properties = seeder->getPlannerProgressProperties();
    if (const auto first = properties.find("time to first solution REAL");
        first_solution_time_ < 0.0 && first != properties.end()) {
      const double t = std::stod(first->second());
      if (t >= 0.0) first_solution_time_ = seeder_origin + t;
    }
  };
  const auto never = [] { return false; };

  // 1. The seeder, until it has a path and has spent its share of the budget.
  const auto share_iterations = static_cast<std::uint64_t>(
      std::ceil(hybrid_.seed_fraction * static_cast<double>(max_iterations_)));
  const double share_seconds = hybrid_.seed_fraction * optimiser_.max_seconds;
  if (by_iterations && own_iterations) {
    runSeeder(share_iterations, never);
    if (!found() && !ptc()) runSeeder(max_iterations_, [] { return true; });
  } else {
    runSeeder(max_iterations_, [&] {
      return by_iterations ? evaluations >= share_iterations : elapsed() >= share_seconds;
    });
  }
  takeSolution();
  sampled_ = {elapsed(), seederIterations(), sampledPath()};
  if (first_solution_time_ < 0.0 && !improvements_.empty()) {
    first_solution_time_ = improvements_.front().time;
  }

  // 2. The optimiser from the sampled path first, then from the goals that could beat it.
  const auto budgetLeft = [&] {
    return !ptc() &&
           (by_iterations ? spent() < max_iterations_ : elapsed() < optimiser_.max_seconds);
  };
  bool optimiser_best = false;  // whether the optimiser's path is the best so far
  if (!sampled_.path.empty() && budgetLeft()) {
    optimisation::OptimiserOptions options = optimiser_;
    options.initial_paths = {sampled_.path};
    // The sampled path is the phase's way round obstacles: no random-via restarts, whose
    // paths are long and could not beat it.
    options.random_via_starts = 0;
    if (hybrid_.refine_cost_weight >= 0.0 && optimisation::takesConstraints(options.backend)) {
      options.solver.use_constraints = true;
      options.problem.obstacle_weight = hybrid_.refine_cost_weight;
      options.problem.self_weight = hybrid_.refine_cost_weight;
    }
    options.incumbent_length = best_cost_;
    const double share = hybrid_.refine_fraction * optimiser_.max_seconds;
    if (!by_iterations) options.max_seconds = std::min(share, optimiser_.max_seconds - elapsed());
    const std::uint64_t share_limit = std::min(
        max_iterations_,
        sampled_.iterations + static_cast<std::uint64_t>(std::ceil(
                                  hybrid_.refine_fraction * static_cast<double>(max_iterations_))));
    optimised_ = optimisation::optimiseToGoalSet(
        *world_, start, goal->goalSet(), options,
        [&](const optimisation::OptimisationResult& so_far) {
          optimised_.iterations = so_far.iterations;  // spent() counts them from here
          if (so_far.status == optimisation::OptimisationResult::Status::kSolved &&
              so_far.length < best_cost_) {
            improved(so_far.length, so_far.path);
            optimiser_best = true;
          }
          return !ptc() && (!by_iterations || spent() < share_limit);
        });
  }

  // 2b. The optimiser's path, when it is the best, short-cut as the seeder short-cuts its own:
  // with time left on a time budget, whatever an iteration budget has left (its motion checks
  // are not iterations).
  if (optimiser_best && !ptc() && (by_iterations || elapsed() < optimiser_.max_seconds)) {
    auto geometric = sampling::geometricPath(si_, improvements_.back().path);
    // Stream 2^33: apart from the state samplers' streams and RRTConnect+S's simplifier's.
    sampling::SeededSimplifier simplifier(si_, pdef_->getGoal(),
                                          sampling::omplSeed(seed_, std::uint64_t{1} << 33));
    simplifier.shortcutPath(*geometric);
    simplifier.reduceVertices(*geometric);
    kinematics::Path path = sampling::toPath(geometric->getStates());
    shortcut_ = {elapsed(), spent(), path};
    const double length = kinematics::pathLength(path);
    if (length < best_cost_ * (1.0 - 1e-12)) improved(length, std::move(path));
  }

  // 3. The seeder again, with what is left. Its tree goes on from the best path: an RRTConnect*
  // seeder takes the optimiser's path when it is the best, so that its informed samples and
  // short-cuts work on that path rather than on its own longer one.
  if (!sampled_.path.empty() && budgetLeft()) {
    if (auto* star = dynamic_cast<sampling::RRTConnectStar*>(seeder.get());
        star != nullptr && optimiser_best && hybrid_.hand_back) {
      star->addPath(improvements_.back().path);
    }
    runSeeder(max_iterations_ - std::min(max_iterations_, optimiserIterations()), never);
    takeSolution();
  }
  final_.time = elapsed();
  final_.iterations = spent();
  if (!improvements_.empty()) final_.path = improvements_.back().path;
  pdef_->clearSolutionPaths();
  if (final_.path.empty()) return ob::PlannerStatus::TIMEOUT;
  pdef_->addSolutionPath(sampling::geometricPath(si_, final_.path), false, 0.0, getName());
  return ob::PlannerStatus::EXACT_SOLUTION;
}

}  // namespace multigoal::planners
