#include "multigoal/planners/hybrid_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>

#include "multigoal/core/errors.h"
#include "multigoal/kinematics/path_length.h"
#include "multigoal/planners/registry.h"
#include "multigoal/sampling/ompl_adapters.h"
#include "multigoal/sampling/planner_factory.h"

namespace multigoal::planners {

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
}

void HybridPlanner::clear() {
  ob::Planner::clear();
  improvements_.clear();
  final_ = {};
  sampled_ = {};
  optimised_ = {};
  best_cost_ = std::numeric_limits<double>::infinity();
}

ob::PlannerStatus HybridPlanner::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  const auto* goal = dynamic_cast<const GoalSetStates*>(pdef_->getGoal().get());
  if (goal == nullptr) return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
  const ob::State* start_state = pis_.nextStart();
  if (start_state == nullptr) return ob::PlannerStatus::INVALID_START;
  const kinematics::Configuration start = toConfiguration(start_state);
  improvements_.clear();
  final_ = {};
  sampled_ = {};
  optimised_ = {};
  best_cost_ = std::numeric_limits<double>::infinity();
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
  const auto sampledPath = [&] {
    kinematics::Path path;
    if (!pdef_->hasExactSolution()) return path;
    auto* solution = pdef_->getSolutionPath()->as<ompl::geometric::PathGeometric>();
    if (goal->indexOf(solution->getStates().back()) < 0) return path;
    for (const ob::State* s : solution->getStates()) path.push_back(toConfiguration(s));
    return path;
  };
  // An improvement, recorded and then told to the problem's callback as this planner's.
  const auto outer = pdef_->getIntermediateSolutionCallback();
  const auto improved = [&](double cost, kinematics::Path path, std::uint64_t iterations) {
    best_cost_ = cost;
    improvements_.push_back({elapsed(), iterations, std::move(path)});
    sampling::reportIntermediateSolution(
        *this, outer, *sampling::geometricPath(si_, improvements_.back().path), cost);
  };
  // The seeder's path once its solve() returns (RRTConnect* adds it then), when shorter than
  // the best: an improvement not told yet.
  const auto takeSolution = [&] {
    const kinematics::Path path = sampledPath();
    if (path.empty()) return;
    const double length = kinematics::pathLength(path);
    if (length < best_cost_) improved(length, path, seederIterations());
  };
  const sampling::IntermediateSolutionScope listen(
      *pdef_,
      [&](const ob::Planner*, const std::vector<const ob::State*>& states, const ob::Cost cost) {
        if (states.empty() || !(cost.value() < best_cost_)) return;
        kinematics::Path path;
        for (const ob::State* s : states) path.push_back(toConfiguration(s));
        if (path.front() != start) std::reverse(path.begin(), path.end());  // goal first
        improved(cost.value(), std::move(path), seederIterations());
      });
  // The seeder runs until `enough` (checked only once it has a path) or the budget (iterations:
  // up to `limit`, its own count) ends, continuing its tree from any earlier solve().
  const auto found = [&] { return !improvements_.empty() || pdef_->hasExactSolution(); };
  const auto runSeeder = [&](std::uint64_t limit, const std::function<bool()>& enough) {
    if (by_iterations && own_iterations) {
      seeder->params().setParam("max_iterations", std::to_string(limit));
      seeder->solve(ptc);
      return;
    }
    seeder->solve(ob::PlannerTerminationCondition([&] {
      if (ptc() || (found() && enough())) return true;
      return by_iterations && ++evaluations > limit;
    }));
  };

  // 1. The seeder, until it has a path and has spent its share of the budget.
  const auto share_iterations = static_cast<std::uint64_t>(
      std::ceil(hybrid_.seed_fraction * static_cast<double>(max_iterations_)));
  const double share_seconds = hybrid_.seed_fraction * optimiser_.max_seconds;
  if (by_iterations && own_iterations) {
    runSeeder(share_iterations, [] { return false; });
    if (!found() && !ptc()) runSeeder(max_iterations_, [] { return false; });
  } else {
    runSeeder(max_iterations_, [&] {
      return by_iterations ? evaluations >= share_iterations : elapsed() >= share_seconds;
    });
  }
  takeSolution();
  sampled_ = {elapsed(), seederIterations(), sampledPath()};

  // 2. The optimiser from the sampled path first, then from the goals that could beat it.
  const auto optimiserIterations = [&] {
    return static_cast<std::uint64_t>(std::max(0, optimised_.iterations));
  };
  const auto spent = [&] { return seederIterations() + optimiserIterations(); };
  const auto budgetLeft = [&] {
    return !ptc() &&
           (by_iterations ? spent() < max_iterations_ : elapsed() < optimiser_.max_seconds);
  };
  if (!sampled_.path.empty() && budgetLeft()) {
    optimisation::OptimiserOptions options = optimiser_;
    options.initial_paths = {sampled_.path};
    if (hybrid_.refine_cost_weight >= 0.0) {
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
          const std::uint64_t iterations =
              sampled_.iterations + static_cast<std::uint64_t>(so_far.iterations);
          if (so_far.status == optimisation::OptimisationResult::Status::kSolved &&
              so_far.length < best_cost_) {
            improved(so_far.length, so_far.path, iterations);
          }
          return !ptc() && (!by_iterations || iterations < share_limit);
        });
  }

  // 3. The seeder again, with what is left: its tree goes on improving its own path.
  if (!sampled_.path.empty() && budgetLeft()) {
    runSeeder(max_iterations_ - std::min(max_iterations_, optimiserIterations()),
              [] { return false; });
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
