#include "multigoal/core/yaml_reader.h"

#include <yaml-cpp/depthguard.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>

#include "multigoal/core/data_paths.h"
#include "multigoal/core/errors.h"
#include "multigoal/core/number_parsing.h"

namespace multigoal {

namespace {

int lineOf(const YAML::Mark& mark) { return mark.line >= 0 ? mark.line + 1 : 0; }

// yaml-cpp keeps every pair of a map but answers node[key] with the first: a repeated key
// would be read as its first value without a word. Depth is bounded by yaml-cpp's parser;
// breadth by `budget`, the nodes left to visit: an alias is walked again wherever it is used,
// so nested aliases ("a billion laughs") would take exponential time here and in every
// reader after it.
void checkUniqueKeys(const YAML::Node& node, const std::string& path, std::size_t& budget) {
  if (budget == 0) {
    throw DataError(path +
                    ": aliases expand to more nodes than the reader walks (16 a byte of "
                    "the file, at least 10 million)");
  }
  --budget;
  if (node.IsMap()) {
    std::map<std::string, int> lines;
    for (const auto& pair : node) {
      if (pair.first.IsScalar()) {
        const int line = lineOf(pair.first.Mark());
        const auto [it, fresh] = lines.emplace(pair.first.Scalar(), line);
        if (!fresh) {
          throw DataError(path + ":" + std::to_string(line) + ": key '" + pair.first.Scalar() +
                          "' is repeated (first on line " + std::to_string(it->second) + ")");
        }
      }
      checkUniqueKeys(pair.second, path, budget);
    }
  } else if (node.IsSequence()) {
    for (const auto& item : node) checkUniqueKeys(item, path, budget);
  }
}

}  // namespace

DataError yamlError(const std::string& path, const YAML::Exception& error) {
  return DataError(path + ":" + std::to_string(lineOf(error.mark)) + ": " + error.msg);
}

YamlFile::YamlFile(std::string path) : path_(std::move(path)) {
  // A directory opens as a stream and fails on the first read with the C++ library's words;
  // a FIFO or a device would block the read or never end it.
  requireRegularFile(path_);
  std::ifstream in(path_, std::ios::binary);
  if (!in) throw DataError(path_ + ": cannot open file");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  try {
    root_ = YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    throw DataError(path_ + ":" + std::to_string(lineOf(e.mark)) + ": nested " +
                    std::to_string(e.depth()) + " levels deep, more than the YAML parser allows");
  } catch (const YAML::Exception& e) {
    throw DataError(path_ + ":" + std::to_string(lineOf(e.mark)) + ": " + e.msg);
  }
  if (!root_.IsMap()) throw DataError(path_ + ":1: expected a map at the top level");
  // Written out, a file holds at most one node per byte (a scalar, "[]" or "{}" takes one);
  // 16 times that, and at least 10^7 (a second's walk), leaves room for the aliases a person
  // writes (a 300-object scene reused 300 times), not for exponential ones.
  std::size_t budget = std::max<std::size_t>(16 * text.size(), 10000000);
  checkUniqueKeys(root_, path_, budget);
}

void YamlFile::fail(const YAML::Node& node, const std::string& where,
                    const std::string& message) const {
  const int line = node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
  std::string prefix = path_ + ":";
  if (line > 0) prefix += std::to_string(line) + ":";
  throw DataError(prefix + " " + (where.empty() ? "" : where + ": ") + message);
}

YAML::Node YamlFile::required(const YAML::Node& node, const std::string& where,
                              const std::string& key) const {
  if (!node.IsMap()) fail(node, where, "expected a map");
  YAML::Node child = node[key];
  if (!child.IsDefined() || child.IsNull()) {
    fail(node, where, "missing key '" + key + "'");
  }
  return child;
}

std::string YamlFile::text(const YAML::Node& node, const std::string& where) const {
  if (!node.IsScalar()) fail(node, where, "expected a scalar");
  return node.Scalar();
}

double YamlFile::number(const YAML::Node& node, const std::string& where) const {
  const std::string s = text(node, where);
  const auto v = parseDouble(s);
  if (!v) fail(node, where, "expected a number, got '" + s + "'");
  if (!std::isfinite(*v)) fail(node, where, "expected a finite number, got '" + s + "'");
  return *v;
}

double YamlFile::angle(const YAML::Node& node, const std::string& where) const {
  const std::string s = text(node, where);
  const auto v = parseAngle(s);
  if (!v) fail(node, where, "expected an angle (a number or a multiple of pi), got '" + s + "'");
  if (!std::isfinite(*v)) fail(node, where, "expected a finite angle, got '" + s + "'");
  return *v;
}

Eigen::VectorXd YamlFile::vector(const YAML::Node& node, const std::string& where, int n,
                                 bool angles) const {
  if (!node.IsSequence()) fail(node, where, "expected a list of " + std::to_string(n) + " numbers");
  if (static_cast<int>(node.size()) != n) {
    fail(node, where,
         "expected " + std::to_string(n) + " numbers, got " + std::to_string(node.size()));
  }
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) {
    const std::string w = where + "[" + std::to_string(i) + "]";
    const YAML::Node item = node[static_cast<std::size_t>(i)];
    v[i] = angles ? angle(item, w) : number(item, w);
  }
  return v;
}

}  // namespace multigoal
