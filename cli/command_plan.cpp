#include <charconv>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <ostream>
#include <sstream>

#include "arguments.h"
#include "commands.h"
#include "multigoal/core/atomic_file.h"
#include "multigoal/core/errors.h"
#include "multigoal/core/number_parsing.h"
#include "multigoal/planners/plan.h"
#include "multigoal/planners/query.h"
#include "multigoal/planners/registry.h"
#include "multigoal/tasks/task.h"
#include "multigoal/trajectory/path_csv.h"

namespace multigoal::cli {
Command addPlanCommand(CLI::App& app) {
  struct Options {
    RunOptions run;
    std::string planner = planners::kDefaultPlanner;
    std::string time;
    std::string iterations;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("plan", "Plan one query of a task to its goal set");
  addRunOptions(*cmd, opt->run,
                "Seed of the run: with --query K the random goals and the planner are seeded "
                "from both, as in a sweep's run of that seed",
                "Collision checker: spheres (SIMD, conservative) | fcl (exact)");
  cmd->add_option("--planner", opt->planner, planners::plannerHelp())->capture_default_str();
  cmd->add_option("--time", opt->time,
                  "Planning time budget (s; default 1, or a --request's allowed_planning_time)");
  cmd->add_option("--iterations", opt->iterations,
                  "Iteration budget (bit-identical runs; the optimiser's: solver iterations "
                  "summed over its starts; the hybrid's: both together)");

  return [opt](std::ostream& out) {
    const auto id = planners::parsePlanner(opt->planner);
    if (!id) throw UsageError("--planner: " + planners::unknownPlanner(opt->planner));
    planners::Budget budget = parseBudget(opt->time, opt->iterations);
    const PreparedRun run = prepareRun(opt->run);
    // A request's allowed_planning_time is the budget where no option gives one.
    std::string budget_source = opt->time.empty() && opt->iterations.empty() ? "default" : "option";
    if (budget_source == "default" && run.request && run.request->allowed_planning_time > 0.0) {
      budget = planners::Budget::ofSeconds(run.request->allowed_planning_time);
      budget_source = "request";
    }
    const planners::PlanResult result = planners::plan(run.query, *id, budget);
    const bool solved = writeRun(opt->run, run, result, budget, {{"budget_source", budget_source}},
                                 "multigoal plan");
    // A run without a path is not a result: its line goes to stderr, stdout stays empty (exit 5).
    std::ostream& said = solved ? out : std::cerr;
    said << (solved ? "solved" : "multigoal plan: no path (" + result.reason + ")") << ": "
         << result.planner << ", " << run.query.goals.size() << " goals, path length "
         << (solved ? jsonNumber(result.length) : "-") << " rad, " << result.iterations
         << " iterations, " << std::setprecision(3) << result.planning_time << " s"
         << (budget_source == "request"
                 ? " (the request's allowed_planning_time, " + jsonNumber(budget.seconds()) + " s)"
                 : std::string())
         << "; wrote " << messageText(opt->run.out) << '\n';
    return solved ? static_cast<int>(kExitOk) : static_cast<int>(kExitNoPath);
  };
}

}  // namespace multigoal::cli
