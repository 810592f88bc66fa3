// Success and speed of the goal-set optimiser on both tasks, with the goal sets of
// bench_planners (the N goal configurations closest to each start).
//
//   build/benchmarks/bench_optimiser [--queries Q] [--goals N] [--backends ipopt,nlopt,ceres]
//                                    [--mode discrete|continuous] [--exact 1]
//                                    [--tasks cubicle,vine] [--constraints 0|1]
//                                    [--iterations I] [--select closest|random]
//                                    [--prune 0|1] [--time SECONDS]
//                                    [--hessian banded|limited-memory] [--vias K]
//                                    [--offset K] [--order distance|cost]
//                                    [--sampled K] [--sampled-share F]
//
// Prints one row per task and backend: queries solved, starts feasible, median seconds per
// start and per query, median seconds to the first feasible result (of the solved queries),
// median iterations and cost evaluations per start, median length of the solved queries.
// --offset shifts the spread queries by K (a held-out set); --vias sets random_via_starts;
// --order cost sets cheapest_initial_first. --sampled K gives the optimiser, as its first
// starts, RRTConnect+S paths to K distinct goals of the set (sampling::pathsToDistinctGoals),
// found in the fraction F (default 0.25) of --time, which the sampling counts against (per
// query and to the first feasible result; not per start).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "multigoal/core/stopwatch.h"
#include "multigoal/optimisation/goal_set_optimiser.h"
#include "multigoal/planners/plan.h"
#include "multigoal/planners/query.h"
#include "multigoal/sampling/ompl_adapters.h"
#include "multigoal/sampling/paths_to_goals.h"
#include "multigoal/tasks/task.h"

namespace {
using namespace multigoal;

double median(std::vector<double> v) {
  if (v.empty()) return -1.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  int queries = 4;
  std::size_t offset = 0;  // shifts the spread queries: held-out sets for tuning checks
  std::size_t goals = 4;
  std::string backends = "ipopt,nlopt,ceres";
  std::string mode_name = "discrete";
  bool exact = false;  // FCL's exact distances instead of the field
  bool constraints = true;
  int iterations = optimisation::SolverOptions{}.max_iterations;
  std::string select = "closest";
  std::string task_list = "cubicle,vine";
  bool prune = optimisation::OptimiserOptions{}.prune_by_bound;
  int vias = optimisation::OptimiserOptions{}.random_via_starts;
  bool cheapest = optimisation::OptimiserOptions{}.cheapest_initial_first;
  double seconds = std::numeric_limits<double>::infinity();  // all starts of a query
  auto hessian = optimisation::SolverOptions{}.hessian;
  std::size_t sampled = 0;      // RRTConnect+S paths to distinct goals as the first starts
  double sampled_share = 0.25;  // of the time budget, for all of them together
  for (std::size_t i = 0; i + 1 < args.size(); i += 2) {
    if (args[i] == "--queries") queries = std::stoi(args[i + 1]);
    if (args[i] == "--offset") offset = static_cast<std::size_t>(std::stoul(args[i + 1]));
    if (args[i] == "--goals") goals = static_cast<std::size_t>(std::stoul(args[i + 1]));
    if (args[i] == "--backends") backends = args[i + 1];
    if (args[i] == "--mode") mode_name = args[i + 1];
    if (args[i] == "--exact") exact = args[i + 1] == "1";
    if (args[i] == "--constraints") constraints = args[i + 1] == "1";
    if (args[i] == "--iterations") iterations = std::stoi(args[i + 1]);
    if (args[i] == "--select") select = args[i + 1];
    if (args[i] == "--tasks") task_list = args[i + 1];
    if (args[i] == "--prune") prune = args[i + 1] == "1";
    if (args[i] == "--vias") vias = std::stoi(args[i + 1]);
    if (args[i] == "--order") cheapest = args[i + 1] == "cost";
    if (args[i] == "--time") seconds = std::stod(args[i + 1]);
    if (args[i] == "--sampled") sampled = static_cast<std::size_t>(std::stoi(args[i + 1]));
    if (args[i] == "--sampled-share") sampled_share = std::stod(args[i + 1]);
    if (args[i] == "--hessian") {
      hessian = args[i + 1] == "limited-memory" ? optimisation::HessianApproximation::kLimitedMemory
                                                : optimisation::HessianApproximation::kBanded;
    }
  }
  // The sampling's share of a finite budget: without one its runs would never be stopped.
  if (sampled > 1000 || (sampled > 0 && (!std::isfinite(seconds) || !(sampled_share > 0.0) ||
                                         !(sampled_share <= 1.0)))) {
    std::fprintf(stderr,
                 "bench_optimiser: --sampled K (0 to 1000) needs --time SECONDS and a "
                 "--sampled-share in (0, 1]\n");
    return 2;
  }
  const auto mode =
      optimisation::parseGoalMode(mode_name).value_or(optimisation::GoalMode::kDiscrete);
  std::printf(
      "| task | backend | mode | queries solved | starts feasible | median s per start | "
      "median s per query | median s to first feasible | median iterations per start | "
      "median evaluations per start | median length (rad) |\n"
      "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  std::stringstream list(backends);
  std::vector<std::string> names;
  for (std::string b; std::getline(list, b, ',');) names.push_back(b);
  std::stringstream task_stream(task_list);
  for (std::string task_name; std::getline(task_stream, task_name, ',');) {
    const char* name = task_name.c_str();
    const tasks::Task task = tasks::task(task_name);
    const tasks::TaskContext context = tasks::loadContext(task);
    for (const auto& backend_name : names) {
      const auto backend = optimisation::parseBackend(backend_name);
      if (!backend) continue;
      if (!optimisation::unsupportedMode(*backend, mode).empty()) continue;
      int solved = 0, feasible = 0, starts = 0;
      std::vector<double> per_start, per_query, lengths, first, iterations_per_start,
          evaluations_per_start;
      for (int i = 0; i < queries; ++i) {
        const std::size_t k =
            (static_cast<std::size_t>(i) * task.queries.size() / static_cast<std::size_t>(queries) +
             offset) %
            task.queries.size();
        // The query as `multigoal optimise --checker fcl --seed 1` prepares it.
        planners::GoalChoice choice;
        choice.select = *goalsets::parseSelection(select);
        choice.count = goalsets::GoalCount(goals);
        const planners::PreparedQuery query = planners::prepareQuery(
            task, context, k, choice, collision::CollisionWorld::Checker::kFcl);
        const auto& world = *query.world;
        const auto& set = query.goals;
        const auto& q = task.queries[k];
        optimisation::OptimiserOptions options = query.optimiser;
        options.use_distance_field = !exact;
        options.solver.use_constraints = constraints;
        options.solver.max_iterations = iterations;
        options.prune_by_bound = prune;
        options.random_via_starts = vias;
        options.cheapest_initial_first = cheapest;
        options.solver.hessian = hessian;
        double budget_seconds = seconds;
        // Sampled starts: RRTConnect+S to `sampled` distinct goals, one after another within
        // the share; their time comes out of the optimiser's budget and is counted.
        double sampling_seconds = 0.0;
        std::size_t sampled_paths = 0;
        if (sampled > 0) {
          const Stopwatch clock;
          const auto elapsed = [&clock] { return clock.seconds(); };
          // The sampling planners' checker, as `multigoal plan` sets it.
          auto sampling_world = std::make_shared<collision::CollisionWorld>(world);
          sampling_world->setChecker(collision::CollisionWorld::Checker::kSpheres);
          const auto problem = sampling::makeProblem(sampling_world, q.start, set);
          const double share = sampled_share * seconds;
          const auto paths =
              sampling::pathsToDistinctGoals(problem.si, q.start, set, sampled, 1,
                                             [&](std::size_t) { return elapsed() >= share; });
          for (const auto& p : paths) options.initial_paths.push_back(p.path);
          sampled_paths = paths.size();
          sampling_seconds = elapsed();
          budget_seconds = seconds - sampling_seconds;
        }
        // The run on the one road (the registry's optimiser, the referee); its details from the
        // optimiser's own result.
        optimisation::OptimisationResult r;
        planners::plan(query, planners::plannerId(planners::optimiserName(mode, *backend)),
                       planners::Budget::ofSeconds(std::max(1e-6, budget_seconds)), {}, &options,
                       &r);
        r.seconds += sampling_seconds;
        for (auto& point : r.progress) point.first += sampling_seconds;
        solved += r.status == optimisation::OptimisationResult::Status::kSolved ? 1 : 0;
        feasible += r.feasible_starts;
        starts += r.starts;
        per_query.push_back(r.seconds);
        per_start.push_back((r.seconds - sampling_seconds) / std::max(1, r.starts));
        iterations_per_start.push_back(static_cast<double>(r.iterations) / std::max(1, r.starts));
        evaluations_per_start.push_back(static_cast<double>(r.evaluations) / std::max(1, r.starts));
        if (r.status == optimisation::OptimisationResult::Status::kSolved) {
          lengths.push_back(r.length);
          for (const auto& [t, length] : r.progress) {
            if (std::isfinite(length)) {
              first.push_back(t);
              break;
            }
          }
        }
        std::fprintf(
            stderr,
            "%s %zu %s: %s %d/%d %.2f s length %.4f rank %d iterations %d converged %d "
            "sampled %zu in %.3f s\n",
            name, k, backend_name.c_str(),
            r.status == optimisation::OptimisationResult::Status::kSolved ? "solved" : "no",
            r.feasible_starts, r.starts, r.seconds, r.length, r.goal.rank, r.iterations,
            r.converged_starts, sampled_paths, sampling_seconds);
      }
      std::printf("| %s | %s | %s | %d/%d | %d/%d | %.3f | %.2f | %.3f | %.1f | %.1f | %.2f |\n",
                  name, backend_name.c_str(), mode_name.c_str(), solved, queries, feasible, starts,
                  median(per_start), median(per_query), median(first), median(iterations_per_start),
                  median(evaluations_per_start), median(lengths));
    }
  }
  return 0;
}
