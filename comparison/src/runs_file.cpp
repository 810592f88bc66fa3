#include "multigoal/comparison/runs_file.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "format.h"
#include "multigoal/comparison/sweep.h"
#include "multigoal/comparison/sweep_view.h"
#include "multigoal/core/atomic_file.h"
#include "multigoal/core/data_paths.h"
#include "multigoal/core/directory_lock.h"
#include "multigoal/core/errors.h"

namespace multigoal::comparison {
namespace fs = std::filesystem;

namespace {

std::string slurp(const std::string& path) {
  requireRegularFile(path);  // before the open, which blocks on a FIFO
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DataError(path + ": cannot be read");
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The rows of a runs file's text: the header checked, blank lines skipped, a run at one
// checkpoint refused the second time (a run counted twice would weigh twice in every figure).
std::vector<Row> parseRuns(const std::string& text, const std::string& path) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) ||
      (line != csvHeader() && line != previousCsvHeader() && line != legacyCsvHeader())) {
    throw DataError(path + ":1: not a runs file (expected the header '" + csvHeader() + "')");
  }
  const bool legacy = line == legacyCsvHeader();
  std::vector<Row> rows;
  std::map<std::pair<std::string, double>, int> seen;          // run and checkpoint -> line
  std::map<std::string, std::pair<std::string, int>> digests;  // task -> its digest, first line
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    const std::string where = path + ":" + std::to_string(number);
    rows.push_back(parseRow(line, where, legacy));
    const Row& r = rows.back();
    // One task name, one content: rows of two tasks that share a name would be averaged
    // together in every figure.
    const auto [task, first] = digests.emplace(r.key.task, std::make_pair(r.task_digest, number));
    if (!first && task->second.first != r.task_digest) {
      throw DataError(where + ": task " + r.key.task + " with content digest '" + r.task_digest +
                      "', but line " + std::to_string(task->second.second) + " has '" +
                      task->second.first + "' (two tasks of one name)");
    }
    const auto [it, fresh] = seen.emplace(std::make_pair(r.key.id(), r.checkpoint), number);
    if (!fresh) {
      throw DataError(where + ": run " + r.key.id() + " at checkpoint " +
                      formatNumber(r.checkpoint) + " is already on line " +
                      std::to_string(it->second) + " (a run counted twice)");
    }
  }
  return rows;
}

}  // namespace

std::vector<Row> readRows(const std::string& path) { return parseRuns(slurp(path), path); }

RunsFile readRunsFile(const std::string& path, std::size_t checkpoints) {
  RunsFile f;
  std::string text = slurp(path);
  if (!text.empty() && text.back() != '\n') {
    // A torn write: the partial last line goes (a torn header leaves nothing).
    const auto last = text.rfind('\n');
    text.erase(last == std::string::npos ? 0 : last + 1);
    f.torn = true;
  }
  if (text.empty()) {
    f.torn = true;  // empty, or a torn header: rewritten with the header
    return f;
  }
  for (Row& row : parseRuns(text, path)) {
    const std::string id = row.key.id();
    auto& rows = f.runs[id];
    if (rows.empty()) f.order.push_back(id);
    rows.push_back(std::move(row));
  }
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

std::vector<std::string> mergeRuns(const std::vector<std::string>& inputs, const std::string& dir) {
  if (inputs.empty()) throw InvalidArgument("merge: no inputs");
  std::vector<std::string> warnings;
  std::string description, first_input;
  std::vector<std::string> order;
  std::map<std::string, std::vector<Row>> runs;
  std::map<std::string, std::string> source;             // run id -> the input it came from
  std::map<std::string, std::vector<fs::path>> holders;  // run id -> every input holding it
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
    // A shard's files are read as they are there: a link inside it is not followed.
    refuseLinksInside(in.string(), kSweepSubdirectories);
    requireRegularFile(d_path);
    std::ifstream d(d_path);
    if (!d) throw DataError(d_path + ": missing (not a sweep directory)");
    const std::string text((std::istreambuf_iterator<char>(d)), std::istreambuf_iterator<char>());
    if (description.empty()) {
      description = text;
      first_input = input;
    } else if (text != description) {
      throw DataError(d_path + ": not the sweep of " + first_input + ": it holds " +
                      descriptionDifference(text, description));
    }
    const std::string runs_path = (in / "runs.csv").string();
    if (!fs::is_regular_file(runs_path)) throw DataError(runs_path + ": missing (no runs yet)");
    const std::size_t checkpoints =
        static_cast<std::size_t>(std::count(text.begin(), text.end(), ',')) + 1;
    const RunsFile f = readRunsFile(runs_path, checkpoints);
    if (f.order.empty()) warnings.push_back(runs_path + ": no runs (an empty shard?)");
    const std::string digest = descriptionDigest(text);
    for (const auto& id : f.order) {
      const std::string& own = f.runs.at(id).front().task_digest;
      if (!digest.empty() && own != digest) {
        throw DataError(runs_path + ": run " + id + " is of task content '" + own +
                        "', its sweep.txt says " + digest);
      }
      holders[id].push_back(in);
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
  // Each run's path file from the first input that has one, read before anything is written.
  std::map<std::string, std::string> paths;  // run id -> its path file's text
  for (const auto& id : order) {
    const RunKey& key = runs.at(id).front().key;
    for (const auto& in : holders.at(id)) {
      const std::string from = runPathFile(in.string(), key);
      std::error_code ignored;
      if (fs::is_symlink(from, ignored)) {
        throw DataError(from + ": a symbolic link, not a run's path file");
      }
      if (fs::exists(from, ignored)) {
        paths[id] = slurp(from);
        break;
      }
    }
  }
  fs::create_directories(dir);
  const DirectoryLock lock(dir);
  refuseLinksInside(dir, kSweepSubdirectories);
  // A paths/ that cannot be a directory is refused before anything is written.
  makeRunPathDirectory(dir);
  // The merged runs are other runs than an earlier page drew.
  removeSweepView(dir);
  AtomicFile d((fs::path(dir) / "sweep.txt").string());
  d.stream() << description;
  d.commit();
  // The path files before the rows, as a sweep writes them; a run without one has none here.
  for (const auto& id : order) {
    const std::string to = runPathFile(dir, runs.at(id).front().key);
    if (const auto it = paths.find(id); it != paths.end()) {
      AtomicFile path(to);
      path.stream() << it->second;
      path.commit();
    } else {
      std::error_code ignored;
      fs::remove(to, ignored);
    }
  }
  AtomicFile out((fs::path(dir) / "runs.csv").string());
  out.stream() << csvHeader() << '\n';
  for (const auto& id : order) {
    for (const Row& row : runs.at(id)) out.stream() << formatRow(row) << '\n';
  }
  out.commit();
  return warnings;
}

}  // namespace multigoal::comparison
