// multigoal compare / report / merge: the comparison sweep, its summary and plots.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <ostream>
#include <sstream>

#include "arguments.h"
#include "commands.h"
#include "multigoal/comparison/report.h"
#include "multigoal/comparison/sweep.h"
#include "multigoal/comparison/sweep_view.h"
#include "multigoal/core/errors.h"
#include "multigoal/core/number_parsing.h"

namespace multigoal::cli {
namespace {

// Beyond these a number is a typo, not a plan: a million shards or a thousand workers.
constexpr long long kMaxShards = 1'000'000;
constexpr long long kMaxJobs = 1024;
constexpr std::uint64_t kMaxSeeds = 1'000'000;

std::vector<std::string> splitList(const std::string& text, const std::string& option) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    if (item.empty()) throw UsageError(option + ": empty item in '" + text + "'");
    out.push_back(item);
  }
  if (out.empty()) throw UsageError(option + ": nothing given");
  return out;
}

std::vector<double> parseList(const std::string& text, const std::string& option) {
  std::vector<double> out;
  for (const auto& item : splitList(text, option)) {
    const auto v = parseDouble(item);
    if (!v || !std::isfinite(*v)) throw UsageError(option + ": '" + item + "' is not a number");
    out.push_back(*v);
  }
  return out;
}

// The option of compare that sets a SweepSpec field.
std::string optionOf(const std::string& field, bool query_list) {
  if (field == "queries") return query_list ? "--query-list" : "--queries";
  if (field == "selections") return "--select";
  if (field == "goal_counts") return "--goals";
  if (field == "task") return "task name";
  if (field == "runs") return "the sweep";
  return "--" + field;  // planners, seeds, checkpoints, jobs, shard
}

void addViewOptions(CLI::App& cmd, bool& view, std::string& view_query) {
  cmd.add_flag("--view", view,
               "Also write view.html: the 3D page of one query, each planner's median and "
               "shortest paths at the smallest and largest N (compare without it removes an "
               "earlier page once it has run new runs)");
  cmd.add_option("--view-query", view_query,
                 "The query index that page draws (default: the lowest of the sweep's)");
}

void printReport(const comparison::ReportFiles& files, const std::string& dir, std::ostream& out) {
  out << files.table << "\nwrote " << dir << "/summary.csv, summary.md, best_paths.csv, ompl/*.log";
  out << (files.plotted ? ", plots/*.png and plots/*.svg, *_figures.md\n"
                        : " (gnuplot is missing: plots/*.gp and .dat only)\n");
}

// --view: the sweep's 3D page, DIR/view.html, before the report (whose summary.md links it).
// What keeps it from being drawn is a warning and removes an earlier page (summary.md would
// link a page of other runs): the sweep's outputs stand without it. A query that is not the
// sweep's, or a task to give, is a usage error; a malformed runs file is the report's error.
void writeView(const std::string& dir, const tasks::Task* task, std::optional<std::size_t> query,
               const std::string& command, bool query_errors, std::ostream& out) {
  std::vector<std::string> warnings;
  std::string page;
  try {
    page = comparison::writeSweepView(dir, task, query, warnings);
  } catch (const InvalidArgument& e) {
    if (query_errors) throw UsageError(std::string("--view: ") + e.what());
    warnings.push_back(std::string("view.html not written: ") + e.what());
  } catch (const std::exception& e) {
    if (query_errors) throw;  // report's: its runs file is the report's error too
    warnings.push_back(std::string("view.html not written: ") + e.what());
  }
  for (const auto& w : warnings)
    std::cerr << command << ": warning: " << messageText(w, 400) << '\n';
  if (page.empty()) {
    comparison::removeSweepView(dir);
  } else {
    out << "wrote " << page << '\n';
  }
}

// --view-query: a query index of the task, and one of the sweep's queries.
std::optional<std::size_t> viewQuery(const std::string& text, const tasks::Task& task,
                                     const std::vector<std::size_t>& sweep) {
  if (text.empty()) return std::nullopt;
  const std::size_t q = parseQueryIndex(text, task.queries.size(), "--view-query");
  if (std::find(sweep.begin(), sweep.end(), q) == sweep.end()) {
    throw UsageError("--view-query: query " + text + " is not one of the sweep's queries");
  }
  return q;
}

struct CompareOptions {
  std::string task;
  std::string queries;
  std::string query_list;
  std::string planners =
      "RRTConnect*+S,optimiser-discrete,optimiser-continuous,hybrid-discrete-nlopt-auglag";
  std::string goals = "1,2,5,10,20,32,64,all";
  std::string select = "random,closest";
  std::string seeds = "1";
  std::string checkpoints;
  std::string time;
  std::string iterations;
  std::string jobs = "2";
  std::string shard = "0/1";
  std::string out;
  bool no_report = false;
  bool colliding = false;
  std::string checker = "spheres";
  bool view = false;
  std::string view_query;
};

std::vector<std::size_t> parseQueries(const CompareOptions& opt, const tasks::Task& task) {
  std::vector<std::size_t> queries;
  if (!opt.query_list.empty()) {
    for (const auto& q : splitList(opt.query_list, "--query-list")) {
      queries.push_back(parseQueryIndex(q, task.queries.size(), "--query-list"));
    }
    return queries;
  }
  std::size_t n = task.queries.size();
  if (n == 0) return queries;  // a task without queries: the spec's check says so
  if (!opt.queries.empty()) {
    const auto v = parseInteger(opt.queries);
    if (!v || *v < 1) throw UsageError("--queries: '" + opt.queries + "' is not a count >= 1");
    n = static_cast<std::size_t>(*v);
  }
  return comparison::spreadQueries(n, task.queries.size());
}

// --seeds: a list, or a range A-B.
std::vector<std::uint64_t> parseSeeds(const std::string& text) {
  std::vector<std::uint64_t> seeds;
  if (const auto dash = text.find('-'); dash != std::string::npos && dash > 0) {
    const auto a = parseSeed(text.substr(0, dash), "--seeds");
    const auto b = parseSeed(text.substr(dash + 1), "--seeds");
    if (b < a) throw UsageError("--seeds: '" + text + "' is an empty range");
    if (b - a >= kMaxSeeds) {
      throw UsageError("--seeds: '" + text + "' has more than " + std::to_string(kMaxSeeds) +
                       " seeds");
    }
    for (auto s = a; s <= b; ++s) seeds.push_back(s);
    return seeds;
  }
  for (const auto& s : splitList(text, "--seeds")) seeds.push_back(parseSeed(s, "--seeds"));
  return seeds;
}

// --time or --iterations, and the checkpoints: the library's defaults unless --checkpoints.
void parseBudget(const CompareOptions& opt, comparison::SweepSpec& spec) {
  if (!opt.time.empty() && !opt.iterations.empty()) {
    throw UsageError("--time and --iterations: give one budget");
  }
  if (!opt.iterations.empty()) {
    const auto v = parseInteger(opt.iterations);
    if (!v || *v < 1) {
      throw UsageError("--iterations: '" + opt.iterations + "' is not an integer >= 1");
    }
    spec.unit = comparison::BudgetUnit::kIterations;
    spec.checkpoints = comparison::iterationCheckpoints(static_cast<std::uint64_t>(*v));
  } else {
    spec.checkpoints =
        comparison::timeCheckpoints(opt.time.empty() ? 1.0 : parseSeconds(opt.time, "--time"));
  }
  if (!opt.checkpoints.empty()) {
    const std::vector<double> given = parseList(opt.checkpoints, "--checkpoints");
    // The last checkpoint is the budget: with --time or --iterations too, they must agree.
    const std::string budget = !opt.iterations.empty() ? "--iterations" : "--time";
    if ((!opt.time.empty() || !opt.iterations.empty()) && !given.empty() &&
        given.back() != spec.checkpoints.back()) {
      throw UsageError("--checkpoints: the last, " + formatDouble(given.back()) +
                       ", is the budget, but " + budget + " is " +
                       formatDouble(spec.checkpoints.back()) + ": give one, or make them agree");
    }
    spec.checkpoints = given;
  }
}

// --jobs J and --shard I/N.
void parseWorkers(const CompareOptions& opt, comparison::SweepSpec& spec) {
  const auto jobs = parseInteger(opt.jobs);
  if (!jobs || *jobs < 1 || *jobs > kMaxJobs) {
    throw UsageError("--jobs: '" + opt.jobs + "' is not a count from 1 to " +
                     std::to_string(kMaxJobs));
  }
  spec.jobs = static_cast<int>(*jobs);
  const auto slash = opt.shard.find('/');
  const auto i = parseInteger(opt.shard.substr(0, slash));
  const auto n =
      slash == std::string::npos ? std::nullopt : parseInteger(opt.shard.substr(slash + 1));
  if (!i || !n || *n < 1 || *i < 0 || *i >= *n || *n > kMaxShards) {
    throw UsageError("--shard: '" + opt.shard +
                     "' is not I/N with 0 <= I < N <= " + std::to_string(kMaxShards));
  }
  spec.shard = static_cast<int>(*i);
  spec.shards = static_cast<int>(*n);
}

// The sweep compare's options ask for, validated by the library (its errors named by option).
comparison::SweepSpec sweepSpec(const CompareOptions& opt, const tasks::Task& task) {
  comparison::SweepSpec spec;
  spec.task = opt.task;
  spec.queries = parseQueries(opt, task);
  spec.collision_free_goals = !opt.colliding;
  spec.checker = parseChecker(opt.checker, "--checker");
  spec.seeds = parseSeeds(opt.seeds);
  parseBudget(opt, spec);
  parseWorkers(opt, spec);
  try {
    spec.planners = comparison::parsePlanners(splitList(opt.planners, "--planners"));
    spec.goal_counts = comparison::parseGoalCounts(splitList(opt.goals, "--goals"));
    spec.selections = comparison::parseSelections(splitList(opt.select, "--select"));
    comparison::validate(spec, task);
  } catch (const comparison::SpecError& e) {
    throw UsageError(optionOf(e.field(), !opt.query_list.empty()) + ": " + e.problem());
  }
  return spec;
}

}  // namespace

Command addCompareCommand(CLI::App& app) {
  auto opt = std::make_shared<CompareOptions>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "Run a comparison sweep (resumable, shardable), then write its summary and plots");
  cmd->add_option("--task", opt->task, "Task name (cubicle, vine) or file")->required();
  cmd->add_option("--queries", opt->queries,
                  "Use Q queries spread evenly over the task (default: all)");
  cmd->add_option("--query-list", opt->query_list, "Or these query indices: 0,5,9");
  cmd->add_option("--planners", opt->planners,
                  "Comma-separated: sampling planners by name, optimiser-MODE[-BACKEND], "
                  "hybrid-MODE[-BACKEND] (MODE discrete or continuous)")
      ->capture_default_str();
  cmd->add_option("--goals", opt->goals, "Numbers of goal configurations N (or all)")
      ->capture_default_str();
  cmd->add_option("--select", opt->select, "Goal selections: random, closest")
      ->capture_default_str();
  cmd->add_option("--seeds", opt->seeds, "Seeds: a list, or 1-K")->capture_default_str();
  cmd->add_option("--time", opt->time,
                  "Budget in seconds; checkpoints 0.1, 0.2, 0.5, 1, 2, 5, 10 below it, and it");
  cmd->add_option("--iterations", opt->iterations,
                  "Budget in iterations instead (reproducible); checkpoints at 1/10, 1/4, 1/2, 1");
  cmd->add_option("--checkpoints", opt->checkpoints,
                  "Explicit checkpoints, increasing; the last is the budget");
  cmd->add_option("--jobs", opt->jobs, "Runs in parallel (each single-threaded)")
      ->capture_default_str();
  cmd->add_option("--shard", opt->shard, "I/N: run the I-th of N deterministic slices")
      ->capture_default_str();
  cmd->add_flag("--no-report", opt->no_report, "Only run; write no summary or plots");
  cmd->add_flag("--with-colliding-goals", opt->colliding,
                "Select among all goal configurations, not only the collision-free ones");
  cmd->add_option("--out", opt->out, "Directory: runs.csv, summary, plots")->required();
  cmd->add_option("--checker", opt->checker,
                  "Collision checker: spheres (SIMD, conservative) | fcl (exact)")
      ->capture_default_str();
  addViewOptions(*cmd, opt->view, opt->view_query);

  return [opt](std::ostream& out) {
    const tasks::Task task = tasks::task(opt->task);
    const comparison::SweepSpec spec = sweepSpec(*opt, task);
    if (!opt->view && !opt->view_query.empty()) throw UsageError("--view-query: needs --view");
    const auto view_query = viewQuery(opt->view_query, task, spec.queries);

    // Progress on stderr: one line redrawn on a terminal, a line per tenth otherwise.
    const bool tty = ::isatty(STDERR_FILENO) != 0;
    std::size_t last_tenth = 0;
    std::size_t ran = 0;  // runs this call ran (not found done)
    comparison::runSweep(
        spec, opt->out,
        [&](const comparison::SweepProgress& p) {
          ran = p.done;
          const std::string line = comparison::progressLine(p);
          if (tty) {
            std::cerr << '\r' << line << "\033[K" << std::flush;
          } else if (p.total > 0) {
            const std::size_t tenth = 10 * (p.skipped + p.done) / p.total;
            if (tenth > last_tenth || (p.done == 0 && last_tenth == 0 && p.seconds < 0.6)) {
              std::cerr << line << '\n';
              last_tenth = std::max(last_tenth, tenth);
            }
          }
        },
        "multigoal compare");
    if (tty) std::cerr << '\n';
    if (opt->view) {
      // By default the lowest query of this sweep (not of earlier sweeps into DIR).
      writeView(opt->out, &task,
                view_query.value_or(*std::min_element(spec.queries.begin(), spec.queries.end())),
                "multigoal compare", false, out);
    } else if (ran > 0 && comparison::removeSweepView(opt->out)) {
      std::cerr << "multigoal compare: removed " << opt->out
                << "/view.html (drawn before these runs; --view draws it again)\n";
    }
    if (opt->no_report) {
      out << "wrote " << opt->out << "/runs.csv\n";
      return static_cast<int>(kExitOk);
    }
    printReport(comparison::writeReport(opt->out), opt->out, out);
    return static_cast<int>(kExitOk);
  };
}

Command addReportCommand(CLI::App& app) {
  struct Options {
    std::string dir;
    bool view = false;
    std::string view_query;
    std::string task;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("report", "Redraw a sweep's summary and plots from its runs.csv");
  cmd->add_option("dir", opt->dir, "The sweep's directory")->required();
  addViewOptions(*cmd, opt->view, opt->view_query);
  cmd->add_option("--task", opt->task,
                  "The task whose page --view draws, as compare was given it (default: the "
                  "one task of the runs, by name)");
  return [opt](std::ostream& out) {
    if (!opt->view && !opt->view_query.empty()) throw UsageError("--view-query: needs --view");
    if (!opt->view && !opt->task.empty()) throw UsageError("--task: needs --view");
    if (opt->view) {
      std::optional<std::size_t> query;
      if (!opt->view_query.empty()) {
        const auto v = parseInteger(opt->view_query);
        if (!v || *v < 0) {
          throw UsageError("--view-query: '" + opt->view_query + "' is not a query index");
        }
        query = static_cast<std::size_t>(*v);
      }
      std::optional<tasks::Task> task;
      if (!opt->task.empty()) task = tasks::task(opt->task);
      writeView(opt->dir, task ? &*task : nullptr, query, "multigoal report", true, out);
    }
    printReport(comparison::writeReport(opt->dir), opt->dir, out);
    return static_cast<int>(kExitOk);
  };
}

Command addMergeCommand(CLI::App& app) {
  struct Options {
    std::vector<std::string> inputs;
    std::string out;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("merge", "Join the runs of sweep shards, then report");
  cmd->add_option("inputs", opt->inputs, "Shard directories")->required();
  cmd->add_option("--out", opt->out, "Directory for the merged runs.csv and its report")
      ->required();
  return [opt](std::ostream& out) {
    for (const auto& w : comparison::mergeRuns(opt->inputs, opt->out)) {
      std::cerr << "multigoal merge: warning: " << messageText(w, 4000) << '\n';
    }
    printReport(comparison::writeReport(opt->out), opt->out, out);
    return static_cast<int>(kExitOk);
  };
}

}  // namespace multigoal::cli
