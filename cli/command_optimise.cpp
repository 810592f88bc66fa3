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
    std::string task;
    std::string query = "0";
    std::string backend = "ipopt";
    std::string mode = "discrete";
    std::string goals = "32";
    std::string select = "closest";
    std::string seed = "1";
    std::string out;
    bool view = false;
    std::string time = "inf";
    bool constraints = false;
    bool exact = false;
    std::string checker = "spheres";
    bool colliding = false;
    SingleQuery single;  // optimising without a task file: one query built from these
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "optimise", "Goal-set trajectory optimisation of one query (multi-start over the goals)");
  cmd->add_option("--task", opt->task,
                  "Task name (cubicle, vine) or file; or, instead, --robot, --tool, --scene, "
                  "--start and --goal-pose");
  addSingleQueryOptions(*cmd, opt->single);
  cmd->add_option("--query", opt->query, "Query index")->capture_default_str();
  cmd->add_option("--backend", opt->backend, "ipopt | nlopt | nlopt-auglag | ceres")
      ->capture_default_str();
  cmd->add_option("--mode", opt->mode, "discrete | continuous")->capture_default_str();
  cmd->add_option("--goals", opt->goals, "Number of goal configurations N, or 'all'")
      ->capture_default_str();
  cmd->add_option("--select", opt->select, "closest | random")->capture_default_str();
  cmd->add_option("--seed", opt->seed,
                  "Seed of the random goal selection and the random via starts")
      ->capture_default_str();
  cmd->add_option("--out", opt->out, "Directory for path.csv and summary.json")->required();
  cmd->add_flag("--view", opt->view, "Also write view.html there: the 3D page of the run");
  cmd->add_option("--time", opt->time, "Budget for all starts (s): no start begins after it")
      ->capture_default_str();
  cmd->add_flag("--constraints", opt->constraints,
                "Clearance and segment-length constraints (default: the penalty form only)");
  cmd->add_flag("--exact-distances", opt->exact,
                "FCL's exact body distances instead of the scene's distance field");
  cmd->add_option("--checker", opt->checker,
                  "Checker of the result: spheres (SIMD, conservative) | fcl (exact)")
      ->capture_default_str();
  cmd->add_flag("--with-colliding-goals", opt->colliding,
                "Choose goals from every goal configuration, not only the collision-free ones");

  return [opt](std::ostream& out) {
    const tasks::Task task = taskOrQuery(opt->task, opt->single);
    const std::size_t q = parseQueryIndex(opt->query, task.queries.size(), "--query");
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
    const goalsets::GoalCount count = parseGoalCount(opt->goals, "--goals");
    const auto selection = goalsets::parseSelection(opt->select);
    if (!selection || *selection == goalsets::Selection::kAll) {
      throw UsageError("--select: '" + opt->select + "' is not one of closest, random");
    }
    planners::GoalChoice choice;
    choice.select = *selection;
    choice.count = count;
    choice.seed = parseSeed(opt->seed, "--seed");
    choice.collision_free = !opt->colliding;
    const planners::Budget budget =
        opt->time == "inf" ? planners::Budget::unbounded()  // every start runs
                           : planners::Budget::ofSeconds(parseSeconds(opt->time, "--time"));

    const auto checker = parseChecker(opt->checker, "--checker");
    const tasks::TaskContext context = tasks::loadContext(task);
    const planners::PreparedQuery query = planners::prepareQuery(task, context, q, choice, checker);
    if (!query.start_problem.empty()) invalidStart(opt->single, opt->query, query.start_problem);
    requireGoals(query, opt->query, opt->colliding);
    // The road `plan` takes (the registry's planner, the exact referee on every path), with the
    // optimiser's own options; its mode and backend are the planner's name.
    optimisation::OptimiserOptions options = query.optimiser;
    options.solver.use_constraints = opt->constraints;
    options.use_distance_field = !opt->exact;
    optimisation::OptimisationResult details;
    const planners::PlanResult result =
        planners::plan(query, planners::plannerId(planners::optimiserName(*mode, *backend)), budget,
                       {}, &options, &details);

    std::filesystem::create_directories(opt->out);
    const bool solved = result.solved();
    const trajectory::Waypoints w(result.path.begin(), result.path.end());
    nlohmann::json summary =
        runSummary(task, context, q, result, query.goals.size(), opt->select, choice.seed, budget);
    // The optimiser's own figures beside the run's.
    summary["cost"] = solved ? nlohmann::json(details.cost) : nullptr;
    summary["starts"] = details.starts;
    summary["converged_starts"] = details.converged_starts;
    summary["feasible_starts"] = details.feasible_starts;
    summary["via_starts"] = details.via_starts;
    summary["stop_reason"] = details.stop_reason;
    if (solved && *mode == optimisation::GoalMode::kContinuous) {
      summary["nearest_goal"] = goalJson(details.nearest_goal);
      summary["nearest_goal_distance"] = details.nearest_goal_distance;
    }
    writeRunFiles(opt->out, solved ? &w : nullptr, summary);
    writeRunView(task, context, q, opt->out, opt->view, "multigoal optimise");
    // A run without a path is not a result: its line goes to stderr, stdout stays empty (exit 5).
    std::ostream& said = solved ? out : std::cerr;
    said << (solved ? "solved" : "multigoal optimise: no feasible result (" + result.reason + ")")
         << ": " << details.backend << " " << opt->mode << ", " << query.goals.size() << " goals, "
         << details.feasible_starts << "/" << details.starts << " starts feasible, path length "
         << (solved ? jsonNumber(result.length) : "-") << " rad, " << std::setprecision(3)
         << result.planning_time << " s; wrote " << messageText(opt->out) << '\n';
    return solved ? static_cast<int>(kExitOk) : static_cast<int>(kExitNoPath);
  };
}

}  // namespace multigoal::cli
