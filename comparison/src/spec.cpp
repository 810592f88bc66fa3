#include "multigoal/comparison/spec.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "format.h"
#include "multigoal/core/errors.h"
#include "multigoal/core/number_parsing.h"
#include "multigoal/core/random.h"
#include "multigoal/planners/budget.h"
#include "multigoal/planners/query.h"
#include "multigoal/planners/registry.h"

namespace multigoal::comparison {

SpecError::SpecError(const std::string& field, const std::string& problem)
    : InvalidArgument(field + ": " + problem), field_(field), problem_(problem) {}

const char* toString(BudgetUnit unit) { return unit == BudgetUnit::kSeconds ? "s" : "iterations"; }

std::optional<BudgetUnit> parseBudgetUnit(const std::string& text) {
  if (text == "s") return BudgetUnit::kSeconds;
  if (text == "iterations") return BudgetUnit::kIterations;
  return std::nullopt;
}

std::string RunKey::id() const {
  return task + "/" + std::to_string(query) + "/" + planner + "/" + goalsets::toString(select) +
         "/" + goals.toString() + "/" + std::to_string(seed);
}

namespace {

std::string joinNumbers(const std::vector<double>& values) {
  std::string out;
  for (double v : values) out += (out.empty() ? "" : ",") + formatNumber(v);
  return out;
}

std::string notASelection(const std::string& name) {
  return "'" + name + "' is not one of random, closest" +
         (name == "all" ? " (all goals: a goal count of all)" : "");
}

}  // namespace

std::vector<planners::PlannerId> parsePlanners(const std::vector<std::string>& names) {
  std::vector<planners::PlannerId> out;
  for (const auto& name : names) {
    const auto id = planners::parsePlanner(name);
    if (!id) throw SpecError("planners", planners::unknownPlanner(name));
    out.push_back(*id);
  }
  return out;
}

std::vector<goalsets::Selection> parseSelections(const std::vector<std::string>& names) {
  std::vector<goalsets::Selection> out;
  for (const auto& name : names) {
    const auto s = goalsets::parseSelection(name);
    if (!s || *s == goalsets::Selection::kAll) throw SpecError("selections", notASelection(name));
    out.push_back(*s);
  }
  return out;
}

std::vector<GoalCount> parseGoalCounts(const std::vector<std::string>& texts) {
  std::vector<GoalCount> out;
  for (const auto& text : texts) {
    const auto n = GoalCount::parse(text);
    if (!n) throw SpecError("goal_counts", "'" + text + "' is not a count >= 1 or 'all'");
    out.push_back(*n);
  }
  return out;
}

void validate(const SweepSpec& spec, const tasks::Task& task) {
  if (spec.planners.empty()) throw SpecError("planners", "none given");
  for (const auto& p : spec.planners) {
    // A PlannerId built by hand, not by the registry, names nothing the registry makes.
    const auto known = planners::parsePlanner(p.name);
    if (!known) {
      throw SpecError("planners", planners::unknownPlanner(p.name));
    }
    if (*known != p) {
      throw SpecError("planners", "'" + p.name +
                                      "' is not the registry's planner of that name (family, "
                                      "mode or backend differ): make it with parsePlanners");
    }
  }
  if (spec.selections.empty()) throw SpecError("selections", "none given");
  for (const auto s : spec.selections) {
    if (s == goalsets::Selection::kAll) throw SpecError("selections", notASelection("all"));
  }
  if (spec.goal_counts.empty()) throw SpecError("goal_counts", "none given");
  if (spec.seeds.empty()) throw SpecError("seeds", "none given");
  if (spec.checkpoints.empty()) throw SpecError("checkpoints", "none given");
  for (std::size_t i = 0; i < spec.checkpoints.size(); ++i) {
    const double c = spec.checkpoints[i];
    if (!(c > 0.0) || !std::isfinite(c) || (i > 0 && !(c > spec.checkpoints[i - 1]))) {
      throw SpecError("checkpoints",
                      "must be positive and increasing, got " + joinNumbers(spec.checkpoints));
    }
    if (spec.unit == BudgetUnit::kSeconds && c > planners::Budget::kMaxSeconds) {
      throw SpecError("checkpoints",
                      "beyond the longest time budget, 1e6 s, got " + formatNumber(c));
    }
    if (spec.unit == BudgetUnit::kIterations && c != std::floor(c)) {
      throw SpecError("checkpoints", "iteration checkpoints must be whole, got " + formatNumber(c));
    }
  }
  if (spec.queries.empty()) throw SpecError("queries", "none given");
  std::set<std::size_t> distinct;
  for (std::size_t q : spec.queries) {
    if (q >= task.queries.size()) {
      throw SpecError("queries", "query " + std::to_string(q) + " is out of range (the task has " +
                                     std::to_string(task.queries.size()) + ")");
    }
    if (!distinct.insert(q).second) {
      throw SpecError("queries", "query " + std::to_string(q) +
                                     " is given twice (each run would be written twice)");
    }
  }
  // The run list is held whole (about 100 bytes a run): bound it before anything is written.
  const double runs =
      static_cast<double>(spec.queries.size()) * static_cast<double>(spec.planners.size()) *
      static_cast<double>(spec.selections.size()) * static_cast<double>(spec.goal_counts.size()) *
      static_cast<double>(spec.seeds.size());
  if (runs > static_cast<double>(kMaxRuns)) {
    const std::string count =
        runs < 1e18 ? std::to_string(static_cast<std::uint64_t>(runs)) : formatNumber(runs);
    throw SpecError("runs", count +
                                " runs (queries x planners x selections x N x "
                                "seeds = " +
                                std::to_string(spec.queries.size()) + " x " +
                                std::to_string(spec.planners.size()) + " x " +
                                std::to_string(spec.selections.size()) + " x " +
                                std::to_string(spec.goal_counts.size()) + " x " +
                                std::to_string(spec.seeds.size()) + "), more than the " +
                                std::to_string(kMaxRuns) + " one sweep lists");
  }
  // A value given twice would list its runs twice: the runs file would hold each run twice.
  auto once = [](const auto& values, const char* field, auto spell) {
    std::set<std::string> seen;
    for (const auto& v : values) {
      if (!seen.insert(spell(v)).second) {
        throw SpecError(field,
                        "'" + spell(v) + "' is given twice (each run would be written twice)");
      }
    }
  };
  once(spec.planners, "planners", [](const auto& p) { return p.name; });
  once(spec.selections, "selections", [](auto s) { return std::string(goalsets::toString(s)); });
  once(spec.goal_counts, "goal_counts", [](const auto& g) { return g.toString(); });
  once(spec.seeds, "seeds", [](auto s) { return std::to_string(s); });
  if (spec.jobs < 1) throw SpecError("jobs", "must be at least 1");
  if (spec.shards < 1 || spec.shard < 0 || spec.shard >= spec.shards) {
    throw SpecError("shard", std::to_string(spec.shard) + "/" + std::to_string(spec.shards) +
                                 " is not I/N with 0 <= I < N");
  }
  if (const std::string why = labelProblem(task.name); !why.empty()) {
    throw SpecError("task", why);
  }
}

std::vector<RunKey> enumerateRuns(const SweepSpec& spec, const std::string& task_name) {
  std::vector<RunKey> runs;
  std::size_t index = 0;
  for (std::size_t q : spec.queries) {
    for (const auto& planner : spec.planners) {
      for (const auto select : spec.selections) {
        for (const auto goals : spec.goal_counts) {
          for (std::uint64_t seed : spec.seeds) {
            if (index++ % static_cast<std::size_t>(spec.shards) ==
                static_cast<std::size_t>(spec.shard)) {
              runs.push_back({task_name, q, planner.name, select, goals, seed});
            }
          }
        }
      }
    }
  }
  return runs;
}

std::uint64_t runSeed(const RunKey& key) { return planners::runSeed(key.seed, key.query); }

std::string sweepDescription(const SweepSpec& spec, const std::string& task_digest,
                             const std::string& task_name) {
  return "budget: " + std::string(toString(spec.unit)) +
         "\ncheckpoints: " + joinNumbers(spec.checkpoints) +
         "\ngoals: " + (spec.collision_free_goals ? "collision-free" : "all") +
         "\nchecker: " + collision::toString(spec.checker) + "\ntask: " + task_digest +
         "\ntask name: " + task_name + "\n";
}

namespace {

std::string descriptionLine(const std::string& description, const std::string& key) {
  const std::string line = "\n" + key + ": ";
  const auto at = description.find(line);
  if (at == std::string::npos) return "";
  const auto begin = at + line.size();
  return description.substr(begin, description.find('\n', begin) - begin);
}

}  // namespace

std::string descriptionDigest(const std::string& description) {
  return descriptionLine(description, "task");
}

std::string descriptionDifference(const std::string& old, const std::string& description) {
  const std::string a = descriptionDigest(old), b = descriptionDigest(description);
  if (a != b) {
    auto shown = [](const std::string& d) {
      return d.empty() ? std::string("none, written before task digests") : messageText(d, 40);
    };
    return "runs of another task (content digest " + shown(a) + " against " + shown(b) + ")";
  }
  const std::string n = descriptionLine(old, "task name"),
                    m = descriptionLine(description, "task name");
  if (n != m) {
    return "runs of the same task under another name ('" + messageText(n, 40) + "', not '" +
           messageText(m, 40) + "': every run's key holds it)";
  }
  std::string summary = old;
  while (!summary.empty() && summary.back() == '\n') summary.pop_back();
  std::replace(summary.begin(), summary.end(), '\n', ';');
  return "a sweep with other checkpoints or goals (" + messageText(summary) + ")";
}

std::vector<double> timeCheckpoints(double seconds) {
  if (!(seconds > 0.0) || !std::isfinite(seconds)) {
    throw InvalidArgument("time budget: " + formatNumber(seconds) +
                          " is not a positive number of seconds");
  }
  std::vector<double> out;
  for (double c : {0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0}) {
    if (c < seconds) out.push_back(c);
  }
  out.push_back(seconds);
  return out;
}

std::vector<double> iterationCheckpoints(std::uint64_t iterations) {
  if (iterations == 0) throw InvalidArgument("iteration budget: 0 iterations");
  const double i = static_cast<double>(iterations);
  std::vector<double> out;
  for (double f : {0.1, 0.25, 0.5}) {
    const double c = std::ceil(f * i);
    if (c >= 1.0 && c < i && (out.empty() || c > out.back())) out.push_back(c);
  }
  out.push_back(i);
  return out;
}

std::vector<std::size_t> spreadQueries(std::size_t count, std::size_t total) {
  if (count == 0) throw InvalidArgument("queries: a count of 0");
  const std::size_t n = std::min(count, total);
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(i * total / n);
  return out;
}

}  // namespace multigoal::comparison
