#include "multigoal/comparison/statistics.h"

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <tuple>

#include "format.h"
#include "multigoal/core/number_parsing.h"
#include "multigoal/core/random.h"

namespace multigoal::comparison {

Interval meanInterval(const std::vector<double>& values) {
  Interval r;
  r.n = values.size();
  if (values.empty()) {
    r.mean = r.half_width = std::numeric_limits<double>::quiet_NaN();
    return r;
  }
  double sum = 0.0;
  for (double v : values) sum += v;
  r.mean = sum / static_cast<double>(r.n);
  if (r.n < 2) {
    r.half_width = std::numeric_limits<double>::quiet_NaN();
    return r;
  }
  double squares = 0.0;
  for (double v : values) squares += (v - r.mean) * (v - r.mean);
  const double sd = std::sqrt(squares / static_cast<double>(r.n - 1));
  const boost::math::students_t t(static_cast<double>(r.n - 1));
  r.half_width = boost::math::quantile(t, 0.975) * sd / std::sqrt(static_cast<double>(r.n));
  return r;
}

Bounds bootstrapInterval(const std::vector<double>& values, std::size_t resamples,
                         std::uint64_t seed) {
  Bounds b;
  const std::size_t n = values.size();
  if (n < 2 || resamples == 0) return b;
  Random rng(seed);
  std::vector<double> means(resamples);
  for (double& m : means) {
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) sum += values[rng.index(n)];
    m = sum / static_cast<double>(n);
  }
  std::sort(means.begin(), means.end());
  // The percentiles by linear interpolation between order statistics.
  const auto at = [&](double p) {
    const double x = p * static_cast<double>(resamples - 1);
    const auto i = static_cast<std::size_t>(std::floor(x));
    const std::size_t j = std::min(i + 1, resamples - 1);
    return means[i] + (x - static_cast<double>(i)) * (means[j] - means[i]);
  };
  b.lo = at(0.025);
  b.hi = at(0.975);
  return b;
}

Bounds wilsonInterval(std::size_t successes, std::size_t n) {
  Bounds b;
  if (n == 0) return b;
  constexpr double z = 1.959963984540054;  // the normal's 97.5th percentile
  const double nn = static_cast<double>(n);
  const double p = static_cast<double>(successes) / nn;
  const double denominator = 1.0 + z * z / nn;
  const double centre = (p + z * z / (2.0 * nn)) / denominator;
  const double half = z * std::sqrt(p * (1.0 - p) / nn + z * z / (4.0 * nn * nn)) / denominator;
  b.lo = std::max(0.0, centre - half);
  b.hi = std::min(1.0, centre + half);
  return b;
}

double tTestPValue(const std::vector<double>& values) {
  const Interval i = meanInterval(values);
  if (i.n < 2) return std::numeric_limits<double>::quiet_NaN();
  double squares = 0.0;
  for (double v : values) squares += (v - i.mean) * (v - i.mean);
  const double se = std::sqrt(squares / static_cast<double>(i.n - 1) / static_cast<double>(i.n));
  if (!(se > 0.0)) return i.mean == 0.0 ? 1.0 : 0.0;
  const boost::math::students_t t(static_cast<double>(i.n - 1));
  return 2.0 * boost::math::cdf(boost::math::complement(t, std::abs(i.mean) / se));
}

std::vector<double> holmAdjusted(const std::vector<double>& p) {
  std::vector<std::size_t> tests;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (std::isfinite(p[i])) tests.push_back(i);
  }
  std::stable_sort(tests.begin(), tests.end(),
                   [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  std::vector<double> adjusted(p.size(), std::numeric_limits<double>::quiet_NaN());
  const std::size_t m = tests.size();
  double running = 0.0;
  for (std::size_t k = 0; k < m; ++k) {
    running = std::max(running, std::min(1.0, static_cast<double>(m - k) * p[tests[k]]));
    adjusted[tests[k]] = running;
  }
  return adjusted;
}

namespace {

// Nearest-rank percentile of sorted values.
double percentile(std::vector<double> v, double p) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const auto k = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size())));
  return v[std::min(v.size() - 1, k == 0 ? 0 : k - 1)];
}

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

using GroupKey =
    std::tuple<std::string, std::string, goalsets::Selection, GoalCount, BudgetUnit, double>;

}  // namespace

std::vector<Summary> summarise(const std::vector<Row>& rows) {
  // Groups in first-seen order; within a task, planner and selection the N = 1 rows are the
  // baseline of the improvement, matched by (query, seed).
  std::vector<GroupKey> order;
  std::map<GroupKey, std::vector<const Row*>> groups;
  for (const Row& r : rows) {
    const GroupKey k{r.key.task, r.key.planner, r.key.select, r.key.goals, r.budget, r.checkpoint};
    auto& g = groups[k];
    if (g.empty()) order.push_back(k);
    g.push_back(&r);
  }
  std::vector<Summary> out;
  for (const GroupKey& k : order) {
    const auto& g = groups.at(k);
    Summary s;
    std::tie(s.task, s.planner, s.select, s.goals, s.budget, s.checkpoint) = k;
    s.runs = g.size();
    std::vector<double> lengths, times, ranks, firsts, gaps, gaps_all;
    double goal_sum = 0.0;
    for (const Row* r : g) {
      goal_sum += static_cast<double>(r->goal_count);
      if (!r->solved) continue;
      ++s.solved;
      lengths.push_back(r->path_length);
      times.push_back(r->execution_time);
      ranks.push_back(r->goal_rank);
      if (r->time_to_first >= 0.0) firsts.push_back(r->time_to_first);
      if (r->lower_bound > 0.0) gaps.push_back(r->path_length / r->lower_bound);
      if (r->lower_bound_all > 0.0) gaps_all.push_back(r->path_length / r->lower_bound_all);
    }
    s.gap = meanInterval(gaps);
    s.gap_all = meanInterval(gaps_all);
    s.goal_count = goal_sum / static_cast<double>(g.size());
    s.length = meanInterval(lengths);
    s.execution_time = meanInterval(times);
    s.time_to_first = meanInterval(firsts);
    s.median_rank = median(ranks);
    s.rank_90 = percentile(ranks, 0.9);
    const GroupKey base{s.task, s.planner, s.select, GoalCount(1), s.budget, s.checkpoint};
    std::vector<double> dl, dt;
    if (const auto it = groups.find(base); it != groups.end()) {
      std::map<std::pair<std::size_t, std::uint64_t>, const Row*> one;
      for (const Row* r : it->second) {
        if (r->solved) one[{r->key.query, r->key.seed}] = r;
      }
      for (const Row* r : g) {
        const auto b = one.find({r->key.query, r->key.seed});
        if (!r->solved || b == one.end()) continue;
        if (b->second->path_length > 0.0) {
          dl.push_back(100.0 * (1.0 - r->path_length / b->second->path_length));
        }
        if (b->second->execution_time > 0.0) {
          dt.push_back(100.0 * (1.0 - r->execution_time / b->second->execution_time));
        }
      }
    }
    s.length_improvement = meanInterval(dl);
    s.time_improvement = meanInterval(dt);
    s.success = wilsonInterval(s.solved, s.runs);
    if (s.goals != GoalCount(1)) {  // N = 1 is the baseline, no comparison
      s.length_improvement_bootstrap = bootstrapInterval(dl);
      s.time_improvement_bootstrap = bootstrapInterval(dt);
      s.length_improvement_p = tTestPValue(dl);
      s.time_improvement_p = tTestPValue(dt);
    }
    out.push_back(s);
  }
  // Holm's adjustment within each family: a task's planner and selection, over N and
  // checkpoints (the claims a reader compares across a figure).
  std::map<std::tuple<std::string, std::string, goalsets::Selection, BudgetUnit>,
           std::vector<std::size_t>>
      families;
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (out[i].goals == GoalCount(1)) continue;
    families[{out[i].task, out[i].planner, out[i].select, out[i].budget}].push_back(i);
  }
  for (const auto& [family, members] : families) {
    std::vector<double> pl, pt;
    for (std::size_t i : members) {
      pl.push_back(out[i].length_improvement_p);
      pt.push_back(out[i].time_improvement_p);
    }
    const std::vector<double> hl = holmAdjusted(pl), ht = holmAdjusted(pt);
    for (std::size_t k = 0; k < members.size(); ++k) {
      out[members[k]].length_improvement_p_holm = hl[k];
      out[members[k]].time_improvement_p_holm = ht[k];
    }
  }
  // A stable, readable order whatever order the runs finished in: task, planner, selection,
  // N (ascending, all last), checkpoint.
  std::stable_sort(out.begin(), out.end(), [&](const Summary& a, const Summary& b) {
    return std::make_tuple(a.task, a.planner, a.select, a.goals, a.checkpoint) <
           std::make_tuple(b.task, b.planner, b.select, b.goals, b.checkpoint);
  });
  return out;
}

namespace {

std::string field(double v) { return std::isfinite(v) ? formatNumber(v) : ""; }

std::string fixed(double v, int digits) { return std::isfinite(v) ? formatFixed(v, digits) : "-"; }

std::string withInterval(const Interval& i, int digits) {
  if (i.n == 0) return "-";
  return fixed(i.mean, digits) +
         (std::isfinite(i.half_width) ? " ± " + fixed(i.half_width, digits) : "");
}

// A paired improvement: mean ± t half-width, its pair count, and a star where it survives
// Holm's adjustment at 5%.
std::string improvement(const Interval& i, double p_holm) {
  if (i.n == 0) return "-";
  return withInterval(i, 1) + " [" + std::to_string(i.n) + "]" +
         (std::isfinite(p_holm) && p_holm < 0.05 ? " *" : "");
}

// solved/runs and Wilson's 95% interval of the rate, in percent.
std::string success(const Summary& m) {
  std::string s = std::to_string(m.solved) + "/" + std::to_string(m.runs);
  if (std::isfinite(m.success.lo)) {
    s += " (" + fixed(100.0 * m.success.lo, 0) + "-" + fixed(100.0 * m.success.hi, 0) + "%)";
  }
  return s;
}

}  // namespace

std::string formatSummaryCsv(const std::vector<Summary>& summaries) {
  std::ostringstream s;
  s << "task,planner,select,goals,goal_count,budget,checkpoint,runs,solved,length_mean,"
       "length_ci95,execution_time_mean,execution_time_ci95,length_improvement_pct,"
       "length_improvement_ci95,time_improvement_pct,time_improvement_ci95,improvement_pairs,"
       "median_rank,rank_p90,time_to_first_mean,time_to_first_ci95,gap_mean,gap_ci95,"
       "gap_all_mean,gap_all_ci95,success_rate,success_ci95_lo,success_ci95_hi,"
       "length_improvement_boot_lo,length_improvement_boot_hi,time_improvement_boot_lo,"
       "time_improvement_boot_hi,length_improvement_p,length_improvement_p_holm,"
       "time_improvement_p,time_improvement_p_holm\n";
  for (const Summary& m : summaries) {
    s << m.task << ',' << m.planner << ',' << goalsets::toString(m.select) << ','
      << m.goals.toString() << ',' << field(m.goal_count) << ',' << toString(m.budget) << ','
      << field(m.checkpoint) << ',' << m.runs << ',' << m.solved << ',' << field(m.length.mean)
      << ',' << field(m.length.half_width) << ',' << field(m.execution_time.mean) << ','
      << field(m.execution_time.half_width) << ',' << field(m.length_improvement.mean) << ','
      << field(m.length_improvement.half_width) << ',' << field(m.time_improvement.mean) << ','
      << field(m.time_improvement.half_width) << ',' << m.length_improvement.n << ','
      << field(m.median_rank) << ',' << field(m.rank_90) << ',' << field(m.time_to_first.mean)
      << ',' << field(m.time_to_first.half_width) << ',' << field(m.gap.mean) << ','
      << field(m.gap.half_width) << ',' << field(m.gap_all.mean) << ','
      << field(m.gap_all.half_width) << ','
      << field(m.runs ? static_cast<double>(m.solved) / static_cast<double>(m.runs)
                      : std::numeric_limits<double>::quiet_NaN())
      << ',' << field(m.success.lo) << ',' << field(m.success.hi) << ','
      << field(m.length_improvement_bootstrap.lo) << ',' << field(m.length_improvement_bootstrap.hi)
      << ',' << field(m.time_improvement_bootstrap.lo) << ','
      << field(m.time_improvement_bootstrap.hi) << ',' << field(m.length_improvement_p) << ','
      << field(m.length_improvement_p_holm) << ',' << field(m.time_improvement_p) << ','
      << field(m.time_improvement_p_holm) << '\n';
  }
  return s.str();
}

std::string formatSummaryTable(const std::vector<Summary>& summaries) {
  std::map<std::string, double> last;
  for (const Summary& m : summaries) last[m.task] = std::max(last[m.task], m.checkpoint);
  std::ostringstream s;
  s << "Solved: with Wilson's 95% interval. Shorter and faster: mean ± 95% t-interval [pairs], "
       "* where the improvement survives Holm's adjustment over the planner's N and "
       "checkpoints at 5%.\n\n"
       "| task | planner | select | N | budget | solved | length (rad) | length / bound | "
       "shorter than N=1 (%) | execution time (s) | faster than N=1 (%) | median goal rank |\n"
       "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const Summary& m : summaries) {
    if (m.checkpoint != last[m.task]) continue;
    const bool one = m.goals == GoalCount(1);
    s << "| " << m.task << " | " << m.planner << " | " << goalsets::toString(m.select) << " | "
      << m.goals.toString() << " | " << formatNumber(m.checkpoint)
      << (m.budget == BudgetUnit::kSeconds ? " s" : " it") << " | " << success(m) << " | "
      << withInterval(m.length, 2) << " | " << withInterval(m.gap_all, 2) << " | "
      << (one ? "-" : improvement(m.length_improvement, m.length_improvement_p_holm)) << " | "
      << withInterval(m.execution_time, 2) << " | "
      << (one ? "-" : improvement(m.time_improvement, m.time_improvement_p_holm)) << " | "
      << fixed(m.median_rank, 0) << " |\n";
  }
  return s.str();
}

std::vector<BestPath> bestKnownPaths(const std::vector<Row>& rows) {
  std::vector<std::string> tasks;
  std::map<std::pair<std::string, std::size_t>, BestPath> best;
  for (const Row& r : rows) {
    if (std::find(tasks.begin(), tasks.end(), r.key.task) == tasks.end()) {
      tasks.push_back(r.key.task);
    }
    if (!r.solved) continue;
    const auto key = std::make_pair(r.key.task, r.key.query);
    const auto found = best.find(key);
    const auto better = [&](const BestPath& b) {
      return std::make_tuple(r.path_length, r.key.id(), r.checkpoint) <
             std::make_tuple(b.path_length, b.run.id(), b.checkpoint);
    };
    if (found == best.end() || better(found->second)) {
      best[key] =
          BestPath{r.key.task, r.key.query, r.path_length, r.goal_rank, r.key, r.checkpoint};
    }
  }
  std::vector<BestPath> out;
  for (const auto& task : tasks) {
    for (const auto& [key, b] : best) {
      if (key.first == task) out.push_back(b);
    }
  }
  return out;
}

std::string formatBestPathsCsv(const std::vector<BestPath>& best) {
  std::ostringstream s;
  s << "task,query,path_length,goal_rank,planner,select,goals,seed,checkpoint\n";
  for (const BestPath& b : best) {
    s << b.task << ',' << b.query << ',' << formatNumber(b.path_length) << ',' << b.goal_rank << ','
      << b.run.planner << ',' << goalsets::toString(b.run.select) << ',' << b.run.goals.toString()
      << ',' << b.run.seed << ',' << formatNumber(b.checkpoint) << '\n';
  }
  return s.str();
}

std::string formatBestPathsLines(const std::vector<BestPath>& best) {
  std::vector<std::string> tasks;
  std::map<std::string, std::pair<std::size_t, std::size_t>> closest;  // rank 1, queries
  for (const BestPath& b : best) {
    if (!closest.count(b.task)) tasks.push_back(b.task);
    auto& [at_closest, queries] = closest[b.task];
    at_closest += b.goal_rank == 1 ? 1 : 0;
    ++queries;
  }
  std::ostringstream s;
  for (const auto& task : tasks) {
    const auto [k, n] = closest[task];
    const Bounds w = wilsonInterval(k, n);
    s << "- `" << task << "`: the best known path (the shortest of every run here) ends at the "
      << "closest goal on " << k << " of " << n << " solved queries ("
      << formatFixed(100.0 * static_cast<double>(k) / static_cast<double>(n), 0) << "%, 95% "
      << formatFixed(100.0 * w.lo, 0) << "-" << formatFixed(100.0 * w.hi, 0)
      << "%); best_paths.csv has each query's.\n";
  }
  return s.str();
}

}  // namespace multigoal::comparison
