#include "multigoal/trajectory/path_csv.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "multigoal/core/atomic_file.h"
#include "multigoal/core/data_paths.h"
#include "multigoal/core/errors.h"
#include "multigoal/core/number_parsing.h"

namespace multigoal::trajectory {
namespace {

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  for (std::string cell; std::getline(s, cell, ',');) {
    const auto first = cell.find_first_not_of(" \t\r");
    const auto last = cell.find_last_not_of(" \t\r");
    cells.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
  }
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

}  // namespace

Waypoints readPathCsv(const std::string& file, int joints) {
  requireRegularFile(file);  // before the open, which blocks on a FIFO
  std::ifstream in(file);
  if (!in) throw DataError(file + ": cannot open file");
  Waypoints path;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    // A UTF-8 byte order mark (spreadsheets write one) is not part of the first cell.
    if (line_number == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto cells = splitCsv(line);
    const std::string where = file + ":" + std::to_string(line_number) + ": ";
    if (path.empty() && !cells.empty() && !cells[0].empty() && cells[0][0] == 'q') continue;
    if (static_cast<int>(cells.size()) != joints) {
      throw DataError(where + "expected " + std::to_string(joints) + " columns, got " +
                      std::to_string(cells.size()));
    }
    Eigen::VectorXd q(joints);
    for (int j = 0; j < joints; ++j) {
      const auto v = parseDouble(cells[static_cast<std::size_t>(j)]);
      if (!v || !std::isfinite(*v)) {
        throw DataError(where + "column " + std::to_string(j + 1) + ": '" +
                        cells[static_cast<std::size_t>(j)] + "' is not a finite number");
      }
      // Joints turn through a few turns at most: beyond 100 rad (16 turns) a value is a
      // mistake, and near the largest double a path's length overflows.
      if (!(std::abs(*v) <= 100.0)) {
        throw DataError(where + "column " + std::to_string(j + 1) + ": '" +
                        cells[static_cast<std::size_t>(j)] + "' is beyond 100 rad");
      }
      q[j] = *v;
    }
    path.push_back(q);
  }
  if (path.size() < 2) {
    throw DataError(file + ": a path needs at least two waypoints, got " +
                    std::to_string(path.size()));
  }
  return path;
}

void writePathCsv(const Waypoints& path, std::ostream& out) {
  const Eigen::Index n = path.empty() ? 0 : path.front().size();
  for (Eigen::Index j = 0; j < n; ++j) out << (j ? ",q" : "q") << j + 1;
  out << '\n';
  for (const auto& q : path) {
    for (Eigen::Index j = 0; j < n; ++j) out << (j ? "," : "") << formatDouble(q[j]);
    out << '\n';
  }
}

void writePathCsv(const Waypoints& path, const std::string& file) {
  AtomicFile out(file);
  writePathCsv(path, out.stream());
  out.commit();
}

void writeTrajectoryCsv(const std::vector<TrajectorySample>& samples, const std::string& file) {
  AtomicFile out(file);
  const Eigen::Index n = samples.empty() ? 0 : samples.front().q.size();
  out.stream() << 't';
  for (const char* prefix : {"q", "qd", "qdd"}) {
    for (Eigen::Index j = 0; j < n; ++j) out.stream() << ',' << prefix << j + 1;
  }
  out.stream() << '\n';
  for (const auto& s : samples) {
    out.stream() << formatDouble(s.t);
    for (const Eigen::VectorXd* v : {&s.q, &s.qd, &s.qdd}) {
      for (Eigen::Index j = 0; j < n; ++j) out.stream() << ',' << formatDouble((*v)[j]);
    }
    out.stream() << '\n';
  }
  out.commit();
}

}  // namespace multigoal::trajectory
