#include "multigoal/comparison/report.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "figures.h"
#include "format.h"
#include "multigoal/core/atomic_file.h"
#include "multigoal/core/errors.h"

namespace multigoal::comparison {
namespace fs = std::filesystem;
namespace {

// ompl::tools::Benchmark writes the log format; we fill its experiment from our rows.
class LogWriter : public ompl::tools::Benchmark {
 public:
  explicit LogWriter(ompl::geometric::SimpleSetup& setup) : Benchmark(setup) {}
  CompleteExperiment& experiment() { return exp_; }
};

void writeFile(const fs::path& path, const std::string& text, ReportFiles& files) {
  AtomicFile f(path.string());
  f.stream() << text;
  f.commit();
  files.written.push_back(path.string());
}

// Whether the file at `path` is a whole PNG (its signature first, its IEND chunk last) or SVG
// (its closing tag last).
bool wholePlot(const std::string& path, const std::string& fmt) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (fmt == "png") {
    static const std::string kSignature("\x89PNG\r\n\x1a\n", 8);
    static const std::string kEnd("\0\0\0\0IEND\xae\x42\x60\x82", 12);
    return bytes.size() >= kSignature.size() + kEnd.size() && bytes.rfind(kSignature, 0) == 0 &&
           bytes.compare(bytes.size() - kEnd.size(), kEnd.size(), kEnd) == 0;
  }
  const auto last = bytes.find_last_not_of(" \t\r\n");
  return last != std::string::npos && last + 1 >= 6 &&
         bytes.compare(last + 1 - 6, 6, "</svg>") == 0;
}

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

std::string omplBenchmarkLog(const std::vector<Row>& rows, const std::string& task,
                             goalsets::Selection select, GoalCount goals) {
  double last = 0.0;
  for (const Row& r : rows) {
    if (r.key.task == task) last = std::max(last, r.checkpoint);
  }
  auto space = std::make_shared<ompl::base::RealVectorStateSpace>(6);
  ompl::geometric::SimpleSetup setup(space);
  LogWriter writer(setup);
  auto& e = writer.experiment();
  const std::string selection = goalsets::toString(select);
  e.name = task + " " + selection + " " + goals.toString() + " goals";
  char host[256] = {};
  e.host = ::gethostname(host, sizeof host - 1) == 0 ? host : "UNKNOWN";
  e.startTime = ompl::time::now();
  e.seed = 0;
  e.maxMem = 0.0;
  e.totalDuration = 0.0;
  e.runCount = 0;
  std::map<std::string, std::size_t> index;
  for (const Row& r : rows) {
    if (r.key.task != task || r.key.select != select || r.key.goals != goals ||
        r.checkpoint != last) {
      continue;
    }
    e.maxTime = r.budget == BudgetUnit::kSeconds ? last : 0.0;
    e.setupInfo = "multigoal comparison: task " + task + ", " + selection + " selection of " +
                  goals.toString() + " goal configurations, budget " + formatNumber(last) + " " +
                  toString(r.budget);
    if (!index.count(r.key.planner)) {
      index[r.key.planner] = e.planners.size();
      e.planners.emplace_back();
      e.planners.back().name = r.key.planner;
    }
    ompl::tools::Benchmark::RunProperties p;
    p["solved BOOLEAN"] = r.solved ? "1" : "0";
    p["status ENUM"] = std::to_string(r.solved ? ompl::base::PlannerStatus::EXACT_SOLUTION
                                               : ompl::base::PlannerStatus::TIMEOUT);
    p["time REAL"] = formatNumber(r.elapsed);
    p["iterations INTEGER"] = std::to_string(r.iterations);
    p["query INTEGER"] = std::to_string(r.key.query);
    p["seed INTEGER"] = std::to_string(r.key.seed);
    p["goal configurations INTEGER"] = std::to_string(r.goal_count);
    if (r.solved) {
      p["solution length REAL"] = formatNumber(r.path_length);
      p["execution time REAL"] = formatNumber(r.execution_time);
      p["goal rank INTEGER"] = std::to_string(r.goal_rank);
      if (r.time_to_first >= 0.0) p["time to first solution REAL"] = formatNumber(r.time_to_first);
    }
    e.totalDuration += r.elapsed;
    auto& planner = e.planners[index[r.key.planner]];
    planner.runs.push_back(p);
    e.runCount = std::max(e.runCount, static_cast<unsigned>(planner.runs.size()));
  }
  if (e.planners.empty()) return "";
  std::ostringstream s;
  writer.saveResultsToStream(s);
  return s.str();
}

ReportFiles writeReport(const std::string& dir) {
  const fs::path root(dir);
  refuseLinksInside(dir, kSweepSubdirectories);
  const std::vector<Row> rows = readRows((root / "runs.csv").string());
  if (rows.empty()) throw DataError((root / "runs.csv").string() + ": no runs yet");
  const std::vector<Summary> summaries = summarise(rows);
  const std::vector<Figure> drawn = figures(summaries, rows);
  const std::vector<BestPath> best = bestKnownPaths(rows);
  ReportFiles files;
  writeFile(root / "summary.csv", formatSummaryCsv(summaries), files);
  writeFile(root / "best_paths.csv", formatBestPathsCsv(best), files);
  files.table = formatSummaryTable(summaries);
  // Each task's page of figures, where gnuplot draws them.
  const bool have_gnuplot = std::system("command -v gnuplot >/dev/null 2>&1") == 0;
  files.plotted = have_gnuplot;
  std::string links = "\n" + formatBestPathsLines(best);
  std::set<std::string> pages;
  for (const Figure& f : have_gnuplot ? drawn : std::vector<Figure>{}) {
    if (!pages.insert(f.task).second) continue;
    links += std::string(pages.size() > 1 ? "," : "\nFigures:") + " [`" + f.task + "`](" +
             figuresPageName(f.task) + ")";
    writeFile(root / figuresPageName(f.task), figuresPage(f.task, drawn), files);
  }
  if (!pages.empty()) links += ".\n";
  // The sweep's 3D page (compare --view, report --view), when there is one.
  std::error_code ignored;
  const bool page = fs::is_regular_file(fs::symlink_status(root / "view.html", ignored));
  writeFile(root / "summary.md",
            files.table + links +
                (page ? "\n[The 3D page](view.html): one query's median and shortest "
                        "paths for each planner at the smallest and largest N.\n"
                      : ""),
            files);

  // OMPL benchmark logs of every planner's runs (every family), one per task, selection and N.
  std::set<std::tuple<std::string, goalsets::Selection, GoalCount>> experiments;
  for (const Row& r : rows) experiments.insert({r.key.task, r.key.select, r.key.goals});
  if (!experiments.empty()) makeOutputDirectory((root / "ompl").string());
  for (const auto& [task, select, goals] : experiments) {
    const std::string log = omplBenchmarkLog(rows, task, select, goals);
    if (!log.empty()) {
      const std::string stem =
          fileStem(task + "_" + goalsets::toString(select) + "_" + goals.toString());
      writeFile(root / "ompl" / (stem + ".log"), log, files);
    }
  }

  const fs::path plots = root / "plots";
  makeOutputDirectory(plots.string());
  for (const Figure& f : drawn) {
    writeFile(plots / (f.stem + ".dat"), f.data, files);
    writeFile(plots / (f.stem + ".gp"), f.script, files);
    if (!have_gnuplot) continue;
    for (const char* fmt : {"png", "svg"}) {
      // A temporary name of this process's own: two reports of one directory at once (a
      // sweep's and a user's) never write into each other's file. Only a number joins the
      // fixed text; the stem is in the script, a file name of fileStem's characters.
      const std::string suffix = ".tmp." + std::to_string(static_cast<long>(::getpid()));
      const std::string command = "cd " + shellQuote(plots.string()) + " && gnuplot -e \"fmt='" +
                                  fmt + "'; tmp='" + suffix + "'\" " + shellQuote(f.stem + ".gp") +
                                  " 2>/dev/null";
      const fs::path tmp = plots / (f.stem + "." + fmt + suffix);
      const int status = std::system(command.c_str());
      // system() ignores SIGINT and SIGQUIT in the caller while gnuplot runs: an interrupt at
      // the terminal ends gnuplot only, and shows here.
      if (status != -1) {
        // The shell died of the signal with gnuplot, or reported gnuplot's death (128 + N).
        const int signal = WIFSIGNALED(status) ? WTERMSIG(status)
                           : WIFEXITED(status) && WEXITSTATUS(status) > 128
                               ? WEXITSTATUS(status) - 128
                               : 0;
        if (signal == SIGINT || signal == SIGTERM || signal == SIGHUP) {
          fs::remove(tmp);
          throw Interrupted(signal);
        }
      }
      if (status != 0 || !fs::exists(tmp)) {
        fs::remove(tmp);
        throw std::runtime_error("gnuplot failed on " + (plots / (f.stem + ".gp")).string());
      }
      const fs::path target = plots / (f.stem + "." + fmt);
      // gnuplot exits 0 on a full disk and leaves a truncated file: only a whole one replaces
      // the previous plot.
      if (!wholePlot(tmp.string(), fmt)) {
        fs::remove(tmp);
        throw DataError(target.string() + ": gnuplot wrote an incomplete " + fmt +
                        " (is the disk full?); the previous file is kept");
      }
      fs::rename(tmp, target);
      files.written.push_back(target.string());
    }
  }
  return files;
}

}  // namespace multigoal::comparison
