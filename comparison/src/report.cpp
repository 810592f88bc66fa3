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

std::string dat(double v) { return std::isfinite(v) ? formatNumber(v) : "NaN"; }

// The x of a group: N as asked, or for "all" the mean size of the goal sets.
double goalsAxis(const Summary& s) {
  const auto n = s.goals.count();
  return n ? static_cast<double>(*n) : s.goal_count;
}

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

// A gnuplot string literal holding `text` as data: single-quoted, where only '' stands for a
// quote and nothing is interpreted, so no label (from a runs file, a task file or the command
// line) can end the string and reach gnuplot's commands; control characters are dropped.
std::string gnuplotString(const std::string& text) {
  std::string q = "'";
  for (char c : text) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) continue;
    q += c == '\'' ? std::string("''") : std::string(1, c);
  }
  return q + "'";
}

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// The figure header: both formats from one script, written under temporary names.
std::string terminal(const std::string& stem, int width, int height) {
  std::ostringstream s;
  s << "if (!exists(\"fmt\")) fmt = 'png'\n"
    << "if (!exists(\"tmp\")) tmp = '.tmp'\n"
    << "if (fmt eq 'png') { set terminal pngcairo size " << width << "," << height
    << " font ',11' } else { set terminal svg size " << width << "," << height
    << " font 'sans,11' }\n"
    << "set output '" << stem << ".'.fmt.tmp\n"
    << "set grid\nset key top right noenhanced\nset style data yerrorlines\n"
    << "set offsets graph 0.04, graph 0.04, graph 0.04, graph 0.04\n";
  return s.str();
}

// Whether block `block` (blocks end with two blank lines) has a number in column `column`.
bool hasData(const std::string& data, std::size_t block, int column) {
  std::istringstream in(data);
  std::size_t current = 0;
  int blank = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) {
      if (++blank == 2) ++current;
      continue;
    }
    blank = 0;
    if (line[0] == '#' || current != block) continue;
    std::istringstream fields(line);
    std::string f;
    for (int c = 1; c <= column && fields >> f; ++c) {
      if (c == column && f != "NaN") return true;
    }
  }
  return false;
}

// An empty panel with a note, for a quantity no run produced (no path found).
constexpr const char* kNoData =
    "set label 1 'no run found a path' at graph 0.5, graph 0.5 center\n"
    "set xrange [1:64]\nset yrange [0:1]\nplot -1 notitle\n"
    "unset label 1\nset xrange [*:*]\nset yrange [*:*]\n";

struct Figure {
  std::string stem;
  std::string data;
  std::string script;
};

// A plot of the blocks that have a value in the y column; gnuplot refuses a plot with no
// points, so a panel without any says so instead.
std::string blockPlot(const std::string& file, const std::string& data,
                      const std::vector<std::string>& titles, const std::string& columns) {
  const int y = std::stoi(columns.substr(columns.find(':') + 1));
  std::string p;
  for (std::size_t i = 0; i < titles.size(); ++i) {
    if (!hasData(data, i, y)) continue;
    p += (p.empty() ? "plot " : ", ") + gnuplotString(file) + " index " + std::to_string(i) +
         " using " + columns + " title " + gnuplotString(titles[i]);
  }
  return p.empty() ? std::string(kNoData) : p + "\n";
}

// One task's summaries as the figures read them: its planners and selections in order of
// appearance, the last checkpoint (the budget) and its unit.
struct TaskView {
  const std::vector<Summary>& all;
  std::string task;
  double last = 0.0;
  std::vector<std::string> planners;
  std::vector<goalsets::Selection> selects;
  std::string unit;  // " s" or " iterations"

  TaskView(const std::vector<Summary>& summaries, const std::string& name)
      : all(summaries), task(name) {
    for (const auto& s : all) {
      if (s.task != task) continue;
      last = std::max(last, s.checkpoint);
      if (std::find(planners.begin(), planners.end(), s.planner) == planners.end())
        planners.push_back(s.planner);
      if (std::find(selects.begin(), selects.end(), s.select) == selects.end())
        selects.push_back(s.select);
      if (unit.empty()) unit = s.budget == BudgetUnit::kSeconds ? " s" : " iterations";
    }
  }
  // The groups of a planner and selection at a checkpoint, by N.
  std::vector<const Summary*> at(const std::string& planner, goalsets::Selection select,
                                 double checkpoint) const {
    std::vector<const Summary*> v;
    for (const auto& s : all) {
      if (s.task == task && s.planner == planner && s.select == select &&
          s.checkpoint == checkpoint) {
        v.push_back(&s);
      }
    }
    std::sort(v.begin(), v.end(),
              [](const Summary* a, const Summary* b) { return goalsAxis(*a) < goalsAxis(*b); });
    return v;
  }
  std::string budgetAxis() const { return unit == " s" ? "s" : "iterations"; }
  std::vector<std::string> selectNames() const {
    std::vector<std::string> names;
    for (const auto s : selects) names.emplace_back(goalsets::toString(s));
    return names;
  }
};

// Per planner: length and execution time against N, beside the improvement over N = 1.
Figure goalsFigure(const TaskView& v, const std::string& planner) {
  Figure f;
  f.stem = fileStem(v.task + "_" + planner + "_goals");
  std::ostringstream d;
  d << "# N length ci execution_time ci length_improvement ci time_improvement ci solved "
       "runs\n";
  for (const auto select : v.selects) {
    d << "# " << goalsets::toString(select) << "\n";
    for (const Summary* s : v.at(planner, select, v.last)) {
      const bool base = s->goals == GoalCount(1);
      d << dat(goalsAxis(*s)) << ' ' << dat(s->length.mean) << ' ' << dat(s->length.half_width)
        << ' ' << dat(s->execution_time.mean) << ' ' << dat(s->execution_time.half_width) << ' '
        << (base ? "0" : dat(s->length_improvement.mean)) << ' '
        << (base ? "0" : dat(s->length_improvement.half_width)) << ' '
        << (base ? "0" : dat(s->time_improvement.mean)) << ' '
        << (base ? "0" : dat(s->time_improvement.half_width)) << ' ' << s->solved << ' ' << s->runs
        << '\n';
    }
    d << "\n\n";
  }
  f.data = d.str();
  const std::string file = f.stem + ".dat";
  std::ostringstream g;
  g << terminal(f.stem, 1400, 1000) << "set multiplot layout 2,2 title "
    << gnuplotString(v.task + ": " + planner + ", " + formatNumber(v.last) + v.unit +
                     " budget, means with 95% CI")
    << " noenhanced\n"
    << "set logscale x 2\nset xlabel 'goal configurations N'\n"
    << "set ylabel 'path length (rad)'\n"
    << blockPlot(file, f.data, v.selectNames(), "1:2:3")
    << "set ylabel 'path length: shorter than N = 1 (%)'\n"
    << blockPlot(file, f.data, v.selectNames(), "1:6:7") << "set ylabel 'execution time (s)'\n"
    << blockPlot(file, f.data, v.selectNames(), "1:4:5")
    << "set ylabel 'execution time: faster than N = 1 (%)'\n"
    << blockPlot(file, f.data, v.selectNames(), "1:8:9") << "unset multiplot\n";
  f.script = g.str();
  return f;
}

// The rank of the goal the best path ends at, over planning time, for the largest N; an empty
// script when no selection has a group at the budget.
Figure rankFigure(const TaskView& v, const std::string& planner) {
  Figure r;
  r.stem = fileStem(v.task + "_" + planner + "_rank");
  std::ostringstream rd;
  rd << "# checkpoint median_rank rank_p90 N\n";
  std::vector<std::string> titles;
  for (const auto select : v.selects) {
    const auto final_groups = v.at(planner, select, v.last);
    if (final_groups.empty()) continue;
    const GoalCount goals = final_groups.back()->goals;
    const std::string title = std::string(goalsets::toString(select)) + ", N = " + goals.toString();
    rd << "# " << goalsets::toString(select) << " N = " << goals.toString() << "\n";
    for (const auto& s : v.all) {
      if (s.task == v.task && s.planner == planner && s.select == select && s.goals == goals) {
        rd << dat(s.checkpoint) << ' ' << dat(s.median_rank) << ' ' << dat(s.rank_90) << ' '
           << dat(s.goal_count) << '\n';
      }
    }
    rd << "\n\n";
    titles.push_back(title);
  }
  r.data = rd.str();
  std::ostringstream rg;
  rg << terminal(r.stem, 1000, 700) << "set title "
     << gnuplotString(v.task + ": " + planner +
                      ", rank of the goal the best path ends at (1 = closest to the start)")
     << " noenhanced\n"
     << "set logscale x 10\nset xlabel 'planning budget (" << v.budgetAxis()
     << ")'\nset ylabel 'goal rank'\n";
  std::string curves;
  for (std::size_t i = 0; i < titles.size(); ++i) {
    if (!hasData(r.data, i, 2)) continue;
    std::ostringstream c;
    c << (curves.empty() ? "plot " : ", ") << gnuplotString(r.stem + ".dat") << " index " << i
      << " using 1:2 with linespoints lw 2 title " << gnuplotString("median, " + titles[i]) << ", "
      << gnuplotString(r.stem + ".dat") << " index " << i
      << " using 1:3 with lines dashtype 2 title "
      << gnuplotString("90th percentile, " + titles[i]);
    curves += c.str();
  }
  rg << (curves.empty() ? std::string(kNoData) : curves + "\n");
  r.script = titles.empty() ? "" : rg.str();
  return r;
}

// Convergence: mean length against the budget, one curve per N, per planner and selection
// (the picture the paper's claims come from); an empty script with fewer than two checkpoints.
Figure convergenceFigure(const TaskView& v, const std::string& planner) {
  Figure c;
  c.stem = fileStem(v.task + "_" + planner + "_convergence");
  std::ostringstream cd;
  std::vector<std::string> titles;
  for (const auto select : v.selects) {
    for (const Summary* n : v.at(planner, select, v.last)) {
      const std::string title =
          std::string(goalsets::toString(select)) + ", N = " + n->goals.toString();
      cd << "# " << goalsets::toString(select) << " N = " << n->goals.toString()
         << "\n# checkpoint length ci solved runs\n";
      std::size_t points = 0;
      for (const auto& s : v.all) {
        if (s.task == v.task && s.planner == planner && s.select == select && s.goals == n->goals) {
          cd << dat(s.checkpoint) << ' ' << dat(s.length.mean) << ' ' << dat(s.length.half_width)
             << ' ' << s.solved << ' ' << s.runs << '\n';
          ++points;
        }
      }
      cd << "\n\n";
      titles.push_back(title);
      if (points < 2) titles.back().clear();  // one checkpoint: no curve to draw
    }
  }
  bool curves = false;
  for (const auto& t : titles) curves = curves || !t.empty();
  if (!curves) return c;
  c.data = cd.str();
  std::ostringstream cg;
  cg << terminal(c.stem, 1000, 700) << "set title "
     << gnuplotString(v.task + ": " + planner +
                      ", mean path length over the runs solved by then, 95% CI")
     << " noenhanced\nset logscale x 10\nset xlabel 'planning budget (" << v.budgetAxis()
     << ")'\nset ylabel 'path length (rad)'\n";
  std::string plot;
  for (std::size_t i = 0; i < titles.size(); ++i) {
    if (titles[i].empty() || !hasData(c.data, i, 2)) continue;
    plot += (plot.empty() ? "plot " : ", ") + gnuplotString(c.stem + ".dat") + " index " +
            std::to_string(i) + " using 1:2:3 with yerrorlines lw 2 dashtype " +
            (titles[i].rfind("random", 0) == 0 ? "2" : "1") + " title " + gnuplotString(titles[i]);
  }
  cg << (plot.empty() ? std::string(kNoData) : plot + "\n");
  c.script = cg.str();
  return c;
}

// Every planner (of every family) on one chart.
Figure familiesFigure(const TaskView& v) {
  Figure b;
  b.stem = fileStem(v.task + "_families");
  std::ostringstream bd;
  std::vector<std::string> titles;
  for (const auto& planner : v.planners) {
    for (const auto select : v.selects) {
      bd << "# " << planner << ", " << goalsets::toString(select)
         << "\n# N length ci execution_time ci\n";
      for (const Summary* s : v.at(planner, select, v.last)) {
        bd << dat(goalsAxis(*s)) << ' ' << dat(s->length.mean) << ' ' << dat(s->length.half_width)
           << ' ' << dat(s->execution_time.mean) << ' ' << dat(s->execution_time.half_width)
           << '\n';
      }
      bd << "\n\n";
      titles.push_back(planner + ", " + goalsets::toString(select));
    }
  }
  b.data = bd.str();
  std::ostringstream bg;
  bg << terminal(b.stem, 1400, 600) << "set multiplot layout 1,2 title "
     << gnuplotString(v.task + ": every planner, " + formatNumber(v.last) + v.unit +
                      " budget, means with 95% CI")
     << " noenhanced\nset logscale x 2\nset xlabel 'goal configurations N'\n"
     << "set ylabel 'path length (rad)'\n"
     << blockPlot(b.stem + ".dat", b.data, titles, "1:2:3") << "set ylabel 'execution time (s)'\n"
     << blockPlot(b.stem + ".dat", b.data, titles, "1:4:5") << "unset multiplot\n";
  b.script = bg.str();
  return b;
}

std::vector<Figure> figures(const std::vector<Summary>& all) {
  std::vector<std::string> tasks;
  for (const auto& s : all) {
    if (std::find(tasks.begin(), tasks.end(), s.task) == tasks.end()) tasks.push_back(s.task);
  }
  std::vector<Figure> out;
  for (const auto& task : tasks) {
    const TaskView view(all, task);
    for (const auto& planner : view.planners) {
      out.push_back(goalsFigure(view, planner));
      if (Figure r = rankFigure(view, planner); !r.script.empty()) out.push_back(std::move(r));
    }
    for (const auto& planner : view.planners) {
      if (Figure c = convergenceFigure(view, planner); !c.script.empty()) {
        out.push_back(std::move(c));
      }
    }
    out.push_back(familiesFigure(view));
  }
  return out;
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
  ReportFiles files;
  writeFile(root / "summary.csv", formatSummaryCsv(summaries), files);
  files.table = formatSummaryTable(summaries);
  // The sweep's 3D page (compare --view, report --view), when there is one.
  std::error_code ignored;
  const bool page = fs::is_regular_file(fs::symlink_status(root / "view.html", ignored));
  writeFile(root / "summary.md",
            files.table + (page ? "\n[The 3D page](view.html): one query's median and shortest "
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
  const bool have_gnuplot = std::system("command -v gnuplot >/dev/null 2>&1") == 0;
  files.plotted = have_gnuplot;
  for (const Figure& f : figures(summaries)) {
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
