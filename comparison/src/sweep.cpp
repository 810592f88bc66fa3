#include "multigoal/comparison/sweep.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include "multigoal/core/atomic_file.h"
#include "multigoal/core/data_paths.h"
#include "multigoal/core/directory_lock.h"
#include "multigoal/core/errors.h"
#include "multigoal/tasks/task_digest.h"
#include "multigoal/trajectory/path_csv.h"
#include "worker_pool.h"

namespace multigoal::comparison {
namespace fs = std::filesystem;

namespace {

// DIR/sweep.txt fixes the sweep's budget and checkpoints for the directory: written by the
// first sweep, and any later one must be the same sweep.
void claimDirectory(const std::string& dir, const std::string& description) {
  const std::string description_path = (fs::path(dir) / "sweep.txt").string();
  if (fs::exists(description_path)) {
    requireRegularFile(description_path);  // before the open, which blocks on a FIFO
    std::ifstream in(description_path);
    const std::string old((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (old != description) {
      throw DataError(description_path + ": this directory holds " +
                      descriptionDifference(old, description) + "; use another --out");
    }
    return;
  }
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

// The runs file ready to append to: created with its header, or with a torn write's rows
// dropped (replaced whole); returns the ids of the runs already complete in it. Every row must
// be of the task `digest` names (sweep.txt says so; a runs file copied in from another sweep
// would not).
std::set<std::string> resumeRunsFile(const std::string& runs_path, std::size_t checkpoints,
                                     const std::string& digest) {
  std::set<std::string> done_ids;
  if (!fs::exists(runs_path)) {
    AtomicFile f(runs_path);
    f.stream() << csvHeader() << '\n';
    f.commit();
    return done_ids;
  }
  const RunsFile existing = readRunsFile(runs_path, checkpoints);
  for (const auto& id : existing.order) {
    const std::string& other = existing.runs.at(id).front().task_digest;
    if (other != digest) {
      throw DataError(runs_path + ": run " + id + " is of task content " +
                      (other.empty() ? std::string("none") : other) + ", this task's is " + digest +
                      "; use another --out");
    }
    done_ids.insert(id);
  }
  if (existing.torn) {
    AtomicFile f(runs_path);
    f.stream() << csvHeader() << '\n';
    for (const auto& id : existing.order) {
      for (const Row& row : existing.runs.at(id)) f.stream() << formatRow(row) << '\n';
    }
    f.commit();
  }
  return done_ids;
}

}  // namespace

void runSweep(const SweepSpec& spec, const std::string& dir,
              const std::function<void(const SweepProgress&)>& report, const std::string& program) {
  LoadedTask loaded{tasks::task(spec.task), {}, {}};
  loaded.context = tasks::loadContext(loaded.task);
  loaded.digest = tasks::taskDigest(loaded.task, loaded.context);
  tasks::validateStarts(loaded.task, loaded.context);
  validate(spec, loaded.task);
  fs::create_directories(dir);
  const DirectoryLock lock(dir);  // one sweep per directory: no row lost or counted twice
  // Nothing inside is followed as a link (a planted one would send writes elsewhere).
  refuseLinksInside(dir, kSweepSubdirectories);

  // Where each run's path goes: made here, so that a directory that cannot hold them is one
  // error before any run, not a failure in every worker.
  makeRunPathDirectory(dir);
  claimDirectory(dir, sweepDescription(spec, loaded.digest, loaded.task.name));
  const std::string runs_path = (fs::path(dir) / "runs.csv").string();
  const std::set<std::string> done_ids =
      resumeRunsFile(runs_path, spec.checkpoints.size(), loaded.digest);

  const std::vector<RunKey> all = enumerateRuns(spec, loaded.task.name);
  std::vector<RunKey> todo;
  for (const auto& k : all) {
    if (!done_ids.count(k.id())) todo.push_back(k);
  }
  SweepProgress progress;
  progress.total = all.size();
  progress.skipped = all.size() - todo.size();

  const auto begin = std::chrono::steady_clock::now();
  auto last_report = begin - std::chrono::seconds(1);
  auto tick = [&](std::size_t done, bool force) {
    const auto now = std::chrono::steady_clock::now();
    if (!force && now - last_report < std::chrono::milliseconds(500)) return;
    last_report = now;
    progress.done = done;
    progress.seconds = std::chrono::duration<double>(now - begin).count();
    if (report) report(progress);
  };
  runInWorkers(
      todo.size(), spec.jobs, runs_path,
      [&](std::size_t i) {
        auto warn = [&](const std::string& message) {
          std::fprintf(stderr, "\n%s: %s\n", program.c_str(), message.c_str());
        };
        std::string text;
        kinematics::Path path;
        for (const Row& row : executeRun(todo[i], spec, loaded, warn, &path)) {
          text += formatRow(row) + "\n";
        }
        // The path on disk before the rows: a run whose path could not be kept (a full disk) is
        // not recorded, so that a resume runs it again; the sweep stops with the file's error.
        const std::string path_file = runPathFile(dir, todo[i]);
        if (!path.empty()) {
          trajectory::writePathCsv(trajectory::Waypoints(path.begin(), path.end()), path_file);
        } else {
          fs::remove(path_file);  // an earlier, interrupted try's
        }
        return text;
      },
      [&](std::size_t i) { return "run " + todo[i].id(); }, tick);
  tick(progress.done, true);
}

}  // namespace multigoal::comparison
