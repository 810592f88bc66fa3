#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "format.h"
#include "multigoal/comparison/runs_file.h"
#include "multigoal/core/errors.h"
#include "multigoal/core/number_parsing.h"

namespace multigoal::comparison {

std::string formatNumber(double value) { return formatDouble(value); }

std::string labelProblem(const std::string& label) {
  if (label.empty()) return "empty";
  for (char c : label) {
    // strchr finds a NUL byte too (the terminator): it is no label character.
    if (!std::isalnum(static_cast<unsigned char>(c)) &&
        (c == '\0' || std::strchr("_+*.#=-", c) == nullptr)) {
      return "'" + messageText(label) +
             "' holds a character other than letters, digits and _+*.#=-";
    }
  }
  return "";
}

std::string fileStem(const std::string& text) {
  std::string s;
  for (char c : text) {
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '-') {
      s += c;
    } else if (c == '*') {
      s += "star";
    } else {
      s += '_';
    }
  }
  return s;
}

std::string uniqueFileStem(const std::string& text) {
  // A prefix-free code after '_': each escape is told apart by its second character.
  static const std::pair<char, const char*> kEscapes[] = {
      {'_', "__"}, {'*', "_star"}, {'+', "_plus"}, {'.', "_dot"}, {'#', "_hash"}, {'=', "_eq"}};
  static const char* const kHex = "0123456789abcdef";
  std::string s;
  for (char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || c == '-') {
      s += c;
      continue;
    }
    const auto* e = std::find_if(std::begin(kEscapes), std::end(kEscapes),
                                 [c](const auto& escape) { return escape.first == c; });
    s += e != std::end(kEscapes) ? std::string(e->second)
                                 : std::string("_x") + kHex[u >> 4] + kHex[u & 15];
  }
  return s;
}

namespace {

// The columns of a runs file, in order: the header, the parser's field count and the names its
// errors give all come from this list. Times and lengths carry summary.json's names.
constexpr const char* kColumns[] = {
    "task",          "query",          "planner",         "select",     "goals",
    "goal_count",    "seed",           "budget",          "checkpoint", "solved",
    "path_length",   "execution_time", "goal_rank",       "iterations", "time_to_first_solution",
    "planning_time", "lower_bound",    "lower_bound_all", "task_digest"};
constexpr std::size_t kColumnCount = sizeof(kColumns) / sizeof(kColumns[0]);
enum Column : std::size_t { kTimeToFirst = 14, kPlanningTime = 15, kTaskDigest = 18 };

// The header with the first `count` columns; `old_names`: time_to_first and elapsed, as files
// written before 2026-12-24 name them.
std::string header(std::size_t count, bool old_names) {
  std::string h;
  for (std::size_t i = 0; i < count; ++i) {
    const char* name = kColumns[i];
    if (old_names && i == kTimeToFirst) name = "time_to_first";
    if (old_names && i == kPlanningTime) name = "elapsed";
    h += (i ? "," : "") + std::string(name);
  }
  return h;
}

}  // namespace

const std::string& csvHeader() {
  static const std::string h = header(kColumnCount, false);
  return h;
}

const std::string& previousCsvHeader() {
  static const std::string h = header(kColumnCount, true);
  return h;
}

const std::string& legacyCsvHeader() {
  static const std::string h = header(kColumnCount - 1, true);
  return h;
}

std::string digestProblem(const std::string& digest) {
  if (digest.size() != 16 || digest.find_first_not_of("0123456789abcdef") != std::string::npos) {
    return "'" + messageText(digest, 40) + "' is not a task digest (16 hex digits)";
  }
  return "";
}

std::string formatRow(const Row& r) {
  std::string s = r.key.task + "," + std::to_string(r.key.query) + "," + r.key.planner + "," +
                  goalsets::toString(r.key.select) + "," + r.key.goals.toString() + "," +
                  std::to_string(r.goal_count) + "," + std::to_string(r.key.seed) + "," +
                  toString(r.budget) + "," + formatNumber(r.checkpoint) + "," +
                  (r.solved ? "1" : "0") + ",";
  if (r.solved) {
    s += formatNumber(r.path_length) + "," + formatNumber(r.execution_time) + "," +
         std::to_string(r.goal_rank);
  } else {
    s += ",,";
  }
  s += "," + std::to_string(r.iterations) + ",";
  if (r.solved && r.time_to_first >= 0.0) s += formatNumber(r.time_to_first);
  s += "," + formatNumber(r.elapsed);
  s += "," + formatNumber(r.lower_bound) + "," + formatNumber(r.lower_bound_all);
  s += "," + r.task_digest;
  return s;
}

Row parseRow(const std::string& line, const std::string& where, bool legacy) {
  std::vector<std::string> f;
  std::stringstream in(line);
  for (std::string field; std::getline(in, field, ',');) f.push_back(field);
  if (!line.empty() && line.back() == ',') f.emplace_back();
  const std::size_t fields = legacy ? kColumnCount - 1 : kColumnCount;
  if (f.size() != fields) {
    throw DataError(where + ": expected " + std::to_string(fields) + " fields, found " +
                    std::to_string(f.size()));
  }
  const auto& names = kColumns;
  auto number = [&](int i) {
    const auto v = parseDouble(f[static_cast<std::size_t>(i)]);
    if (!v)
      throw DataError(where + ": " + names[i] + ": '" + f[static_cast<std::size_t>(i)] +
                      "' is not a number");
    return *v;
  };
  // Lengths, times and bounds: a NaN, an infinity or a negative value would pass into every
  // mean and interval of the report as a figure.
  auto measure = [&](int i) {
    const double v = number(i);
    if (!std::isfinite(v) || v < 0.0) {
      throw DataError(where + ": " + names[i] + ": '" + f[static_cast<std::size_t>(i)] +
                      "' is not a finite number >= 0");
    }
    return v;
  };
  auto integer = [&](int i) {
    const auto v = parseInteger(f[static_cast<std::size_t>(i)]);
    if (!v || *v < 0) {
      throw DataError(where + ": " + names[i] + ": '" + f[static_cast<std::size_t>(i)] +
                      "' is not a non-negative integer");
    }
    return *v;
  };
  for (int i : {0, 2}) {
    const std::string why = labelProblem(f[static_cast<std::size_t>(i)]);
    if (!why.empty()) throw DataError(where + ": " + names[i] + ": " + why);
  }
  Row r;
  r.key.task = f[0];
  r.key.query = static_cast<std::size_t>(integer(1));
  r.key.planner = f[2];
  const auto select = goalsets::parseSelection(f[3]);
  if (!select || *select == goalsets::Selection::kAll) {
    throw DataError(where + ": select: '" + f[3] + "' is not random or closest");
  }
  r.key.select = *select;
  const auto goals = GoalCount::parse(f[4]);
  if (!goals) throw DataError(where + ": goals: '" + f[4] + "' is not a count >= 1 or all");
  r.key.goals = *goals;
  r.goal_count = static_cast<std::size_t>(integer(5));
  r.key.seed = static_cast<std::uint64_t>(integer(6));
  const auto budget = parseBudgetUnit(f[7]);
  if (!budget) throw DataError(where + ": budget: '" + f[7] + "' is not s or iterations");
  r.budget = *budget;
  r.checkpoint = measure(8);
  if (!(r.checkpoint > 0.0)) throw DataError(where + ": checkpoint: '" + f[8] + "' is not > 0");
  if (f[9] != "0" && f[9] != "1") throw DataError(where + ": solved: '" + f[9] + "' is not 0 or 1");
  r.solved = f[9] == "1";
  if (r.solved) {
    r.path_length = measure(10);
    r.execution_time = measure(11);
    r.goal_rank = static_cast<int>(integer(12));
    if (!f[kTimeToFirst].empty()) r.time_to_first = measure(kTimeToFirst);
  }
  r.iterations = static_cast<std::uint64_t>(integer(13));
  r.elapsed = measure(kPlanningTime);
  r.lower_bound = measure(16);
  r.lower_bound_all = measure(17);
  if (!legacy) {
    // Empty: a row merged from shards written before digests.
    if (!f[kTaskDigest].empty()) {
      const std::string why = digestProblem(f[kTaskDigest]);
      if (!why.empty()) throw DataError(where + ": task_digest: " + why);
    }
    r.task_digest = f[kTaskDigest];
  }
  return r;
}

}  // namespace multigoal::comparison
