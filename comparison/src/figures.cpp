#include "figures.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "format.h"

namespace multigoal::comparison {
namespace {

std::string dat(double v) { return std::isfinite(v) ? formatNumber(v) : "NaN"; }

// The x of a group: N as asked, or for "all" the mean size of the goal sets.
double goalsAxis(const Summary& s) {
  const auto n = s.goals.count();
  return n ? static_cast<double>(*n) : s.goal_count;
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

// The figure header: both formats from one script, written under temporary names. The key
// goes below the plot, clear of the data; the axes span the data (plus a little room for the
// error bars), not the next round tic.
std::string terminal(const std::string& stem, int width, int height) {
  std::ostringstream s;
  s << "if (!exists(\"fmt\")) fmt = 'png'\n"
    << "if (!exists(\"tmp\")) tmp = '.tmp'\n"
    << "if (fmt eq 'png') { set terminal pngcairo size " << width << "," << height
    << " font ',11' } else { set terminal svg size " << width << "," << height
    << " font 'sans,11' }\n"
    << "set output '" << stem << ".'.fmt.tmp\n"
    << "set grid\nset key below horizontal noenhanced\nset style data yerrorlines\n"
    << "set autoscale fix\n"
    << "set offsets graph 0.03, graph 0.03, graph 0.06, graph 0.06\n";
  return s.str();
}

// Ends a data block. gnuplot counts two blank lines after a data line only, so a block with
// none gets one ("NaN": no point) to keep every later block's index.
void endBlock(std::ostream& d, bool empty) { d << (empty ? "NaN\n\n\n" : "\n\n"); }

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

struct Curve {
  std::size_t block;
  std::string title;
};

// A plot of the curves whose block has a value in the first y column of `columns` (the
// columns after x, "2:3"); gnuplot refuses a plot with no points, so a panel without any says
// so instead. Curves at the same x are set a little apart (by a factor of `log_base` to a
// small power: the axis is logarithmic), so that their error bars do not hide each other.
std::string curvesPlot(const std::string& file, const std::string& data,
                       const std::vector<Curve>& curves, const std::string& columns, int log_base,
                       const std::string& style = "yerrorlines lw 2") {
  const int y = std::stoi(columns.substr(0, columns.find(':')));
  std::vector<const Curve*> drawn;
  for (const Curve& c : curves) {
    if (hasData(data, c.block, y)) drawn.push_back(&c);
  }
  std::string p;
  for (std::size_t i = 0; i < drawn.size(); ++i) {
    const double step =
        drawn.size() < 2 ? 0.0 : std::min(0.025, 0.4 / static_cast<double>(drawn.size() - 1));
    const double shift =
        step * (static_cast<double>(i) - 0.5 * static_cast<double>(drawn.size() - 1));
    std::ostringstream x;
    x << "($1*" << log_base << "**(" << formatNumber(shift) << "))";
    p += (p.empty() ? "plot " : ", ") + gnuplotString(file) + " index " +
         std::to_string(drawn[i]->block) + " using " + x.str() + ":" + columns + " with " + style +
         " title " + gnuplotString(drawn[i]->title);
  }
  return p.empty() ? std::string(kNoData) : p + "\n";
}

std::string percent(double fraction) { return dat(100.0 * fraction); }

// The share of a group's runs that found a path (%), and its Wilson interval's ends: three
// columns of a figure's data.
std::string successPercent(const Summary& s) {
  const double rate =
      s.runs == 0 ? 0.0 : static_cast<double>(s.solved) / static_cast<double>(s.runs);
  return percent(rate) + ' ' + percent(s.success.lo) + ' ' + percent(s.success.hi);
}

// A label in a Markdown caption, as code (labels hold no backquote).
std::string code(const std::string& label) { return "`" + label + "`"; }

// One task's summaries and rows as the figures read them: its planners, selections and
// checkpoints in order, the last checkpoint (the budget) and its unit.
struct TaskView {
  const std::vector<Summary>& all;
  const std::vector<Row>& rows;
  std::string task;
  double last = 0.0;
  std::vector<std::string> planners;
  std::vector<goalsets::Selection> selects;
  std::vector<double> checkpoints;
  std::string unit;  // " s" or " iterations"

  TaskView(const std::vector<Summary>& summaries, const std::vector<Row>& runs,
           const std::string& name)
      : all(summaries), rows(runs), task(name) {
    for (const auto& s : all) {
      if (s.task != task) continue;
      last = std::max(last, s.checkpoint);
      if (std::find(planners.begin(), planners.end(), s.planner) == planners.end())
        planners.push_back(s.planner);
      if (std::find(selects.begin(), selects.end(), s.select) == selects.end())
        selects.push_back(s.select);
      if (std::find(checkpoints.begin(), checkpoints.end(), s.checkpoint) == checkpoints.end())
        checkpoints.push_back(s.checkpoint);
      if (unit.empty()) unit = s.budget == BudgetUnit::kSeconds ? " s" : " iterations";
    }
    std::sort(checkpoints.begin(), checkpoints.end());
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
  std::string budget() const { return formatNumber(last) + unit; }
  std::string checkpointLabel(double c) const {
    return formatNumber(c) + (unit == " s" ? " s" : " it");
  }
  // One curve per selection, block i for the i-th.
  std::vector<Curve> selectCurves() const {
    std::vector<Curve> c;
    for (std::size_t i = 0; i < selects.size(); ++i)
      c.push_back({i, goalsets::toString(selects[i])});
    return c;
  }
};

// A figure of `planner` on the task, TASK_PLANNER_SUFFIX, with no script yet.
Figure plannerFigure(const TaskView& v, const std::string& planner, const std::string& suffix) {
  Figure f;
  f.task = v.task;
  f.stem = fileStem(v.task + "_" + planner + "_" + suffix);
  return f;
}

std::string title(const std::string& text) {
  return "set title " + gnuplotString(text) + " noenhanced\n";
}

// Per planner at the budget: length, execution time, success and time to the first path
// against N, the improvements over N = 1 beside the first two.
Figure goalsFigure(const TaskView& v, const std::string& planner) {
  Figure f = plannerFigure(v, planner, "goals");
  f.caption = code(planner) + " at " + v.budget() +
              ": path length, execution time, success and time to the first path against the "
              "number of goals N, with the paired improvements over N = 1 (95% intervals)";
  std::ostringstream d;
  d << "# N length ci execution_time ci length_improvement ci time_improvement ci solved runs "
       "success_% success_lo_% success_hi_% time_to_first ci\n";
  for (const auto select : v.selects) {
    d << "# " << goalsets::toString(select) << "\n";
    const auto groups = v.at(planner, select, v.last);
    for (const Summary* s : groups) {
      const bool base = s->goals == GoalCount(1);
      d << dat(goalsAxis(*s)) << ' ' << dat(s->length.mean) << ' ' << dat(s->length.half_width)
        << ' ' << dat(s->execution_time.mean) << ' ' << dat(s->execution_time.half_width) << ' '
        << (base ? "0" : dat(s->length_improvement.mean)) << ' '
        << (base ? "0" : dat(s->length_improvement.half_width)) << ' '
        << (base ? "0" : dat(s->time_improvement.mean)) << ' '
        << (base ? "0" : dat(s->time_improvement.half_width)) << ' ' << s->solved << ' ' << s->runs
        << ' ' << successPercent(*s) << ' ' << dat(s->time_to_first.mean) << ' '
        << dat(s->time_to_first.half_width) << '\n';
    }
    endBlock(d, groups.empty());
  }
  f.data = d.str();
  const std::string file = f.stem + ".dat";
  const auto curves = v.selectCurves();
  std::ostringstream g;
  g << terminal(f.stem, 1400, 1400) << "set multiplot layout 3,2 title "
    << gnuplotString(v.task + ": " + planner + ", " + v.budget() +
                     " budget, means with 95% intervals")
    << " noenhanced\n"
    << "set logscale x 2\nset xlabel 'goal configurations N'\n"
    << "set ylabel 'path length (rad)'\n"
    << curvesPlot(file, f.data, curves, "2:3", 2)
    << "set ylabel 'path length: shorter than N = 1 (%)'\n"
    << curvesPlot(file, f.data, curves, "6:7", 2) << "set ylabel 'execution time (s)'\n"
    << curvesPlot(file, f.data, curves, "4:5", 2)
    << "set ylabel 'execution time: faster than N = 1 (%)'\n"
    << curvesPlot(file, f.data, curves, "8:9", 2)
    << "set ylabel 'runs solved (%, Wilson interval)'\n"
    << curvesPlot(file, f.data, curves, "12:13:14", 2)
    << "set ylabel 'time to the first path (s)'\n"
    << curvesPlot(file, f.data, curves, "15:16", 2) << "unset multiplot\n";
  f.script = g.str();
  return f;
}

// Per planner: the improvements over N = 1 against N at every checkpoint, one panel per
// selection and quantity; an empty script with one checkpoint (the goals figure has it).
Figure improvementFigure(const TaskView& v, const std::string& planner) {
  Figure f = plannerFigure(v, planner, "improvement");
  if (v.checkpoints.size() < 2) return f;
  f.caption = code(planner) +
              ": the paired improvements over N = 1 against N at every checkpoint "
              "(95% intervals)";
  std::ostringstream d;
  d << "# N length_improvement ci time_improvement ci pairs\n";
  std::map<goalsets::Selection, std::vector<Curve>> curves;
  std::size_t block = 0;
  for (const auto select : v.selects) {
    for (const double c : v.checkpoints) {
      d << "# " << goalsets::toString(select) << " at " << v.checkpointLabel(c) << "\n";
      const auto groups = v.at(planner, select, c);
      for (const Summary* s : groups) {
        const bool base = s->goals == GoalCount(1);
        d << dat(goalsAxis(*s)) << ' ' << (base ? "0" : dat(s->length_improvement.mean)) << ' '
          << (base ? "0" : dat(s->length_improvement.half_width)) << ' '
          << (base ? "0" : dat(s->time_improvement.mean)) << ' '
          << (base ? "0" : dat(s->time_improvement.half_width)) << ' ' << s->length_improvement.n
          << '\n';
      }
      endBlock(d, groups.empty());
      curves[select].push_back({block++, v.checkpointLabel(c)});
    }
  }
  f.data = d.str();
  const std::string file = f.stem + ".dat";
  std::ostringstream g;
  g << terminal(f.stem, 700 * static_cast<int>(v.selects.size()), 1000) << "set multiplot layout 2,"
    << v.selects.size() << " columnsfirst title "
    << gnuplotString(v.task + ": " + planner +
                     ", improvement over N = 1 at each checkpoint, 95% intervals")
    << " noenhanced\nset logscale x 2\nset xlabel 'goal configurations N'\n";
  for (const auto select : v.selects) {
    const std::string name = goalsets::toString(select);
    g << title(name + " goals") << "set ylabel 'path length: shorter than N = 1 (%)'\n"
      << curvesPlot(file, f.data, curves[select], "2:3", 2) << title(name + " goals")
      << "set ylabel 'execution time: faster than N = 1 (%)'\n"
      << curvesPlot(file, f.data, curves[select], "4:5", 2);
  }
  g << "unset multiplot\n";
  f.script = g.str();
  return f;
}

// The rank bin of a goal rank: 1, 2, 3-4, 5-8, ... (bin 1 holds rank 1, bin b >= 2 the ranks
// 2^(b-2) + 1 to 2^(b-1)); bin 0 is "no path".
std::size_t rankBin(int rank) {
  std::size_t b = 1;
  while ((1L << (b - 1)) < rank) ++b;
  return b;
}

std::string rankBinLabel(std::size_t b) {
  if (b == 0) return "no path";
  if (b <= 2) return std::to_string(b);
  return std::to_string((1L << (b - 2)) + 1) + "-" + std::to_string(1L << (b - 1));
}

// Per planner and selection at its largest N: of every run, the share whose best path by each
// checkpoint ends at a goal of each rank bin (or has no path yet), as the paper draws its rank
// figures; an empty script when no selection has a group at the budget.
Figure rankFigure(const TaskView& v, const std::string& planner) {
  Figure r = plannerFigure(v, planner, "rank");
  std::vector<std::pair<goalsets::Selection, GoalCount>> panels;
  for (const auto select : v.selects) {
    const auto final_groups = v.at(planner, select, v.last);
    if (!final_groups.empty()) panels.emplace_back(select, final_groups.back()->goals);
  }
  if (panels.empty()) return r;
  r.caption = code(planner) +
              ": the rank of the goal each run's best path ends at over the budget "
              "(1 = closest to the start; the share of all runs, the largest N)";
  // counts[panel][checkpoint][bin]
  std::vector<std::vector<std::vector<std::size_t>>> counts(
      panels.size(), std::vector<std::vector<std::size_t>>(v.checkpoints.size()));
  std::vector<std::vector<std::size_t>> runs(panels.size(),
                                             std::vector<std::size_t>(v.checkpoints.size(), 0));
  std::size_t bins = 2;  // "no path" and rank 1 always
  for (const Row& row : v.rows) {
    if (row.key.task != v.task || row.key.planner != planner) continue;
    for (std::size_t p = 0; p < panels.size(); ++p) {
      if (row.key.select != panels[p].first || row.key.goals != panels[p].second) continue;
      const auto c = static_cast<std::size_t>(
          std::find(v.checkpoints.begin(), v.checkpoints.end(), row.checkpoint) -
          v.checkpoints.begin());
      if (c == v.checkpoints.size()) continue;
      const std::size_t b = row.solved ? rankBin(std::max(row.goal_rank, 1)) : 0;
      auto& column = counts[p][c];
      if (column.size() <= b) column.resize(b + 1, 0);
      ++column[b];
      ++runs[p][c];
      bins = std::max(bins, b + 1);
    }
  }
  std::ostringstream d;
  d << "# checkpoint_index rank_bin share_of_runs_% (bin 0: no path, 1: rank 1, b >= 2: "
       "ranks 2^(b-2)+1 to 2^(b-1))\n";
  for (std::size_t p = 0; p < panels.size(); ++p) {
    d << "# " << goalsets::toString(panels[p].first) << " N = " << panels[p].second.toString()
      << "\n";
    for (std::size_t c = 0; c < v.checkpoints.size(); ++c) {
      for (std::size_t b = 0; b < bins; ++b) {
        const std::size_t n = b < counts[p][c].size() ? counts[p][c][b] : 0;
        const double share = runs[p][c] == 0
                                 ? 0.0
                                 : 100.0 * static_cast<double>(n) / static_cast<double>(runs[p][c]);
        d << c << ' ' << b << ' ' << dat(share) << '\n';
      }
      d << '\n';
    }
    d << "\n";
  }
  r.data = d.str();
  const std::string file = gnuplotString(r.stem + ".dat");
  std::ostringstream g;
  g << terminal(r.stem, 600 * static_cast<int>(panels.size()) + 200, 700)
    << "set offsets 0, 0, 0, 0\nunset grid\nset multiplot layout 1," << panels.size() << " title "
    << gnuplotString(v.task + ": " + planner +
                     ", rank of the goal the best path ends at (1 = closest to the start)")
    << " noenhanced\n"
    << "set xlabel 'planning budget (" << v.budgetAxis() << ")'\nset ylabel 'goal rank'\n"
    << "set cbrange [0:100]\nset cblabel 'share of the runs (%)'\n"
    << "set palette defined (0 '#ffffff', 1 '#deebf7', 30 '#6baed6', 100 '#08306b')\n"
    << "set xtics (";
  for (std::size_t c = 0; c < v.checkpoints.size(); ++c) {
    g << (c ? ", " : "") << gnuplotString(formatNumber(v.checkpoints[c])) << ' ' << c;
  }
  g << ")\nset ytics (";
  for (std::size_t b = 0; b < bins; ++b) {
    g << (b ? ", " : "") << gnuplotString(rankBinLabel(b)) << ' ' << b;
  }
  g << ")\n";
  for (std::size_t p = 0; p < panels.size(); ++p) {
    g << title(std::string(goalsets::toString(panels[p].first)) + ", N = " +
               panels[p].second.toString() + ", " + std::to_string(runs[p].back()) + " runs")
      << "plot " << file << " index " << p
      << " using 1:2:(0.5):(0.5):3 with boxxyerror fs solid 1.0 noborder lc palette z notitle, "
      << file << " index " << p
      << " using 1:2:($3 >= 0.5 && $3 < 50 ? sprintf('%.0f', $3) : '') with labels notitle, "
      << file << " index " << p
      << " using 1:2:($3 >= 50 ? sprintf('%.0f', $3) : '') with labels tc rgb 'white' notitle\n";
  }
  g << "unset multiplot\n";
  r.script = g.str();
  return r;
}

// Convergence: mean length against the budget, one curve per N, per planner and selection
// (the picture the paper's claims come from); an empty script with fewer than two checkpoints.
Figure convergenceFigure(const TaskView& v, const std::string& planner) {
  Figure c = plannerFigure(v, planner, "convergence");
  if (v.checkpoints.size() < 2) return c;
  c.caption = code(planner) +
              ": mean path length over the runs solved by each checkpoint, one curve "
              "per selection and N (95% intervals)";
  std::ostringstream cd;
  std::vector<Curve> curves;
  std::size_t block = 0;
  for (const auto select : v.selects) {
    for (const Summary* n : v.at(planner, select, v.last)) {
      cd << "# " << goalsets::toString(select) << " N = " << n->goals.toString()
         << "\n# checkpoint length ci solved runs\n";
      for (const auto& s : v.all) {
        if (s.task == v.task && s.planner == planner && s.select == select && s.goals == n->goals) {
          cd << dat(s.checkpoint) << ' ' << dat(s.length.mean) << ' ' << dat(s.length.half_width)
             << ' ' << s.solved << ' ' << s.runs << '\n';
        }
      }
      endBlock(cd, false);
      curves.push_back(
          {block++, std::string(goalsets::toString(select)) + ", N = " + n->goals.toString()});
    }
  }
  c.data = cd.str();
  std::ostringstream cg;
  cg << terminal(c.stem, 1000, 800) << "set key maxcols 4\n"
     << title(v.task + ": " + planner +
              ", mean path length over the runs solved by then, 95% "
              "intervals")
     << "set logscale x 10\nset xlabel 'planning budget (" << v.budgetAxis()
     << ")'\nset ylabel 'path length (rad)'\n"
     << curvesPlot(c.stem + ".dat", c.data, curves, "2:3", 10);
  c.script = cg.str();
  return c;
}

// Every planner (of every family) on one chart: length, execution time and success against N.
Figure familiesFigure(const TaskView& v) {
  Figure b;
  b.task = v.task;
  b.stem = fileStem(v.task + "_families");
  b.caption = "every planner at " + v.budget() +
              ": path length, execution time and success against N (95% intervals)";
  std::ostringstream bd;
  std::vector<Curve> curves;
  for (const auto& planner : v.planners) {
    for (const auto select : v.selects) {
      bd << "# " << planner << ", " << goalsets::toString(select)
         << "\n# N length ci execution_time ci success_% success_lo_% success_hi_%\n";
      const auto groups = v.at(planner, select, v.last);
      for (const Summary* s : groups) {
        bd << dat(goalsAxis(*s)) << ' ' << dat(s->length.mean) << ' ' << dat(s->length.half_width)
           << ' ' << dat(s->execution_time.mean) << ' ' << dat(s->execution_time.half_width) << ' '
           << successPercent(*s) << '\n';
      }
      endBlock(bd, groups.empty());
      curves.push_back({curves.size(), planner + ", " + goalsets::toString(select)});
    }
  }
  b.data = bd.str();
  const std::string file = b.stem + ".dat";
  std::ostringstream bg;
  bg << terminal(b.stem, 1800, 650) << "set key maxcols 2\nset multiplot layout 1,3 title "
     << gnuplotString(v.task + ": every planner, " + v.budget() +
                      " budget, means with 95% intervals")
     << " noenhanced\nset logscale x 2\nset xlabel 'goal configurations N'\n"
     << "set ylabel 'path length (rad)'\n"
     << curvesPlot(file, b.data, curves, "2:3", 2) << "set ylabel 'execution time (s)'\n"
     << curvesPlot(file, b.data, curves, "4:5", 2)
     << "set ylabel 'runs solved (%, Wilson interval)'\n"
     << curvesPlot(file, b.data, curves, "6:7:8", 2) << "unset multiplot\n";
  b.script = bg.str();
  return b;
}

}  // namespace

std::vector<Figure> figures(const std::vector<Summary>& summaries, const std::vector<Row>& rows) {
  std::vector<std::string> tasks;
  for (const auto& s : summaries) {
    if (std::find(tasks.begin(), tasks.end(), s.task) == tasks.end()) tasks.push_back(s.task);
  }
  std::vector<Figure> out;
  auto keep = [&out](Figure f) {
    if (!f.script.empty()) out.push_back(std::move(f));
  };
  for (const auto& task : tasks) {
    const TaskView view(summaries, rows, task);
    for (const auto& planner : view.planners) {
      keep(goalsFigure(view, planner));
      keep(improvementFigure(view, planner));
      keep(rankFigure(view, planner));
    }
    for (const auto& planner : view.planners) keep(convergenceFigure(view, planner));
    keep(familiesFigure(view));
  }
  return out;
}

std::string figuresPageName(const std::string& task) {
  return uniqueFileStem(task) + "_figures.md";
}

std::string figuresPage(const std::string& task, const std::vector<Figure>& all) {
  std::ostringstream s;
  s << "# " << code(task) << ": the sweep's figures\n\n"
    << "Drawn by `multigoal report` from `runs.csv` (the numbers: `summary.csv`, `summary.md`); "
       "each figure's data and gnuplot script are beside it in `plots/`.\n";
  for (const Figure& f : all) {
    if (f.task != task) continue;
    s << "\n" << f.caption << ":\n\n![" << f.stem << "](plots/" << f.stem << ".png)\n";
  }
  return s.str();
}

}  // namespace multigoal::comparison
