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
    std::string task;
    std::string query = "0";
    std::string planner = planners::kDefaultPlanner;
    std::string goals = "32";
    std::string select = "closest";
    std::string time;
    std::string iterations;
    std::string seed = "1";
    std::string out;
    bool view = false;
    std::string checker = "spheres";
    bool colliding = false;
    SingleQuery single;  // planning without a task file: one query built from these
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("plan", "Plan one query of a task to its goal set");
  cmd->add_option("--task", opt->task,
                  "Task name (cubicle, vine) or file; or, instead, --robot, --tool, --scene, "
                  "--start and --goal-pose");
  addSingleQueryOptions(*cmd, opt->single);
  cmd->add_option("--query", opt->query, "Query index")->capture_default_str();
  cmd->add_option("--planner", opt->planner, planners::plannerHelp())->capture_default_str();
  cmd->add_option("--goals", opt->goals, "Number of goal configurations N, or 'all'")
      ->capture_default_str();
  cmd->add_option("--select", opt->select, "closest | random")->capture_default_str();
  cmd->add_option("--time", opt->time, "Planning time budget (s)");
  cmd->add_option("--iterations", opt->iterations,
                  "Iteration budget (bit-identical runs; the optimiser's: solver iterations "
                  "summed over its starts; the hybrid's: both together)");
  cmd->add_option("--seed", opt->seed,
                  "Seed of the run: with --query K the random goals and the planner are seeded "
                  "from both, as in a sweep's run of that seed")
      ->capture_default_str();
  cmd->add_flag("--with-colliding-goals", opt->colliding,
                "Choose goals from every goal configuration, not only the collision-free ones");
  cmd->add_option("--out", opt->out, "Directory for path.csv and summary.json")->required();
  cmd->add_flag("--view", opt->view, "Also write view.html there: the 3D page of the run");
  cmd->add_option("--checker", opt->checker,
                  "Collision checker: spheres (SIMD, conservative) | fcl (exact)")
      ->capture_default_str();

  return [opt](std::ostream& out) {
    const tasks::Task task = taskOrQuery(opt->task, opt->single);
    const std::size_t q = parseQueryIndex(opt->query, task.queries.size(), "--query");
    const auto id = planners::parsePlanner(opt->planner);
    if (!id) throw UsageError("--planner: " + planners::unknownPlanner(opt->planner));
    const goalsets::GoalCount count = parseGoalCount(opt->goals, "--goals");
    const auto selection = goalsets::parseSelection(opt->select);
    if (!selection || *selection == goalsets::Selection::kAll) {
      throw UsageError("--select: '" + opt->select + "' is not one of closest, random");
    }
    const planners::Budget budget = parseBudget(opt->time, opt->iterations);
    planners::GoalChoice choice;
    choice.select = *selection;
    choice.count = count;
    choice.seed = parseSeed(opt->seed, "--seed");
    choice.collision_free = !opt->colliding;
    const auto checker = parseChecker(opt->checker, "--checker");

    const tasks::TaskContext context = tasks::loadContext(task);
    const planners::PreparedQuery query = planners::prepareQuery(task, context, q, choice, checker);
    if (!query.start_problem.empty()) invalidStart(opt->single, opt->query, query.start_problem);
    requireGoals(query, opt->query, opt->colliding);
    const planners::PlanResult result = planners::plan(query, *id, budget);

    std::filesystem::create_directories(opt->out);
    const bool solved = result.solved();
    const trajectory::Waypoints w(result.path.begin(), result.path.end());
    writeRunFiles(
        opt->out, solved ? &w : nullptr,
        runSummary(task, context, q, result, query.goals.size(), opt->select, choice.seed, budget));
    writeRunView(task, context, q, opt->out, opt->view, "multigoal plan");
    // A run without a path is not a result: its line goes to stderr, stdout stays empty (exit 5).
    std::ostream& said = solved ? out : std::cerr;
    said << (solved ? "solved" : "multigoal plan: no path (" + result.reason + ")") << ": "
         << result.planner << ", " << query.goals.size() << " goals, path length "
         << (solved ? jsonNumber(result.length) : "-") << " rad, " << result.iterations
         << " iterations, " << std::setprecision(3) << result.planning_time << " s; wrote "
         << messageText(opt->out) << '\n';
    return solved ? static_cast<int>(kExitOk) : static_cast<int>(kExitNoPath);
  };
}

}  // namespace multigoal::cli
