// The reproducible comparison: a tiny sweep of each task on iteration budgets with fixed seeds,
// run by the `multigoal` command as a user runs it. Bit-identical on rerun (every column but
// the two measured in seconds), resumable after the sweep is killed in the middle, and its
// summary statistics equal to values computed here from its CSV.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include "scratch_dir.h"

namespace fs = std::filesystem;

namespace {

struct Result {
  int status;  // as std::system returns it
  std::string out, err;
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The process's scratch folder (new, and removed when the process ends).
const fs::path& scratch() { return multigoal::tests::scratchDir(); }

Result run(const std::string& args, const std::string& env = "") {
  static int counter = 0;
  const fs::path out = scratch() / ("out" + std::to_string(counter));
  const fs::path err = scratch() / ("err" + std::to_string(counter++));
  const std::string command =
      env + " " + MULTIGOAL_EXE + " " + args + " >" + out.string() + " 2>" + err.string();
  const int status = std::system(command.c_str());
  return {status, slurp(out), slurp(err)};
}

// Runs `multigoal ARGS` and kills it with SIGKILL (its forked workers die with it) once RUNS
// holds at least `rows` rows, other runs still in flight. Returns the wait status.
int runKilledAfterRows(const std::string& args, const fs::path& runs, std::size_t rows) {
  const std::string command =
      std::string("exec ") + MULTIGOAL_EXE + " " + args + " >/dev/null 2>&1";
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  for (;;) {
    if (::waitpid(pid, &status, WNOHANG) == pid) return status;  // ended before the kill
    std::ifstream in(runs);
    const auto lines = static_cast<std::size_t>(
        std::count(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>(), '\n'));
    if (lines >= rows + 1) break;  // + the header
    ::usleep(5000);
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  return status;
}

// A name for a scratch folder from a path inside a sweep ("paths/x.csv" -> "paths_x.csv").
std::string fileName(std::string text) {
  std::replace(text.begin(), text.end(), '/', '_');
  return text;
}

int exitCode(const Result& r) { return WIFEXITED(r.status) ? WEXITSTATUS(r.status) : -1; }

std::vector<std::vector<std::string>> csv(const fs::path& path) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::stringstream s(line);
    for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    rows.push_back(fields);
  }
  return rows;
}

// The rows without the measured seconds (time_to_first, elapsed), sorted by run and checkpoint.
std::vector<std::string> deterministic(const fs::path& runs) {
  auto rows = csv(runs);
  std::vector<std::string> out;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    std::string line;
    for (std::size_t j = 0; j < 14; ++j) line += rows[i][j] + ",";
    out.push_back(line);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string sweep(const std::string& task, const std::string& queries, const fs::path& dir) {
  return "compare --task " + task + " --query-list " + queries +
         " --planners 'RRTConnect*+S,optimiser-discrete' --goals 1,3 --select random,closest"
         " --seeds 1 --iterations 1000 --jobs 2 --out " +
         dir.string();
}

class Compare : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // Reference sweeps, run once and shared by the tests below.
    for (const char* task : {"cubicle", "vine"}) {
      const Result r = run(sweep(task, queries(task), scratch() / (std::string(task) + "_a")));
      ASSERT_EQ(exitCode(r), 0) << r.err;
    }
  }
  static std::string queries(const std::string& task) {
    return task == "cubicle" ? "3,12" : "0,40";
  }
};

TEST_F(Compare, RerunIsBitIdentical) {
  for (const char* task : {"cubicle", "vine"}) {
    const fs::path a = scratch() / (std::string(task) + "_a"),
                   b = scratch() / (std::string(task) + "_b");
    const Result r = run(sweep(task, queries(task), b));
    ASSERT_EQ(exitCode(r), 0) << r.err;
    // FCL's exact re-check refused no path of either family.
    EXPECT_EQ(r.err.find("rejected by the exact re-check"), std::string::npos) << r.err;
    const auto ra = deterministic(a / "runs.csv"), rb = deterministic(b / "runs.csv");
    EXPECT_EQ(ra.size(), 2u * 2 * 2 * 2 * 4)
        << "queries x planners x selections x N, 4 checkpoints";
    EXPECT_EQ(ra, rb) << task;
    // Somewhere in the sweep both planner families found paths.
    int solved_sampling = 0, solved_optimiser = 0;
    for (const auto& row : csv(a / "runs.csv")) {
      if (row.size() > 9 && row[9] == "1")
        (row[2] == "RRTConnect*+S" ? solved_sampling : solved_optimiser)++;
    }
    EXPECT_GT(solved_sampling, 0) << task;
    EXPECT_GT(solved_optimiser, 0) << task;
  }
}

TEST_F(Compare, ResumesAfterBeingKilledInTheMiddle) {
  const fs::path c = scratch() / "cubicle_killed";
  // SIGKILL once 5 runs (of 4 checkpoints each) are in, with another run in flight.
  const int killed =
      runKilledAfterRows(sweep("cubicle", queries("cubicle"), c), c / "runs.csv", 5 * 4);
  ASSERT_TRUE(WIFSIGNALED(killed) && WTERMSIG(killed) == SIGKILL) << "the sweep ended first";
  const auto partial = deterministic(c / "runs.csv");
  EXPECT_EQ(partial.size() % 4, 0u) << "whole runs only";
  EXPECT_GE(partial.size(), 5u * 4);
  EXPECT_LT(partial.size(), 16u * 4);
  const Result resumed = run(sweep("cubicle", queries("cubicle"), c));
  ASSERT_EQ(exitCode(resumed), 0) << resumed.err;
  EXPECT_NE(resumed.err.find("from before"), std::string::npos) << resumed.err;
  EXPECT_EQ(deterministic(c / "runs.csv"), deterministic(scratch() / "cubicle_a" / "runs.csv"));
  // A different budget in the same directory is refused.
  const Result other =
      run("compare --task cubicle --query-list 3 --iterations 100 --out " + c.string());
  EXPECT_EQ(exitCode(other), 3);
  EXPECT_NE(
      other.err.find("sweep.txt: this directory holds a sweep with other checkpoints or goals"),
      std::string::npos)
      << other.err;
}

TEST_F(Compare, WritesPlotsAndALogOmplReads) {
  const fs::path a = scratch() / "cubicle_a";
  for (const char* stem : {"cubicle_RRTConnectstar_S_goals", "cubicle_optimiser-discrete_goals",
                           "cubicle_RRTConnectstar_S_rank", "cubicle_families"}) {
    for (const char* ext : {".png", ".svg", ".gp", ".dat"}) {
      const fs::path p = a / "plots" / (std::string(stem) + ext);
      EXPECT_TRUE(fs::exists(p)) << p;
      if (fs::exists(p)) {
        EXPECT_GT(fs::file_size(p), 100u) << p;
      }
    }
  }
  const std::string log = slurp(a / "ompl" / "cubicle_closest_3.log");
  EXPECT_EQ(log.rfind("OMPL version", 0), 0u) << log.substr(0, 200);
  EXPECT_NE(log.find("\nExperiment cubicle closest 3 goals\n"), std::string::npos);
  // Both families' runs, each planner under the registry's one spelling (issue 13).
  EXPECT_NE(log.find("2 planners\nRRTConnect*+S\n"), std::string::npos);
  EXPECT_NE(log.find("\noptimiser-discrete\n"), std::string::npos);
  EXPECT_NE(log.find("2 runs\n"), std::string::npos);
  EXPECT_NE(log.find("solution length REAL\n"), std::string::npos);
}

// Issue 34: each task's page of figures links only figures that were drawn; the rank density
// accounts for every run at every checkpoint (its shares sum to 100%, "no path" the unsolved
// share of runs.csv); best_paths.csv holds each query's shortest path in runs.csv.
TEST_F(Compare, DrawsAPageOfFiguresPerTaskAndTheBestKnownPaths) {
  const fs::path a = scratch() / "cubicle_a";
  const std::string page = slurp(a / "cubicle_figures.md");
  std::size_t links = 0;
  for (auto at = page.find("](plots/"); at != std::string::npos;
       at = page.find("](plots/", at + 1)) {
    const std::string png = page.substr(at + 2, page.find(')', at) - at - 2);
    EXPECT_TRUE(fs::exists(a / png)) << png;
    ++links;
  }
  // Per planner: goals, improvement, rank and convergence; and the families.
  EXPECT_EQ(links, 2u * 4 + 1) << page;
  EXPECT_TRUE(fs::exists(a / "plots" / "cubicle_RRTConnectstar_S_improvement.png"));
  const std::string summary = slurp(a / "summary.md");
  EXPECT_NE(summary.find("Figures: [`cubicle`](cubicle_figures.md)."), std::string::npos)
      << summary;

  // The rank density of RRTConnect*+S, closest, N = 3 (its largest).
  std::map<std::pair<std::string, std::string>, double> unsolved;  // select, checkpoint
  std::map<std::pair<std::string, std::string>, double> runs;
  std::map<std::string, std::pair<double, std::string>> shortest;  // query: length, rank
  for (const auto& r : csv(a / "runs.csv")) {
    if (r.size() < 13 || r[0] == "task") continue;
    if (r[9] == "1") {
      const double length = std::stod(r[10]);
      auto [it, added] = shortest.try_emplace(r[1], length, r[12]);
      if (!added && length < it->second.first) it->second = {length, r[12]};
    }
    if (r[2] != "RRTConnect*+S" || r[4] != "3") continue;
    runs[{r[3], r[8]}] += 1;
    unsolved[{r[3], r[8]}] += r[9] == "1" ? 0 : 1;
  }
  const std::vector<std::string> checkpoints = {"100", "250", "500", "1000"};
  std::istringstream density(slurp(a / "plots" / "cubicle_RRTConnectstar_S_rank.dat"));
  std::map<std::pair<std::string, std::string>, double> total;  // select, checkpoint index
  std::map<std::pair<std::string, std::string>, double> none;
  std::string select;
  for (std::string line; std::getline(density, line);) {
    if (line.rfind("# random N = 3", 0) == 0 || line.rfind("# closest N = 3", 0) == 0) {
      select = line.substr(2, line.find(' ', 2) - 2);
    }
    if (line.empty() || line[0] == '#') continue;
    std::istringstream f(line);
    std::string c, bin;
    double share = 0;
    f >> c >> bin >> share;
    total[{select, c}] += share;
    if (bin == "0") none[{select, c}] = share;
  }
  ASSERT_EQ(total.size(), 2u * checkpoints.size()) << "random and closest, each checkpoint";
  for (const auto& [key, sum] : total) EXPECT_NEAR(sum, 100.0, 1e-9) << key.first;
  for (const char* name : {"random", "closest"}) {
    for (std::size_t c = 0; c < checkpoints.size(); ++c) {
      const auto k = std::make_pair(std::string(name), checkpoints[c]);
      const double expected = 100.0 * unsolved[k] / runs[k];
      EXPECT_NEAR((none[{name, std::to_string(c)}]), expected, 1e-9) << name;
    }
  }

  // best_paths.csv: each query's shortest path and its goal rank.
  std::size_t queries = 0;
  for (const auto& r : csv(a / "best_paths.csv")) {
    if (r[0] == "task") continue;
    ASSERT_TRUE(shortest.count(r[1])) << r[1];
    EXPECT_EQ(std::stod(r[2]), shortest[r[1]].first) << r[1];
    EXPECT_EQ(r[3], shortest[r[1]].second) << r[1];
    ++queries;
  }
  EXPECT_EQ(queries, shortest.size());
  EXPECT_NE(summary.find("- `cubicle`: the best known path (the shortest of every run here) ends "
                         "at the closest goal on "),
            std::string::npos)
      << summary;
}

// Issue 17: every solved run keeps its path at the last checkpoint (DIR/paths/, the length of
// its row to 1e-9 rad), and `report --view` draws one query's median paths into DIR/view.html,
// which summary.md links.
TEST_F(Compare, KeepsEachSolvedRunsPathAndDrawsTheSweepsPage) {
  const fs::path a = scratch() / "vine_a";
  std::size_t solved = 0;
  for (const auto& r : csv(a / "runs.csv")) {
    if (r.size() < 11 || r[0] == "task" || r[8] != "1000") continue;
    // TASK.QUERY.PLANNER.SELECT.N.SEED.csv, '*' in a planner's name as "_star", '+' "_plus".
    std::string planner;
    for (char c : r[2]) {
      planner += c == '*'   ? std::string("_star")
                 : c == '+' ? std::string("_plus")
                            : std::string(1, c);
    }
    const fs::path file =
        a / "paths" /
        ("vine." + r[1] + "." + planner + "." + r[3] + "." + r[4] + "." + r[6] + ".csv");
    EXPECT_EQ(fs::exists(file), r[9] == "1") << file;
    if (r[9] != "1" || !fs::exists(file)) continue;
    ++solved;
    const auto rows = csv(file);
    ASSERT_GE(rows.size(), 3u) << file;
    EXPECT_EQ(rows[0][0], "q1");
    double length = 0.0;
    for (std::size_t i = 2; i < rows.size(); ++i) {
      double d2 = 0.0;
      for (std::size_t j = 0; j < 6; ++j) {
        const double d = std::stod(rows[i][j]) - std::stod(rows[i - 1][j]);
        d2 += d * d;
      }
      length += std::sqrt(d2);
    }
    EXPECT_NEAR(length, std::stod(r[10]), 1e-9) << file;
  }
  EXPECT_GT(solved, 4u);

  const fs::path v = scratch() / "vine_view";
  fs::remove_all(v);
  fs::copy(a, v, fs::copy_options::recursive);
  Result r = run("report " + v.string() + " --view --view-query 40");
  ASSERT_EQ(exitCode(r), 0) << r.err;
  EXPECT_NE(r.out.find("wrote " + (v / "view.html").string() + "\n"), std::string::npos) << r.out;
  const std::string page = slurp(v / "view.html");
  // Query 40's closest runs at N = 3 and N = 1, each planner's one seed: up to four paths,
  // one for each such run that solved.
  std::size_t drawn = 0;
  for (const auto& row : csv(a / "runs.csv")) {
    if (row.size() > 9 && row[1] == "40" && row[3] == "closest" && row[8] == "1000" &&
        row[9] == "1") {
      ++drawn;
      EXPECT_NE(page.find("\"label\":\"" + row[2] + ", N = " + row[4] + "\""), std::string::npos)
          << row[2];
    }
  }
  EXPECT_GT(drawn, 0u);
  std::size_t labels = 0;
  for (std::size_t at = page.find("\"label\":\""); at != std::string::npos;
       at = page.find("\"label\":\"", at + 1))
    ++labels;
  EXPECT_EQ(labels, drawn);
  EXPECT_NE(slurp(v / "summary.md").find("[The 3D page](view.html)"), std::string::npos);
  // compare without --view keeps the page while it runs nothing new, and removes it, saying so,
  // once it has run another run.
  r = run(sweep("vine", queries("vine"), v));
  ASSERT_EQ(exitCode(r), 0) << r.err;
  EXPECT_TRUE(fs::exists(v / "view.html")) << r.err;
  r =
      run("compare --task vine --query-list 0 --planners 'RRTConnect*+S' --goals 1 --select "
          "closest --seeds 2 --iterations 1000 --jobs 1 --out " +
          v.string());
  ASSERT_EQ(exitCode(r), 0) << r.err;
  EXPECT_FALSE(fs::exists(v / "view.html"));
  EXPECT_NE(r.err.find("multigoal compare: removed " + v.string() +
                       "/view.html (drawn before these runs; --view draws it again)\n"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(slurp(v / "summary.md").find("view.html"), std::string::npos);
  ASSERT_EQ(exitCode(run("report " + v.string() + " --view --view-query 40")), 0);

  // Without the path files the page is not written, in one warning; the report still is.
  // An earlier page goes, so that summary.md links none.
  fs::remove_all(v / "paths");
  r = run("report " + v.string() + " --view");
  EXPECT_EQ(exitCode(r), 0) << r.err;
  EXPECT_FALSE(fs::exists(v / "view.html"));
  EXPECT_NE(r.err.find("multigoal report: warning: view.html not written: no path of query 0 "
                       "to draw in " +
                       v.string() + "\n"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(slurp(v / "summary.md").find("view.html"), std::string::npos);
  // report's --view-query and --task name what the sweep holds: usage errors, nothing redrawn.
  const std::string runs_csv = (v / "runs.csv").string();
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"--view --view-query 7", "--view: query 7: no run of it in " + runs_csv},
           {"--view --view-query 999", "--view: query 999: task vine has 303 queries"},
           {"--view --view-query x", "--view-query: 'x' is not a query index"},
           {"--view --task cubicle", "--view: " + runs_csv + ": no run of task cubicle"},
           {"--task vine", "--task: needs --view"}}) {
    fs::remove(v / "summary.md");
    r = run("report " + v.string() + " " + args);
    EXPECT_EQ(exitCode(r), 2) << args;
    EXPECT_EQ(r.err, "multigoal report: error: " + message + "\n") << args;
    EXPECT_FALSE(fs::exists(v / "summary.md")) << args;
  }
  // A directory that cannot hold the runs' paths is one error before any run.
  fs::remove_all(v);
  fs::create_directories(v);
  std::ofstream(v / "paths") << "not a directory\n";
  r = run(sweep("vine", queries("vine"), v));
  EXPECT_EQ(exitCode(r), 3);
  EXPECT_EQ(r.err, "multigoal compare: error: " + (v / "paths").string() +
                       ": cannot be made a directory (Not a directory)\n");
  EXPECT_FALSE(fs::exists(v / "runs.csv"));
  EXPECT_FALSE(fs::exists(v / "sweep.txt"));
  // --view-query is a query of the sweep, and needs --view.
  r = run(sweep("vine", queries("vine"), v) + " --view --view-query 7");
  EXPECT_EQ(exitCode(r), 2);
  EXPECT_EQ(r.err,
            "multigoal compare: error: --view-query: query 7 is not one of the sweep's queries\n");
  r = run(sweep("vine", queries("vine"), v) + " --view-query 40");
  EXPECT_EQ(exitCode(r), 2);
  EXPECT_EQ(r.err, "multigoal compare: error: --view-query: needs --view\n");
}

// The page's choice, on a runs file made here (one real path, under every run's name): per
// planner and N the median run by length and the shortest, the largest N first, at most eight
// paths, and one warning line for what is left out.
TEST_F(Compare, TheSweepsPageDrawsMediansThenTheShortest) {
  const fs::path a = scratch() / "vine_a", h = scratch() / "vine_by_hand";
  fs::remove_all(h);
  fs::create_directories(h / "paths");
  fs::path real;
  for (const auto& f : fs::directory_iterator(a / "paths")) {
    if (f.path().filename().string().rfind("vine.40.", 0) == 0) real = f.path();
  }
  ASSERT_FALSE(real.empty());
  std::ofstream runs(h / "runs.csv");
  runs << "task,query,planner,select,goals,goal_count,seed,budget,checkpoint,solved,path_length,"
          "execution_time,goal_rank,iterations,time_to_first,elapsed,lower_bound,lower_bound_all\n";
  const auto row = [&](const std::string& planner, int goals, int seed, double length) {
    runs << "vine,40," << planner << ",closest," << goals << "," << goals << "," << seed
         << ",iterations,100,";
    if (length > 0) {
      runs << "1," << length << ",3,1,100,0.1,0.2,1.5,1.5\n";
      fs::copy_file(real, h / "paths" /
                              ("vine.40." + planner + ".closest." + std::to_string(goals) + "." +
                               std::to_string(seed) + ".csv"));
    } else {
      runs << "0,,,,100,,0.2,1.5,1.5\n";
    }
  };
  row("P1", 1, 1, 3.0);  // P1 at N = 1: seed 3 is the median (2 rad), seed 2 the shortest
  row("P1", 1, 2, 1.0);
  row("P1", 1, 3, 2.0);
  row("P1", 1, 4, 4.0);
  row("P1", 5, 1, 0.0);  // P1 at N = 5: none solved
  for (int p = 2; p <= 6; ++p) row("P" + std::to_string(p), 1, 1, 4.0);
  row("P2", 5, 1, 2.5);  // P2 at N = 5: first on the page
  runs.flush();
  const auto labels = [&] {
    const std::string page = slurp(h / "view.html");
    std::vector<std::string> found;
    for (std::size_t at = page.find("\"label\":\""); at != std::string::npos;
         at = page.find("\"label\":\"", at + 1)) {
      found.push_back(page.substr(at + 9, page.find('"', at + 9) - at - 9));
    }
    return found;
  };
  Result r = run("report " + h.string() + " --view");
  ASSERT_EQ(exitCode(r), 0) << r.err;
  EXPECT_EQ(labels(), (std::vector<std::string>{"P2, N = 5", "P1, N = 1, median", "P2, N = 1",
                                                "P3, N = 1", "P4, N = 1", "P5, N = 1", "P6, N = 1",
                                                "P1, N = 1, shortest"}));
  // A path's figures come before its label in the page's JSON (keys in order).
  const std::string page = slurp(h / "view.html");
  const auto figures_of = [&](const std::string& label) {
    const std::size_t at = page.find("\"label\":\"" + label + "\"");
    const std::size_t from = page.rfind("\"label\":", at - 1);
    return page.substr(from == std::string::npos ? 0 : from, at - from);
  };
  EXPECT_NE(figures_of("P1, N = 1, median")
                .find("[\"seed\",\"3\"],[\"run\",\"median of 4 solved (4 runs)\"]"),
            std::string::npos);
  EXPECT_NE(figures_of("P1, N = 1, shortest")
                .find("[\"seed\",\"2\"],[\"run\",\"shortest of 4 solved (4 runs)\"]"),
            std::string::npos);
  EXPECT_EQ(r.err, "multigoal report: warning: P1, N = 5: no solved run of query 40 to draw\n");
  // Three planners more: past eight paths, the shortest and the last medians are left out.
  for (int p = 7; p <= 9; ++p) row("P" + std::to_string(p), 1, 1, 4.0);
  runs.close();
  r = run("report " + h.string() + " --view");
  ASSERT_EQ(exitCode(r), 0) << r.err;
  EXPECT_EQ(labels().size(), 8u);
  EXPECT_EQ(labels().back(), "P7, N = 1");
  EXPECT_NE(r.err.find("multigoal report: warning: 3 paths left out (a page holds at most 8): "
                       "P8, N = 1; P9, N = 1; P1, N = 1, shortest\n"),
            std::string::npos)
      << r.err;
}

// OMPL's own reader (ompl-demos' ompl_benchmark_statistics, from scripts/setup-deps) loads the
// log of both families' runs into its database with the runs and lengths of runs.csv.
TEST_F(Compare, OmplsBenchmarkStatisticsReadsTheLog) {
  const fs::path a = scratch() / "cubicle_a";
  const fs::path db = scratch() / "benchmark.db";
  fs::remove(db);
  const std::string load = "ompl_benchmark_statistics " +
                           (a / "ompl" / "cubicle_closest_3.log").string() + " -d " + db.string() +
                           " >/dev/null 2>&1";
  ASSERT_EQ(std::system(load.c_str()), 0) << load;
  const fs::path answer = scratch() / "benchmark.txt";
  const std::string query = "python3 -c \"import sqlite3; c = sqlite3.connect('" + db.string() +
                            "'); print(*c.execute('select count(*), sum(solved), "
                            "total(solution_length) from runs').fetchone())\" >" +
                            answer.string();
  ASSERT_EQ(std::system(query.c_str()), 0) << query;
  int runs = 0, solved = 0;
  double total = 0.0;
  for (const auto& r : csv(a / "runs.csv")) {
    if (r.size() < 11 || r[0] == "task" || r[3] != "closest" || r[4] != "3" || r[8] != "1000")
      continue;
    ++runs;
    if (r[9] == "1") {
      ++solved;
      total += std::stod(r[10]);
    }
  }
  std::istringstream got(slurp(answer));
  int db_runs = -1, db_solved = -1;
  double db_total = -1.0;
  got >> db_runs >> db_solved >> db_total;
  EXPECT_EQ(db_runs, runs);
  EXPECT_EQ(db_solved, solved);
  EXPECT_NEAR(db_total, total, 1e-9 * std::max(1.0, total));
  EXPECT_EQ(runs, 4);  // 2 queries x (RRTConnect*+S, optimiser-discrete)
}

// summary.csv against the mean, the t interval and the paired improvement computed here.
TEST_F(Compare, SummaryMatchesTheCsvByHand) {
  const fs::path a = scratch() / "vine_a";
  std::map<std::string, std::vector<double>> lengths;  // group -> solved lengths
  std::map<std::string, double> one;                   // "planner,select,query" -> N = 1 length
  std::map<std::string, std::vector<double>> gains;    // group -> paired % shorter
  const auto rows = csv(a / "runs.csv");
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto& r = rows[i];
    if (r[8] != "1000" || r[9] != "1") continue;
    lengths[r[2] + "," + r[3] + "," + r[4]].push_back(std::stod(r[10]));
    if (r[4] == "1") one[r[2] + "," + r[3] + "," + r[1]] = std::stod(r[10]);
  }
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto& r = rows[i];
    if (r[8] != "1000" || r[9] != "1" || r[4] != "3") continue;
    const auto base = one.find(r[2] + "," + r[3] + "," + r[1]);
    if (base != one.end())
      gains[r[2] + "," + r[3] + ",3"].push_back(100.0 * (1.0 - std::stod(r[10]) / base->second));
  }
  const auto summary = csv(a / "summary.csv");
  ASSERT_GT(summary.size(), 1u);
  EXPECT_EQ(summary[0][9], "length_mean");
  int checked = 0;
  for (std::size_t i = 1; i < summary.size(); ++i) {
    const auto& s = summary[i];
    if (s[6] != "1000") continue;
    const std::string group = s[1] + "," + s[2] + "," + s[3];
    const auto& v = lengths[group];
    EXPECT_EQ(s[8], std::to_string(v.size())) << group;
    if (v.empty()) continue;
    double mean = 0.0;
    for (double x : v) mean += x;
    mean /= static_cast<double>(v.size());
    EXPECT_NEAR(std::stod(s[9]), mean, 1e-12) << group;
    if (v.size() == 2) {
      // t(0.975, 1) = 12.706205: the half-width is 12.706205 |a - b| / 2.
      EXPECT_NEAR(std::stod(s[10]), 12.706205 * std::abs(v[0] - v[1]) / 2.0, 1e-5) << group;
    }
    const auto g = gains.find(group);
    if (g != gains.end()) {
      double m = 0.0;
      for (double x : g->second) m += x;
      EXPECT_NEAR(std::stod(s[13]), m / static_cast<double>(g->second.size()), 1e-9) << group;
    }
    ++checked;
  }
  EXPECT_GE(checked, 2);
  // `report` redraws the same summary from the CSV.
  const std::string before = slurp(a / "summary.csv");
  const Result r = run("report " + a.string());
  ASSERT_EQ(exitCode(r), 0) << r.err;
  EXPECT_EQ(slurp(a / "summary.csv"), before);
  EXPECT_NE(r.out.find("| vine | RRTConnect*+S | random | 3 |"), std::string::npos) << r.out;
}

TEST_F(Compare, ShardsMergeIntoTheWholeSweep) {
  const fs::path s0 = scratch() / "shard0", s1 = scratch() / "shard1", m = scratch() / "merged";
  for (const auto& [shard, dir] : {std::pair{"0/2", s0}, std::pair{"1/2", s1}}) {
    const Result r =
        run(sweep("cubicle", queries("cubicle"), dir) + " --shard " + shard + " --no-report");
    ASSERT_EQ(exitCode(r), 0) << r.err;
  }
  EXPECT_EQ(deterministic(s0 / "runs.csv").size(), 8u * 4);
  const Result r = run("merge " + s0.string() + " " + s1.string() + " --out " + m.string());
  ASSERT_EQ(exitCode(r), 0) << r.err;
  EXPECT_EQ(deterministic(m / "runs.csv"), deterministic(scratch() / "cubicle_a" / "runs.csv"));
  // Each run's path file comes along from its shard.
  std::size_t paths = 0;
  for (const fs::path& shard : {s0, s1}) {
    for (const auto& f : fs::directory_iterator(shard / "paths")) {
      ++paths;
      EXPECT_EQ(slurp(m / "paths" / f.path().filename()), slurp(f.path())) << f.path();
    }
  }
  EXPECT_GT(paths, 0u);
  EXPECT_EQ(static_cast<std::size_t>(
                std::distance(fs::directory_iterator(m / "paths"), fs::directory_iterator())),
            paths);
  // A run's path comes from whichever input has it: a copy of a shard without its paths,
  // merged first into the shard itself, leaves every path file there.
  const fs::path bare = scratch() / "shard0_bare";
  fs::remove_all(bare);
  fs::copy(s0, bare, fs::copy_options::recursive);
  fs::remove_all(bare / "paths");
  std::ofstream(s0 / "view.html") << "an earlier page\n";  // merged runs are other runs: it goes
  const auto before = std::distance(fs::directory_iterator(s0 / "paths"), fs::directory_iterator());
  ASSERT_EQ(exitCode(run("merge " + bare.string() + " " + s0.string() + " --out " + s0.string())),
            0);
  EXPECT_EQ(std::distance(fs::directory_iterator(s0 / "paths"), fs::directory_iterator()), before);
  EXPECT_FALSE(fs::exists(s0 / "view.html"));
  // A shard given twice (or as its runs.csv) merges to the same result: its runs agree.
  const fs::path m2 = scratch() / "merged2";
  ASSERT_EQ(exitCode(run("merge " + s0.string() + " " + (s1 / "runs.csv").string() + " " +
                         s0.string() + " --out " + m2.string())),
            0);
  EXPECT_EQ(slurp(m2 / "runs.csv"), slurp(m / "runs.csv"));

  // The same run with other rows (another measured time here) is refused, naming the run.
  const fs::path other = scratch() / "shard0_other";
  fs::create_directories(other);
  fs::copy_file(s0 / "sweep.txt", other / "sweep.txt");
  std::string text = slurp(s0 / "runs.csv");
  const std::size_t row2 = text.find('\n') + 1;
  const std::size_t elapsed = [&] {  // the 16th field of the first row
    std::size_t at = row2;
    for (int i = 0; i < 15; ++i) at = text.find(',', at) + 1;
    return at;
  }();
  text.insert(elapsed, "9");
  std::ofstream(other / "runs.csv") << text;
  const fs::path bad = scratch() / "merged_bad";
  Result e = run("merge " + s0.string() + " " + other.string() + " --out " + bad.string());
  EXPECT_EQ(exitCode(e), 3);
  EXPECT_NE(e.err.find((other / "runs.csv").string() + ": run "), std::string::npos) << e.err;
  EXPECT_NE(e.err.find(" differs from the same run in "), std::string::npos) << e.err;
  // A mistyped shard is not its parent directory; a shard without runs is not empty.
  e = run("merge " + (scratch() / "shard9").string() + " --out " + bad.string());
  EXPECT_EQ(exitCode(e), 3);
  EXPECT_NE(e.err.find("shard9: not a sweep directory or its runs.csv"), std::string::npos)
      << e.err;
  fs::remove(other / "runs.csv");
  e = run("merge " + s0.string() + " " + other.string() + " --out " + bad.string());
  EXPECT_EQ(exitCode(e), 3);
  EXPECT_NE(e.err.find("runs.csv: missing (no runs yet)"), std::string::npos) << e.err;
  EXPECT_FALSE(fs::exists(bad / "runs.csv"));
}

// The scratch directory goes when the tests are done.
TEST(CompareErrors, OneLineMessagesAndExitCodes) {
  const fs::path d = scratch() / "errors";
  Result r = run("compare --task cubicle --goals 0 --out " + d.string());
  EXPECT_EQ(exitCode(r), 2);
  EXPECT_EQ(r.err, "multigoal compare: error: --goals: '0' is not a count >= 1 or 'all'\n");
  r = run("compare --task cubicle --planners RRTConnect,Nope --out " + d.string());
  EXPECT_EQ(exitCode(r), 2);
  EXPECT_EQ(r.err.rfind("multigoal compare: error: --planners: unknown planner 'Nope'", 0), 0u)
      << r.err;
  r = run("compare --task cubicle --checkpoints 1,0.5 --out " + d.string());
  EXPECT_EQ(exitCode(r), 2);
  r = run("compare --task cubicle --shard 2/2 --out " + d.string());
  EXPECT_EQ(exitCode(r), 2);
  EXPECT_EQ(r.err,
            "multigoal compare: error: --shard: '2/2' is not I/N with 0 <= I < N <= 1000000\n");
  EXPECT_FALSE(fs::exists(d / "runs.csv"));
  r = run("report " + (scratch() / "nothing").string());
  EXPECT_EQ(exitCode(r), 3);
  EXPECT_EQ(r.err, "multigoal report: error: " + (scratch() / "nothing" / "runs.csv").string() +
                       ": cannot be read\n");
  // A torn runs file is named with its line.
  fs::create_directories(scratch() / "bad");
  std::ofstream(scratch() / "bad" / "runs.csv")
      << "task,query,planner,select,goals,goal_count,seed,budget,checkpoint,solved,path_length,"
         "execution_time,goal_rank,iterations,time_to_first,elapsed,lower_bound,lower_bound_all\n"
         "cubicle,0,P\n";
  r = run("report " + (scratch() / "bad").string());
  EXPECT_EQ(exitCode(r), 3);
  EXPECT_NE(r.err.find("runs.csv:2: expected 18 fields, found 3"), std::string::npos) << r.err;
  // Data never becomes code: a label that would end a gnuplot string and call system() (a shard
  // from another host, edited) is refused before anything is plotted.
  const fs::path evil = scratch() / "evil";
  fs::create_directories(evil);
  {
    std::ofstream out(evil / "runs.csv");
    out << "task,query,planner,select,goals,goal_count,seed,budget,checkpoint,solved,path_length,"
           "execution_time,goal_rank,iterations,time_to_first,elapsed,lower_bound,lower_bound_all\n"
        << "cubicle,0,X'; system(\"touch " << (evil / "PWNED").string()
        << "\"); print ',closest,1,1,1,iterations,100,1,2,3,1,100,0.1,0.2,1.5,1.5\n";
  }
  r = run("report " + evil.string());
  EXPECT_EQ(exitCode(r), 3);
  EXPECT_NE(r.err.find("runs.csv:2: planner: 'X'; system("), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("holds a character other than letters, digits and _+*.#=-"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(evil / "PWNED"));
  EXPECT_FALSE(fs::exists(evil / "plots"));
}

// Issue 15, items 7 and 8: nothing lost, nothing counted twice.
TEST(CompareErrors, SweepDirectoriesNeitherLoseNorDuplicateRows) {
  const std::string tiny =
      "compare --task cubicle --queries 1 --planners 'RRTConnect*+S' --goals 1 --select closest "
      "--iterations 100 --no-report";
  const std::string header =
      "task,query,planner,select,goals,goal_count,seed,budget,checkpoint,"
      "solved,path_length,execution_time,goal_rank,iterations,time_to_"
      "first,elapsed,lower_bound,lower_bound_all";
  // A 0-byte runs.csv (a disk that filled up) is started again with its header.
  const fs::path empty = scratch() / "empty";
  fs::create_directories(empty);
  std::ofstream(empty / "runs.csv").close();
  Result r = run(tiny + " --out " + empty.string());
  ASSERT_EQ(exitCode(r), 0) << r.err;
  const auto rows = csv(empty / "runs.csv");
  ASSERT_EQ(rows.size(), 1u + 4u);  // the header and one run at four checkpoints
  EXPECT_EQ(rows[0][0], "task");
  // Rows without their sweep.txt could be another budget's: refused.
  const fs::path orphan = scratch() / "orphan";
  fs::create_directories(orphan);
  fs::copy_file(empty / "runs.csv", orphan / "runs.csv");
  r = run(tiny + " --out " + orphan.string());
  EXPECT_EQ(exitCode(r), 3);
  EXPECT_EQ(r.err, "multigoal compare: error: " + (orphan / "runs.csv").string() +
                       ": no sweep.txt beside it, so its budget and checkpoints are unknown; use "
                       "another --out, or restore sweep.txt\n");
  EXPECT_FALSE(fs::exists(orphan / "sweep.txt"));
  // One writer per directory: a second sweep (here, a lock the test holds) is refused.
  const fs::path busy = scratch() / "busy";
  fs::create_directories(busy);
  const int fd = ::open((busy / ".multigoal.lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX), 0);
  ASSERT_EQ(::write(fd, "4242\n", 5), 5);
  r = run(tiny + " --out " + busy.string());
  EXPECT_EQ(exitCode(r), 3);
  EXPECT_EQ(r.err, "multigoal compare: error: " + busy.string() +
                       ": another multigoal process (pid 4242) is writing this directory; wait "
                       "for it or use another directory\n");
  r = run("merge " + empty.string() + " --out " + busy.string());
  EXPECT_EQ(exitCode(r), 3);
  EXPECT_FALSE(fs::exists(busy / "runs.csv"));
  ::close(fd);  // released: the sweep runs
  r = run(tiny + " --out " + busy.string());
  EXPECT_EQ(exitCode(r), 0) << r.err;
  // Counts beyond their type, a query twice.
  const std::pair<const char*, const char*> usage[] = {
      {"--query-list 0,0",
       "--query-list: query 0 is given twice (each run would be written "
       "twice)"},
      {"--shard 0/4294967297", "--shard: '0/4294967297' is not I/N with 0 <= I < N <= 1000000"},
      {"--jobs 4294967297", "--jobs: '4294967297' is not a count from 1 to 1024"},
      {"--seeds 0-9223372036854775807",
       "--seeds: '0-9223372036854775807' has more than 1000000 seeds"},
      // Issue 32: a value given twice listed its runs twice, and the directory was refused after.
      {"--seeds 1,1", "--seeds: '1' is given twice (each run would be written twice)"},
      // Issue 32: --checkpoints used to override the budget without a word.
      {"--checkpoints 10,50",
       "--checkpoints: the last, 50, is the budget, but --iterations is 100: give one, or make "
       "them agree"},
  };
  for (const auto& [option, message] : usage) {
    r = run(tiny + " " + option + " --out " + (scratch() / "usage").string());
    EXPECT_EQ(exitCode(r), 2) << option;
    EXPECT_EQ(r.err, std::string("multigoal compare: error: ") + message + "\n") << option;
  }
  // Issue 32: a million seeds of four queries: refused before the run list is made.
  r =
      run("compare --task cubicle --queries 4 --planners 'RRTConnect*+S' --goals 1 --select "
          "closest --seeds 1-1000000 --iterations 100 --no-report --out " +
          (scratch() / "usage").string());
  EXPECT_EQ(exitCode(r), 2);
  EXPECT_EQ(r.err,
            "multigoal compare: error: the sweep: 4000000 runs (queries x planners x selections x "
            "N x seeds = 4 x 1 x 1 x 1 x 1000000), more than the 1000000 one sweep lists\n");
  EXPECT_FALSE(fs::exists(scratch() / "usage"));
  // The report refuses figures that are not figures, and a run counted twice.
  const std::string good =
      "cubicle,0,RRTConnect*+S,closest,1,1,1,iterations,100,1,2,3,1,100,0.1,"
      "0.2,1.5,1.5";
  const std::pair<std::string, std::string> reports[] = {
      {"cubicle,0,RRTConnect*+S,closest,1,1,1,iterations,100,1,nan,3,1,100,0.1,0.2,1.5,1.5",
       "runs.csv:2: path_length: 'nan' is not a finite number >= 0"},
      {"cubicle,0,RRTConnect*+S,closest,1,1,1,iterations,100,1,2,inf,1,100,0.1,0.2,1.5,1.5",
       "runs.csv:2: execution_time: 'inf' is not a finite number >= 0"},
      {"cubicle,0,RRTConnect*+S,closest,1,1,1,iterations,100,1,-2,3,1,100,0.1,0.2,1.5,1.5",
       "runs.csv:2: path_length: '-2' is not a finite number >= 0"},
      {good + "\n" + good,
       "runs.csv:3: run cubicle/0/RRTConnect*+S/closest/1/1 at checkpoint "
       "100 is already on line 2 (a run counted twice)"},
  };
  for (const auto& [content, message] : reports) {
    const fs::path d = scratch() / "figures";
    fs::create_directories(d);
    std::ofstream(d / "runs.csv") << header << "\n" << content << "\n";
    r = run("report " + d.string());
    EXPECT_EQ(exitCode(r), 3) << message;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(d / "summary.csv"));
  }
}

// Issue 32, item 1: a run is known by its task's content, not its name. The generator's second
// seed is also named "cubicle", and its query 3 is another query than the built-in task's: a
// sweep of it into a directory of the built-in task's runs is refused (it used to report the
// old task's result as the new one's), and so is a merge of the two. A copy of the built-in
// task under another path is the same task and resumes.
TEST(CompareErrors, ATaskIsKnownByItsContentNotItsName) {
  const fs::path second = scratch() / "cub2.yaml";
  Result r = run("generate-task --kind cubicle --seed 2 --out " + second.string());
  ASSERT_EQ(exitCode(r), 0) << r.err;
  auto tiny = [](const std::string& task, const fs::path& dir) {
    return "compare --task " + task +
           " --query-list 3 --planners 'RRTConnect*+S' --goals 1 "
           "--select closest --iterations 100 --no-report --out " +
           dir.string();
  };
  const fs::path dir = scratch() / "by_content";
  r = run(tiny("cubicle", dir));
  ASSERT_EQ(exitCode(r), 0) << r.err;
  const std::string description = slurp(dir / "sweep.txt");
  const auto at = description.find("\ntask: ");
  ASSERT_NE(at, std::string::npos) << description;
  const std::string digest = description.substr(at + 7, 16);
  const auto rows = csv(dir / "runs.csv");
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0].back(), "task_digest");
  for (std::size_t i = 1; i < rows.size(); ++i) EXPECT_EQ(rows[i].back(), digest);
  // `plan` names the same task by the same digest.
  r = run("plan --task cubicle --query 3 --iterations 100 --out " + (scratch() / "plan3").string());
  EXPECT_NE(slurp(scratch() / "plan3" / "summary.json").find("\"task_digest\": \"" + digest + "\""),
            std::string::npos);

  const std::string before = slurp(dir / "runs.csv");
  r = run(tiny(second.string(), dir));
  EXPECT_EQ(exitCode(r), 3);
  EXPECT_EQ(r.err.rfind("multigoal compare: error: " + (dir / "sweep.txt").string() +
                            ": this directory holds runs of another task (content digest " +
                            digest + " against ",
                        0),
            0u)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
  EXPECT_EQ(slurp(dir / "runs.csv"), before) << "nothing run, nothing written";

  const fs::path copy = scratch() / "shelf_copy.yaml";
  const char* data = std::getenv("MULTIGOAL_DATA_DIR");  // ctest sets it
  ASSERT_NE(data, nullptr);
  fs::copy_file(fs::path(data) / "tasks" / "cubicle.yaml", copy);
  r = run(tiny(copy.string(), dir));
  EXPECT_EQ(exitCode(r), 0) << r.err;
  EXPECT_NE(r.err.find("1/1 runs (1 from before)"), std::string::npos) << r.err;
  // The same content under another name: every run's key holds the name, so it is refused
  // rather than run again beside the old runs.
  std::string renamed_text = slurp(copy);
  renamed_text.replace(renamed_text.find("name: cubicle"), 13, "name: shelf");
  const fs::path renamed = scratch() / "shelf_renamed.yaml";
  std::ofstream(renamed) << renamed_text;
  r = run(tiny(renamed.string(), dir));
  EXPECT_EQ(exitCode(r), 3) << r.err;
  EXPECT_NE(r.err.find("holds runs of the same task under another name ('cubicle', not 'shelf'"),
            std::string::npos)
      << r.err;

  const fs::path other = scratch() / "by_content_2";
  ASSERT_EQ(exitCode(run(tiny(second.string(), other))), 0);
  r = run("merge " + dir.string() + " " + other.string() + " --out " +
          (scratch() / "by_content_merged").string());
  EXPECT_EQ(exitCode(r), 3);
  EXPECT_NE(r.err.find(": it holds runs of another task (content digest "), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(" against " + digest + ")"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(scratch() / "by_content_merged" / "runs.csv"));
}

// Issue 32, item 9: nothing inside a sweep directory is followed as a link. A link planted there
// (paths/, ompl/, plots/, runs.csv, view.html, a run's path file; a shard's paths/ that merge
// reads) is refused in one line, and nothing is written where it points.
TEST(CompareErrors, LinksInASweepDirectoryAreNeverFollowed) {
  const fs::path elsewhere = scratch() / "elsewhere";
  fs::create_directories(elsewhere);
  std::ofstream(elsewhere / "victim.csv") << "keep\n";
  auto tiny = [](const fs::path& dir, const std::string& queries = "12",
                 const std::string& extra = "") {
    return "compare --task cubicle --query-list " + queries +
           " --planners 'RRTConnect*+S' --goals 1 "
           "--select closest --iterations 2000 --out " +
           dir.string() + extra;
  };
  // A good sweep to plant links beside.
  const fs::path good = scratch() / "links_good";
  ASSERT_EQ(exitCode(run(tiny(good))), 0);
  std::string path_file;
  for (const auto& e : fs::directory_iterator(good / "paths")) path_file = e.path().filename();
  ASSERT_FALSE(path_file.empty()) << "query 12 solved, so its path is kept";

  struct Case {
    std::string name;  // what is a link
    std::string target;
    bool directory;
  };
  for (const Case& c :
       {Case{"paths", "", true}, Case{"ompl", "", true}, Case{"plots", "", true},
        Case{"runs.csv", "victim.csv", false}, Case{"view.html", "victim.csv", false},
        Case{"paths/" + path_file, "victim.csv", false}}) {
    const fs::path dir = scratch() / ("links_" + fileName(c.name));
    fs::remove_all(dir);
    fs::copy(good, dir, fs::copy_options::recursive);
    fs::remove_all(dir / c.name);
    fs::create_symlink(c.directory ? elsewhere : elsewhere / c.target, dir / c.name);
    // A second query: a run to write (and, for runs.csv, a file to append to).
    const Result r = run(tiny(dir, "12,3", " --view"));
    EXPECT_EQ(exitCode(r), 3) << c.name << "\n" << r.err;
    EXPECT_NE(r.err.find(": a symbolic link, not followed"), std::string::npos) << c.name << r.err;
    // Refused before any run: no progress line, the error alone.
    EXPECT_EQ(r.err, "multigoal compare: error: " + (dir / c.name).string() +
                         ": a symbolic link, not followed\n");
    EXPECT_EQ(slurp(elsewhere / "victim.csv"), "keep\n") << c.name;
    EXPECT_EQ(std::distance(fs::directory_iterator(elsewhere), fs::directory_iterator{}), 1)
        << c.name << ": something was written where the link points";
  }
  // merge reads a shard's files as they are: a linked paths/ there is refused too.
  const fs::path shard = scratch() / "links_shard";
  fs::remove_all(shard);
  fs::copy(good, shard, fs::copy_options::recursive);
  fs::remove_all(shard / "paths");
  fs::create_symlink(elsewhere, shard / "paths");
  const Result m =
      run("merge " + shard.string() + " --out " + (scratch() / "links_merged").string());
  EXPECT_EQ(exitCode(m), 3) << m.err;
  EXPECT_EQ(m.err, "multigoal merge: error: " + (shard / "paths").string() +
                       ": a symbolic link, not followed\n");
  EXPECT_FALSE(fs::exists(scratch() / "links_merged" / "runs.csv"));
}

// Issue 32: an empty shard is merged with a word about it; a task name with a newline is
// refused in one line.
TEST(CompareErrors, AnEmptyShardIsSaidAndANewlineStaysInItsLine) {
  const fs::path good = scratch() / "shard_good";
  const std::string sweep =
      "compare --task cubicle --query-list 3 --planners 'RRTConnect*+S' --goals 1 --select "
      "closest --iterations 100 --no-report --out ";
  ASSERT_EQ(exitCode(run(sweep + good.string())), 0);
  const fs::path empty = scratch() / "shard_empty";
  fs::create_directories(empty);
  fs::copy_file(good / "sweep.txt", empty / "sweep.txt");
  const std::string runs = slurp(good / "runs.csv");
  std::ofstream(empty / "runs.csv") << runs.substr(0, runs.find('\n') + 1);  // the header alone
  Result r = run("merge " + good.string() + " " + empty.string() + " --out " +
                 (scratch() / "shard_merged").string());
  EXPECT_EQ(exitCode(r), 0) << r.err;
  EXPECT_EQ(r.err, "multigoal merge: warning: " + (empty / "runs.csv").string() +
                       ": no runs (an empty shard?)\n");
  EXPECT_EQ(csv(scratch() / "shard_merged" / "runs.csv").size(), 5u);

  const fs::path named = scratch() / "newline_task.yaml";
  const char* data = std::getenv("MULTIGOAL_DATA_DIR");
  ASSERT_NE(data, nullptr);
  std::string text = slurp(fs::path(data) / "tasks" / "cubicle.yaml");
  text.replace(text.find("name: cubicle"), 13, "name: \"cub\\nicle\"");
  std::ofstream(named) << text;
  r = run("compare --task " + named.string() +
          " --queries 1 --planners 'RRTConnect*+S' --goals 1 "
          "--select closest --iterations 100 --out " +
          (scratch() / "newline").string());
  EXPECT_EQ(exitCode(r), 2) << r.err;
  EXPECT_NE(r.err.find("'cub?icle' holds a character other than"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

// Issue 15, item 9: an interrupt while gnuplot draws (system() leaves the signal to gnuplot
// and its shell) is reported as one, 128 + the signal, with no temporary plot left behind.
TEST(CompareErrors, AnInterruptedReportSaysSo) {
  const fs::path d = scratch() / "interrupted";
  Result r = run(
      "compare --task cubicle --queries 1 --planners 'RRTConnect*+S' --goals 1 --select closest "
      "--iterations 100 --no-report --out " +
      d.string());
  ASSERT_EQ(exitCode(r), 0) << r.err;
  // A gnuplot that is interrupted as Ctrl-C would: its shell and itself.
  const fs::path bin = scratch() / "interrupting_bin";
  fs::create_directories(bin);
  std::ofstream(bin / "gnuplot") << "#!/bin/sh\nkill -INT $PPID\nkill -INT $$\n";
  fs::permissions(bin / "gnuplot", fs::perms::owner_all);
  r = run("report " + d.string(), "PATH=" + bin.string() + ":$PATH");
  EXPECT_EQ(exitCode(r), 128 + SIGINT);
  EXPECT_EQ(r.err,
            "multigoal report: interrupted (signal 2); every file written is complete, run it "
            "again to finish\n");
  EXPECT_EQ(r.out, "");
  for (const auto& entry : fs::directory_iterator(d / "plots")) {
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
  }
}

}  // namespace
