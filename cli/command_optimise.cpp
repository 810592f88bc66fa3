#include <charconv>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <ostream>
#include <sstream>

#include "arguments.h"
#include "commands.h"
#include "multigoal/core/atomic_file.h"
#include "multigoal/core/errors.h"
#include "multigoal/core/number_parsing.h"
#include "multigoal/optimisation/goal_set_optimiser.h"
#include "multigoal/planners/plan.h"
#include "multigoal/planners/query.h"
#include "multigoal/planners/registry.h"
#include "multigoal/tasks/task.h"
#include "multigoal/trajectory/path_csv.h"

namespace multigoal::cli {

Command addOptimiseCommand(CLI::App& app) {
  struct Options {
    RunOptions run;
    std::string backend = "ipopt";
    std::string mode = "discrete";
    std::string time = "inf";
    bool constraints = false;
    bool exact = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "optimise", "Goal-set trajectory optimisation of one query (multi-start over the goals)");
  addRunOptions(*cmd, opt->run, "Seed of the random goal selection and the random via starts",
                "Checker of the result: spheres (SIMD, conservative) | fcl (exact)");
  cmd->add_option("--backend", opt->backend, "ipopt | nlopt | nlopt-auglag | ceres")
      ->capture_default_str();
  cmd->add_option("--mode", opt->mode, "discrete | continuous")->capture_default_str();
  cmd->add_option("--time", opt->time, "Budget for all starts (s): no start begins after it")
      ->capture_default_str();
  cmd->add_flag("--constraints", opt->constraints,
                "Clearance and segment-length constraints (default: the penalty form only)");
  cmd->add_flag("--exact-distances", opt->exact,
                "FCL's exact body distances instead of the scene's distance field");

  return [opt](std::ostream& out) {
    const auto backend = optimisation::parseBackend(opt->backend);
    if (!backend) {
      throw UsageError("--backend: '" + opt->backend +
                       "' is not one of ipopt, nlopt, nlopt-auglag, ceres");
    }
    const auto mode = optimisation::parseGoalMode(opt->mode);
    if (!mode) throw UsageError("--mode: '" + opt->mode + "' is not one of discrete, continuous");
    if (const std::string why = optimisation::unsupportedMode(*backend, *mode); !why.empty()) {
      throw UsageError("--backend " + why);
    }
    const planners::Budget budget =
        opt->time == "inf" ? planners::Budget::unbounded()  // every start runs
                           : planners::Budget::ofSeconds(parseSeconds(opt->time, "--time"));
    const PreparedRun run = prepareRun(opt->run);
    // The road `plan` takes (the registry's planner, the exact referee on every path), with the
    // optimiser's own options; its mode and backend are the planner's name.
    optimisation::OptimiserOptions options = run.query.optimiser;
    options.solver.use_constraints = opt->constraints;
    options.use_distance_field = !opt->exact;
    optimisation::OptimisationResult details;
    const planners::PlanResult result =
        planners::plan(run.query, planners::plannerId(planners::optimiserName(*mode, *backend)),
                       budget, {}, &options, &details);
    // The optimiser's own figures beside the run's.
    nlohmann::json extra = {{"cost", result.solved() ? nlohmann::json(details.cost) : nullptr},
                            {"starts", details.starts},
                            {"converged_starts", details.converged_starts},
                            {"feasible_starts", details.feasible_starts},
                            {"via_starts", details.via_starts},
                            {"stop_reason", details.stop_reason}};
    if (result.solved() && *mode == optimisation::GoalMode::kContinuous) {
      extra["nearest_goal"] = goalJson(details.nearest_goal);
      extra["nearest_goal_distance"] = details.nearest_goal_distance;
    }
    const bool solved = writeRun(opt->run, run, result, budget, extra, "multigoal optimise");
    // A run without a path is not a result: its line goes to stderr, stdout stays empty (exit 5).
    std::ostream& said = solved ? out : std::cerr;
    said << (solved ? "solved" : "multigoal optimise: no feasible result (" + result.reason + ")")
         << ": " << details.backend << " " << opt->mode << ", " << run.query.goals.size()
         << " goals, " << details.feasible_starts << "/" << details.starts
         << " starts feasible, path length " << (solved ? jsonNumber(result.length) : "-")
         << " rad, " << std::setprecision(3) << result.planning_time << " s; wrote "
         << messageText(opt->run.out) << '\n';
    return solved ? static_cast<int>(kExitOk) : static_cast<int>(kExitNoPath);
  };
}

}  // namespace multigoal::cli
