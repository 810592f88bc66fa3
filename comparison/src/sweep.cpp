#include "multigoal/comparison/sweep.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "format.h"
#include "multigoal/collision/path_referee.h"
#include "multigoal/core/atomic_file.h"
#include "multigoal/core/directory_lock.h"
#include "multigoal/core/errors.h"
#include "multigoal/core/number_parsing.h"
#include "multigoal/optimisation/goal_set_optimiser.h"
#include "multigoal/sampling/plan.h"
#include "multigoal/sampling/planner_factory.h"
#include "multigoal/trajectory/path.h"
#include "multigoal/trajectory/time_optimal.h"

namespace multigoal::comparison {
namespace fs = std::filesystem;

std::string RunKey::id() const {
  return task + "/" + std::to_string(query) + "/" + planner + "/" + select + "/" + goals + "/" +
         std::to_string(seed);
}

namespace {

struct OptimiserName {
  optimisation::GoalMode mode;
  optimisation::Backend backend;
};

// optimiser-MODE[-BACKEND]
std::optional<OptimiserName> parseOptimiserName(const std::string& name) {
  const std::string prefix = "optimiser-";
  if (name.rfind(prefix, 0) != 0) return std::nullopt;
  std::string rest = name.substr(prefix.size());
  std::string backend = "ipopt";
  if (const auto dash = rest.find('-'); dash != std::string::npos) {
    backend = rest.substr(dash + 1);
    rest = rest.substr(0, dash);
  }
  const auto mode = optimisation::parseGoalMode(rest);
  const auto b = optimisation::parseBackend(backend);
  if (!mode || !b) return std::nullopt;
  if (*b == optimisation::Backend::kCeres && *mode == optimisation::GoalMode::kContinuous) {
    return std::nullopt;
  }
  return OptimiserName{*mode, *b};
}

std::string joinNumbers(const std::vector<double>& values) {
  std::string out;
  for (double v : values) out += (out.empty() ? "" : ",") + formatNumber(v);
  return out;
}

// The time-optimal duration of a path at the robot's limits; 0 for a path that does not move.
double executionTime(const std::vector<kinematics::Configuration>& path,
                     const kinematics::UrModel& model) {
  trajectory::Waypoints w;
  for (const auto& q : path) w.emplace_back(q);
  w = trajectory::removeRepeatedWaypoints(w);
  if (w.size() < 2) return 0.0;
  return trajectory::TimeOptimalTrajectory(w, model.max_velocity, model.max_acceleration)
      .duration();
}

// The seed of a run's random choices (the random goal subset, the planner's samples): the
// sweep's seed mixed with the query index (SplitMix64's finaliser), so that queries draw
// independently; with the sweep's seed alone every query would draw the goal at the same
// place in its list.
std::uint64_t runSeed(const RunKey& key) {
  std::uint64_t z = key.seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(key.query) + 1;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// One checkpoint's view of a run: its best path then.
struct Snapshot {
  double time = 0.0;
  std::uint64_t iterations = 0;
  std::vector<kinematics::Configuration> path;
};

}  // namespace

void validate(const SweepSpec& spec, const tasks::Task& task) {
  if (spec.planners.empty()) throw InvalidArgument("--planners: none given");
  for (const auto& p : spec.planners) {
    if (!isSamplingPlanner(p) && !parseOptimiserName(p)) {
      std::string known;
      for (const auto& n : sampling::plannerNames()) known += n + ", ";
      throw InvalidArgument("--planners: unknown planner '" + p + "' (known: " + known +
                            "optimiser-discrete, optimiser-continuous, optimiser-MODE-BACKEND)");
    }
    if (p.find(',') != std::string::npos) throw InvalidArgument("--planners: ',' in '" + p + "'");
  }
  if (spec.selections.empty()) throw InvalidArgument("--select: none given");
  for (const auto& s : spec.selections) {
    if (s != "random" && s != "closest") {
      throw InvalidArgument("--select: '" + s + "' is not one of random, closest");
    }
  }
  if (spec.goal_counts.empty()) throw InvalidArgument("--goals: none given");
  for (const auto& n : spec.goal_counts) {
    const auto v = parseInteger(n);
    if (n != "all" && (!v || *v < 1)) {
      throw InvalidArgument("--goals: '" + n + "' is not a count >= 1 or 'all'");
    }
  }
  if (spec.seeds.empty()) throw InvalidArgument("--seeds: none given");
  if (spec.checkpoints.empty()) throw InvalidArgument("--checkpoints: none given");
  for (std::size_t i = 0; i < spec.checkpoints.size(); ++i) {
    const double c = spec.checkpoints[i];
    if (!(c > 0.0) || !std::isfinite(c) || (i > 0 && !(c > spec.checkpoints[i - 1]))) {
      throw InvalidArgument("--checkpoints: must be positive and increasing, got " +
                            joinNumbers(spec.checkpoints));
    }
    if (spec.by_iterations && c != std::floor(c)) {
      throw InvalidArgument("--checkpoints: iteration checkpoints must be whole, got " +
                            formatNumber(c));
    }
  }
  if (spec.queries.empty()) throw InvalidArgument("--queries: none given");
  std::set<std::size_t> distinct;
  for (std::size_t q : spec.queries) {
    if (q >= task.queries.size()) {
      throw InvalidArgument("--queries: query " + std::to_string(q) +
                            " is out of range (the task has " +
                            std::to_string(task.queries.size()) + ")");
    }
    if (!distinct.insert(q).second) {
      throw InvalidArgument("--query-list: query " + std::to_string(q) +
                            " is given twice (each run would be written twice)");
    }
  }
  if (spec.jobs < 1) throw InvalidArgument("--jobs: must be at least 1");
  if (spec.shards < 1 || spec.shard < 0 || spec.shard >= spec.shards) {
    throw InvalidArgument("--shard: " + std::to_string(spec.shard) + "/" +
                          std::to_string(spec.shards) + " is not I/N with 0 <= I < N");
  }
  if (const std::string why = labelProblem(task.name); !why.empty()) {
    throw InvalidArgument("task name: " + why);
  }
}

std::vector<RunKey> enumerateRuns(const SweepSpec& spec, const std::string& task_name) {
  std::vector<RunKey> runs;
  std::size_t index = 0;
  for (std::size_t q : spec.queries) {
    for (const auto& planner : spec.planners) {
      for (const auto& select : spec.selections) {
        for (const auto& goals : spec.goal_counts) {
          for (std::uint64_t seed : spec.seeds) {
            if (index++ % static_cast<std::size_t>(spec.shards) ==
                static_cast<std::size_t>(spec.shard)) {
              runs.push_back({task_name, q, planner, select, goals, seed});
            }
          }
        }
      }
    }
  }
  return runs;
}

std::vector<Row> executeRun(const RunKey& key, const SweepSpec& spec, const LoadedTask& loaded) {
  const tasks::Task& task = loaded.task;
  const auto& query = task.queries.at(key.query);
  auto world = std::make_shared<collision::CollisionWorld>(
      tasks::collisionWorld(task, loaded.context, key.query));
  world->setChecker(spec.checker);
  const goalsets::GoalSet computed = tasks::goalSet(task, loaded.context, key.query);
  std::vector<goalsets::GoalConfiguration> pool;
  for (const auto& g : computed) {
    if (!spec.collision_free_goals || world->isValid(g.q)) pool.push_back(g);
  }
  const goalsets::GoalSet all(pool, computed.flangePoses());
  const goalsets::GoalSet ranked = all.rankedFrom(query.start);
  const std::size_t n =
      key.goals == "all" ? all.size() : static_cast<std::size_t>(*goalsNumber(key.goals));
  const auto selection = *goalsets::parseSelection(key.select);
  const std::uint64_t seed = runSeed(key);
  const goalsets::GoalSet goals = goalsets::select(all, selection, n, seed, query.start);
  const double budget = spec.checkpoints.back();
  auto nearest = [&](const goalsets::GoalSet& set) {
    return set.empty() ? 0.0 : (set[set.nearest(query.start)].q - query.start).norm();
  };
  const double lower_bound = nearest(goals), lower_bound_all = nearest(all);

  std::vector<Snapshot> snapshots;  // one per checkpoint
  int rejections = 0;               // paths the exact referee refused
  double first = -1.0;
  if (goals.empty()) {
    // No collision-free goal configuration: the run fails without planning.
    for (std::size_t c = 0; c < spec.checkpoints.size(); ++c) snapshots.emplace_back();
  } else if (isSamplingPlanner(key.planner)) {
    sampling::Budget b;
    if (spec.by_iterations) {
      b.iterations = static_cast<std::uint64_t>(budget);
    } else {
      b.seconds = budget;
    }
    const sampling::Problem problem = sampling::makeProblem(world, query.start, goals);
    const sampling::PlanResult r = sampling::plan(problem, key.planner, b, seed, spec.checkpoints);
    first = r.time_to_first_solution;
    rejections = r.referee_rejections;
    for (const auto& s : r.snapshots) snapshots.push_back({s.time, s.iterations, s.path});
  } else {
    const OptimiserName name = *parseOptimiserName(key.planner);
    optimisation::OptimiserOptions options;
    options.backend = name.backend;
    options.mode = name.mode;
    options.setTool(loaded.context.tool);
    if (query.has_region) options.free_axis_W = query.region.free_axis_W;
    if (!spec.by_iterations) options.max_seconds = budget;
    // The result after each start: (time, summed solver iterations, best path).
    std::vector<Snapshot> starts;
    const auto r = optimisation::optimiseToGoalSet(
        *world, query.start, goals, options, [&](const optimisation::OptimisationResult& so_far) {
          Snapshot s;
          s.time = so_far.progress.empty() ? 0.0 : so_far.progress.back().first;
          s.iterations = static_cast<std::uint64_t>(so_far.iterations);
          if (so_far.status == optimisation::OptimisationResult::Status::kSolved) {
            s.path = so_far.path;
            if (first < 0.0) first = s.time;
          }
          starts.push_back(std::move(s));
          return !spec.by_iterations || static_cast<double>(so_far.iterations) < budget;
        });
    // At each checkpoint the best result of the starts finished by then; at the last, the
    // optimiser's result when it returned (its last start may end just past the budget).
    for (std::size_t c = 0; c < spec.checkpoints.size(); ++c) {
      const double at = spec.checkpoints[c];
      Snapshot s;
      if (c + 1 == spec.checkpoints.size()) {
        s.time = r.seconds;
        s.iterations = static_cast<std::uint64_t>(r.iterations);
        if (r.status == optimisation::OptimisationResult::Status::kSolved) s.path = r.path;
      } else {
        for (const auto& st : starts) {
          const double when = spec.by_iterations ? static_cast<double>(st.iterations) : st.time;
          if (when > at) break;
          s = st;
        }
        if (!spec.by_iterations) s.time = std::max(s.time, std::min(at, r.seconds));
      }
      snapshots.push_back(std::move(s));
    }
    // The exact referee, as sampling::plan applies it to its paths: a rejected path is no path.
    const collision::PathReferee referee(*world);
    std::vector<kinematics::Configuration> checked;
    bool rejected = false;
    for (Snapshot& s : snapshots) {
      if (s.path.empty()) continue;
      if (s.path != checked) {
        checked = s.path;
        rejected = !referee.reject(s.path).empty();
        rejections += rejected ? 1 : 0;
      }
      if (rejected) s.path.clear();
    }
  }
  if (rejections > 0) {
    // A checker let a path through that FCL's exact re-check refuses: a bug, shown at once.
    std::fprintf(stderr,
                 "\nmultigoal compare: %d path(s) of run %s rejected by the exact re-check\n",
                 rejections, key.id().c_str());
  }

  std::vector<Row> rows;
  const std::vector<kinematics::Configuration>* previous = nullptr;
  double previous_time = 0.0;
  for (std::size_t c = 0; c < spec.checkpoints.size() && c < snapshots.size(); ++c) {
    const Snapshot& s = snapshots[c];
    Row row;
    row.key = key;
    row.goal_count = goals.size();
    row.lower_bound = lower_bound;
    row.lower_bound_all = lower_bound_all;
    row.budget = spec.by_iterations ? "iterations" : "s";
    row.checkpoint = spec.checkpoints[c];
    row.iterations = s.iterations;
    row.elapsed = s.time;
    row.solved = !s.path.empty();
    if (row.solved) {
      for (std::size_t i = 1; i < s.path.size(); ++i) {
        row.path_length += (s.path[i] - s.path[i - 1]).norm();
      }
      if (previous == nullptr || *previous != s.path) {
        previous_time = executionTime(s.path, loaded.context.model);
        previous = &s.path;
      }
      row.execution_time = previous_time;
      row.goal_rank = ranked[ranked.nearest(s.path.back())].rank;
      row.time_to_first = first;
    }
    rows.push_back(row);
  }
  return rows;
}

namespace {

std::string sweepDescription(const SweepSpec& spec) {
  return "budget: " + std::string(spec.by_iterations ? "iterations" : "s") +
         "\ncheckpoints: " + joinNumbers(spec.checkpoints) +
         "\ngoals: " + (spec.collision_free_goals ? "collision-free" : "all") + "\nchecker: " +
         (spec.checker == collision::CollisionWorld::Checker::kSpheres ? "spheres" : "fcl") + "\n";
}

// Rows grouped by run, in file order; a run is complete with one row per checkpoint.
struct RunsFile {
  std::vector<std::string> order;
  std::map<std::string, std::vector<Row>> runs;
  bool torn = false;  // a partial last line or an incomplete run was found
};

RunsFile readRunsFile(const std::string& path, std::size_t checkpoints) {
  RunsFile f;
  std::ifstream in(path, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!text.empty() && text.back() != '\n') {
    text.erase(text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1);
    f.torn = true;
  }
  std::istringstream lines(text);
  std::string line;
  int number = 0;
  while (std::getline(lines, line)) {
    ++number;
    if (number == 1) {
      if (line != csvHeader()) {
        throw DataError(path + ":1: not a runs file (header '" + line + "')");
      }
      continue;
    }
    Row row = parseRow(line, path + ":" + std::to_string(number));
    const std::string id = row.key.id();
    auto& rows = f.runs[id];
    if (rows.empty()) f.order.push_back(id);
    for (const Row& earlier : rows) {
      if (earlier.checkpoint == row.checkpoint) {
        throw DataError(path + ":" + std::to_string(number) + ": run " + id + " at checkpoint " +
                        formatNumber(row.checkpoint) + " is there twice (a run counted twice)");
      }
    }
    rows.push_back(std::move(row));
  }
  if (number == 0) f.torn = true;  // empty, or a torn header: rewritten with the header
  for (auto it = f.order.begin(); it != f.order.end();) {
    if (f.runs[*it].size() != checkpoints) {
      f.torn = true;
      f.runs.erase(*it);
      it = f.order.erase(it);
    } else {
      ++it;
    }
  }
  return f;
}

void writeAll(int fd, const std::string& text, const std::string& path) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error(path + ": write failed: " + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace

std::string progressLine(const SweepProgress& p) {
  const std::size_t todo = p.total - p.skipped;
  const double rate = p.seconds > 0.0 ? static_cast<double>(p.done) / p.seconds : 0.0;
  constexpr int kWidth = 30;
  const double fraction =
      p.total == 0 ? 1.0 : static_cast<double>(p.skipped + p.done) / static_cast<double>(p.total);
  const int filled = static_cast<int>(fraction * kWidth);
  std::string bar = "[" + std::string(static_cast<std::size_t>(filled), '#') +
                    std::string(static_cast<std::size_t>(kWidth - filled), '.') + "] ";
  std::ostringstream s;
  s << bar << (p.skipped + p.done) << "/" << p.total << " runs";
  if (p.skipped > 0) s << " (" << p.skipped << " from before)";
  char rate_text[32];
  std::snprintf(rate_text, sizeof rate_text, "%.2f", rate);
  s << ", " << rate_text << " runs/s";
  if (rate > 0.0 && p.done < todo) {
    const auto left = static_cast<long long>(static_cast<double>(todo - p.done) / rate);
    s << ", about " << left / 60 << "m" << (left % 60 < 10 ? "0" : "") << left % 60 << "s left";
  }
  return s.str();
}

void runSweep(const SweepSpec& spec, const std::string& dir,
              const std::function<void(const SweepProgress&)>& report) {
  LoadedTask loaded{tasks::task(spec.task), {}};
  loaded.context = tasks::loadContext(loaded.task);
  tasks::validateStarts(loaded.task, loaded.context);
  validate(spec, loaded.task);
  fs::create_directories(dir);
  const DirectoryLock lock(dir);  // one sweep per directory: no row lost or counted twice

  // The sweep's budget and checkpoints are fixed for a directory.
  const std::string description_path = (fs::path(dir) / "sweep.txt").string();
  const std::string description = sweepDescription(spec);
  if (fs::exists(description_path)) {
    std::ifstream in(description_path);
    const std::string old((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (old != description) {
      std::string summary = old;
      while (!summary.empty() && summary.back() == '\n') summary.pop_back();
      std::replace(summary.begin(), summary.end(), '\n', ';');
      throw DataError(description_path +
                      ": this directory holds a sweep with other checkpoints or goals (" + summary +
                      "); use another --out");
    }
  } else {
    // Rows without their description cannot be told apart from another sweep's.
    const fs::path orphan = fs::path(dir) / "runs.csv";
    if (fs::exists(orphan) && fs::file_size(orphan) > 0) {
      throw DataError(orphan.string() +
                      ": no sweep.txt beside it, so its budget and checkpoints are unknown; "
                      "use another --out, or restore sweep.txt");
    }
    AtomicFile f(description_path);
    f.stream() << description;
    f.commit();
  }

  const std::string runs_path = (fs::path(dir) / "runs.csv").string();
  std::set<std::string> done_ids;
  if (fs::exists(runs_path)) {
    const RunsFile existing = readRunsFile(runs_path, spec.checkpoints.size());
    for (const auto& id : existing.order) done_ids.insert(id);
    if (existing.torn) {
      // Keep the complete runs only, replacing the file in one rename.
      AtomicFile f(runs_path);
      f.stream() << csvHeader() << '\n';
      for (const auto& id : existing.order) {
        for (const Row& row : existing.runs.at(id)) f.stream() << formatRow(row) << '\n';
      }
      f.commit();
    }
  } else {
    AtomicFile f(runs_path);
    f.stream() << csvHeader() << '\n';
    f.commit();
  }

  const std::vector<RunKey> all = enumerateRuns(spec, loaded.task.name);
  std::vector<RunKey> todo;
  for (const auto& k : all) {
    if (!done_ids.count(k.id())) todo.push_back(k);
  }
  SweepProgress progress;
  progress.total = all.size();
  progress.skipped = all.size() - todo.size();

  // A pool of worker processes, one run each: Debian's sequential MUMPS (under Ipopt) keeps
  // global state, so two optimiser runs cannot share a process; a process per run also keeps
  // one run's crash from taking the sweep with it. Children die with the parent.
  const int fd = ::open(runs_path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error(runs_path + ": cannot open: " + std::strerror(errno));
  const auto begin = std::chrono::steady_clock::now();
  std::map<pid_t, std::size_t> running;  // pid -> index into todo
  std::size_t next = 0;
  std::string failure;
  auto last_report = begin - std::chrono::seconds(1);
  auto update = [&](bool force) {
    const auto now = std::chrono::steady_clock::now();
    if (!force && now - last_report < std::chrono::milliseconds(500)) return;
    last_report = now;
    progress.seconds = std::chrono::duration<double>(now - begin).count();
    if (report) report(progress);
  };
  while ((next < todo.size() && failure.empty()) || !running.empty()) {
    while (failure.empty() && next < todo.size() &&
           running.size() < static_cast<std::size_t>(spec.jobs)) {
      const pid_t parent = ::getpid();
      const pid_t pid = ::fork();
      if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
      if (pid == 0) {
        ::prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (::getppid() != parent) ::_exit(3);  // the parent died before prctl
        int code = 0;
        try {
          std::string text;
          for (const Row& row : executeRun(todo[next], spec, loaded)) text += formatRow(row) + "\n";
          ::flock(fd, LOCK_EX);
          writeAll(fd, text, runs_path);  // one write per run: a run is in the file or not
          ::flock(fd, LOCK_UN);
        } catch (const std::exception& e) {
          const std::string line =
              "multigoal compare: run " + todo[next].id() + ": " + e.what() + "\n";
          (void)!::write(STDERR_FILENO, line.data(), line.size());
          code = 1;
        }
        ::_exit(code);
      }
      running[pid] = next++;
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid > 0 && running.count(pid)) {
      const std::size_t i = running[pid];
      running.erase(pid);
      if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
        ++progress.done;
      } else if (failure.empty()) {
        failure = "run " + todo[i].id() +
                  (WIFSIGNALED(status) ? " was killed by signal " + std::to_string(WTERMSIG(status))
                                       : " failed (see above)");
      }
      update(true);
      continue;
    }
    update(false);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ::close(fd);
  update(true);
  if (!failure.empty()) throw std::runtime_error(failure);
}

void mergeRuns(const std::vector<std::string>& inputs, const std::string& dir) {
  if (inputs.empty()) throw InvalidArgument("merge: no inputs");
  std::string description, first_input;
  std::vector<std::string> order;
  std::map<std::string, std::vector<Row>> runs;
  std::map<std::string, std::string> source;  // run id -> the input it came from
  for (const auto& input : inputs) {
    // A shard is a sweep directory or its runs.csv; anything else (a mistyped directory, whose
    // parent may well be a sweep) is an error, not the parent.
    const fs::path given(input);
    fs::path in;
    if (fs::is_directory(given)) {
      in = given;
    } else if (given.filename() == "runs.csv" && fs::is_regular_file(given)) {
      in = given.parent_path().empty() ? fs::path(".") : given.parent_path();
    } else {
      throw DataError(input + ": not a sweep directory or its runs.csv");
    }
    const std::string d_path = (in / "sweep.txt").string();
    std::ifstream d(d_path);
    if (!d) throw DataError(d_path + ": missing (not a sweep directory)");
    const std::string text((std::istreambuf_iterator<char>(d)), std::istreambuf_iterator<char>());
    if (description.empty()) {
      description = text;
      first_input = input;
    } else if (text != description) {
      throw DataError(d_path + ": another sweep than " + first_input +
                      "'s (its sweep.txt differs)");
    }
    const std::string runs_path = (in / "runs.csv").string();
    if (!fs::is_regular_file(runs_path)) throw DataError(runs_path + ": missing (no runs yet)");
    const std::size_t checkpoints =
        static_cast<std::size_t>(std::count(text.begin(), text.end(), ',')) + 1;
    const RunsFile f = readRunsFile(runs_path, checkpoints);
    for (const auto& id : f.order) {
      const std::vector<Row>& rows = f.runs.at(id);
      if (const auto seen = runs.find(id); seen != runs.end()) {
        // The same run in two shards (overlapping shards, or a rerun): it must agree to the bit.
        std::string a, b;
        for (const Row& row : seen->second) a += formatRow(row) + "\n";
        for (const Row& row : rows) b += formatRow(row) + "\n";
        if (a != b) {
          throw DataError(runs_path + ": run " + id + " differs from the same run in " +
                          source.at(id));
        }
        continue;
      }
      order.push_back(id);
      runs[id] = rows;
      source[id] = runs_path;
    }
  }
  fs::create_directories(dir);
  const DirectoryLock lock(dir);
  AtomicFile d((fs::path(dir) / "sweep.txt").string());
  d.stream() << description;
  d.commit();
  AtomicFile out((fs::path(dir) / "runs.csv").string());
  out.stream() << csvHeader() << '\n';
  for (const auto& id : order) {
    for (const Row& row : runs.at(id)) out.stream() << formatRow(row) << '\n';
  }
  out.commit();
}

}  // namespace multigoal::comparison
