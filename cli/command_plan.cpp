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
#include "multigoal/planners/registry.h"
#include "multigoal/sampling/plan.h"
#include "multigoal/sampling/planner_factory.h"
#include "multigoal/tasks/task.h"
#include "multigoal/trajectory/path_csv.h"

namespace multigoal::cli {
Command addPlanCommand(CLI::App& app) {
  struct Options {
    std::string task;
    std::string query = "0";
    std::string planner = "RRTConnect*+S";
    std::string goals = "32";
    std::string select = "closest";
    std::string time;
    std::string iterations;
    std::string seed = "1";
    std::string out;
    bool view = false;
    std::string checker = "spheres";
    SingleQuery single;  // planning without a task file: one query built from these
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("plan", "Plan one query of a task to its goal set");
  cmd->add_option("--task", opt->task,
                  "Task name (cubicle, vine) or file; or, instead, --robot, --tool, --scene, "
                  "--start and --goal-pose");
  addSingleQueryOptions(*cmd, opt->single);
  cmd->add_option("--query", opt->query, "Query index")->capture_default_str();
  cmd->add_option("--planner", opt->planner,
                  "Planner of any family: RRTConnect*+S, BIT*, ..., optimiser-discrete, ..., "
                  "hybrid-discrete, ...")
      ->capture_default_str();
  cmd->add_option("--goals", opt->goals, "Number of goal configurations N, or 'all'")
      ->capture_default_str();
  cmd->add_option("--select", opt->select, "closest | random")->capture_default_str();
  cmd->add_option("--time", opt->time, "Planning time budget (s)");
  cmd->add_option("--iterations", opt->iterations,
                  "Iteration budget (bit-identical runs; the optimiser's: solver iterations "
                  "summed over its starts; the hybrid's: both together)");
  cmd->add_option("--seed", opt->seed, "Seed of the goal selection and the planner")
      ->capture_default_str();
  cmd->add_option("--out", opt->out, "Directory for path.csv and summary.json")->required();
  cmd->add_flag("--view", opt->view, "Also write view.html there: the 3D page of the run");
  cmd->add_option("--checker", opt->checker,
                  "Collision checker: spheres (SIMD, conservative) | fcl (exact)")
      ->capture_default_str();

  return [opt](std::ostream& out) {
    const tasks::Task task = taskOrQuery(opt->task, opt->single);
    const std::size_t q = parseQueryIndex(opt->query, task.queries.size(), "--query");
    const auto id = planners::parsePlanner(opt->planner);
    if (!id) {
      throw UsageError("--planner: " +
                       sampling::unknownPlanner(opt->planner, planners::plannerNames()));
    }
    const std::size_t count = parseGoalCount(opt->goals, "--goals");
    const auto selection = goalsets::parseSelection(opt->select);
    if (!selection || *selection == goalsets::Selection::kAll) {
      throw UsageError("--select: '" + opt->select + "' is not one of closest, random");
    }
    if (!opt->time.empty() && !opt->iterations.empty()) {
      throw UsageError("--time and --iterations: give one budget, not both");
    }
    sampling::Budget budget;
    if (!opt->iterations.empty()) {
      const auto n = parseInteger(opt->iterations);
      if (!n || *n < 1)
        throw UsageError("--iterations: '" + opt->iterations + "' is not an integer >= 1");
      budget.iterations = static_cast<std::uint64_t>(*n);
    } else if (!opt->time.empty()) {
      budget.seconds = parseSeconds(opt->time, "--time");
    }
    const std::uint64_t seed = parseSeed(opt->seed, "--seed");
    const auto checker = parseChecker(opt->checker, "--checker");

    const tasks::TaskContext context = tasks::loadContext(task);
    auto world =
        std::make_shared<collision::CollisionWorld>(tasks::collisionWorld(task, context, q));
    world->setChecker(checker);
    const auto& start = task.queries[q].start;
    if (const std::string why = collision::startProblem(*world, start); !why.empty()) {
      invalidStart(opt->single, opt->query, why);
    }
    const goalsets::GoalSet goals =
        goalsets::select(tasks::goalSet(task, context, q), *selection, count, seed, start);
    const sampling::Problem problem = sampling::makeProblem(world, start, goals);
    const sampling::PlanResult result = planners::plan(
        problem, *id, budget, seed, {}, planners::taskOptions(context, task.queries[q]));

    std::filesystem::create_directories(opt->out);
    const bool solved = result.status == sampling::PlanResult::Status::kSolved;
    const trajectory::Waypoints w(result.path.begin(), result.path.end());
    writeRunFiles(opt->out, solved ? &w : nullptr,
                  runSummary(task, context, q, result, goals.size(), opt->select, seed, budget));
    writeRunView(task, context, q, opt->out, opt->view, "multigoal plan");
    // A run without a path is not a result: its line goes to stderr, stdout stays empty (exit 5).
    std::ostream& said = solved ? out : std::cerr;
    said << (solved ? "solved" : "multigoal plan: no path (" + result.reason + ")") << ": "
         << result.planner << ", " << goals.size() << " goals, path length "
         << (solved ? jsonNumber(result.length) : "-") << " rad, " << result.iterations
         << " iterations, " << std::setprecision(3) << result.planning_time << " s; wrote "
         << messageText(opt->out) << '\n';
    return solved ? static_cast<int>(kExitOk) : static_cast<int>(kExitNoPath);
  };
}

}  // namespace multigoal::cli
