#include "multigoal/core/yaml_reader.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <vector>

#include "multigoal/core/data_paths.h"
#include "multigoal/core/errors.h"
#include "multigoal/core/number_parsing.h"

namespace multigoal {

namespace detail {

// The whole document in three arrays. A scalar's record points into `text`; a collection's
// into `children` (a sequence's items; a map's keys and values, alternating). An alias is the
// index of its anchor's node, so a node may be reached twice but is stored once.
struct YamlDocument {
  enum class Kind : std::uint8_t { kNull, kScalar, kSequence, kMap };
  struct Record {
    std::uint32_t line;   // 1-based; 0 when yaml-cpp gave no mark
    std::uint32_t first;  // into `text` (a scalar) or `children` (a collection)
    std::uint32_t count;  // characters or children
    Kind kind;
  };

  std::vector<Record> nodes;
  std::vector<std::uint32_t> children;
  std::string text;
  std::uint32_t root = 0;
  bool has_root = false;
  std::string path;  // for the one error a node raises itself

  // A key or an index looked up in a scalar is a reader that took the wrong branch on data it
  // did not check; yaml-cpp threw there, and so does this, with the file and the line.
  [[noreturn]] void subscriptOfScalar(const Record& r, const std::string& what) const {
    // The scalar itself is not echoed: it may span lines or hold a megabyte or control bytes.
    throw DataError(path + ":" + std::to_string(r.line) +
                    ": expected a map or a list (looking up " + what + "), got a scalar");
  }

  YamlNode node(std::uint32_t index) const { return YamlNode(this, index); }
  const Record& record(const YamlNode& n) const { return nodes[n.index_]; }
  std::string_view scalar(const Record& r) const {
    return r.kind == Kind::kScalar ? std::string_view(text).substr(r.first, r.count)
                                   : std::string_view();
  }
};

}  // namespace detail

namespace {

using detail::YamlDocument;
using Kind = YamlDocument::Kind;

std::uint32_t lineOf(const YAML::Mark& mark) {
  return mark.line >= 0 ? static_cast<std::uint32_t>(mark.line) + 1 : 0;
}

// Builds a YamlDocument from yaml-cpp's parse events. Open collections keep their children on
// one shared stack until they end, when the children move into `children` in one piece.
//
// A map keeps every pair but node[key] answers the first: a repeated key would be read as its
// first value without a word, so each map is checked as it ends. An alias
// is walked again wherever a reader meets it, so nested aliases ("a billion laughs") would take
// exponential time in every reader: each node carries its expanded size (saturated just above
// `budget`), and the document is refused when the root's is beyond the budget.
// Empty documents read after a file's one document before the file is refused.
constexpr int kMaxEmptyDocuments = 16;

// Notes whether a further document holds anything, and builds nothing. An empty one (the
// "---" that `ros2 topic echo` writes after each message) holds nothing.
class NextDocument : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override { line = mark.line + 1; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override { content = true; }
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {
    content = true;
  }
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    content = true;
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    content = true;
  }
  void OnMapEnd() override {}
  int line = 0;
  bool content = false;
};

class Builder : public YAML::EventHandler {
 public:
  Builder(YamlDocument& document, const std::string& path, std::uint64_t budget)
      : document_(document), path_(path), budget_(budget) {}

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}

  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    finish(addRecord(Kind::kNull, lineOf(mark), 0, 0), 1, anchor);
  }

  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                const std::string& value) override {
    const std::uint32_t first = checked(document_.text.size(), lineOf(mark));
    document_.text += value;
    checked(document_.text.size(), lineOf(mark));
    finish(addRecord(Kind::kScalar, lineOf(mark), first, static_cast<std::uint32_t>(value.size())),
           1, anchor);
  }

  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    if (anchor >= anchors_.size() || !anchors_[anchor].defined) {
      throw DataError(path_ + ":" + std::to_string(lineOf(mark)) + ": unknown alias");
    }
    const Anchored& target = anchors_[anchor];
    if (target.open) {
      throw DataError(path_ + ":" + std::to_string(lineOf(mark)) +
                      ": an alias refers to a node that holds it");
    }
    addToParent(target.node, target.weight);
  }

  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(Kind::kSequence, mark, anchor);
  }
  void OnSequenceEnd() override { close(); }

  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(Kind::kMap, mark, anchor);
  }
  void OnMapEnd() override {
    checkUniqueKeys(open_.back().first_pending);
    close();
  }

  std::uint64_t rootWeight() const { return root_weight_; }

 private:
  struct Open {
    std::uint32_t node;
    std::size_t first_pending;
    std::uint64_t weight;
    YAML::anchor_t anchor;
  };
  struct Anchored {
    std::uint32_t node = 0;
    std::uint64_t weight = 0;
    bool defined = false;
    bool open = false;
  };

  std::uint32_t checked(std::size_t value, std::uint32_t line) const {
    if (value > std::numeric_limits<std::uint32_t>::max()) {
      throw DataError(path_ + ":" + std::to_string(line) +
                      ": more text or nodes than the YAML reader holds (2^32)");
    }
    return static_cast<std::uint32_t>(value);
  }

  std::uint32_t addRecord(Kind kind, std::uint32_t line, std::uint32_t first, std::uint32_t count) {
    const std::uint32_t index = checked(document_.nodes.size(), line);
    document_.nodes.push_back({line, first, count, kind});
    return index;
  }

  std::uint64_t saturate(std::uint64_t weight) const { return std::min(weight, budget_ + 1); }

  void anchorAs(YAML::anchor_t anchor, std::uint32_t node, std::uint64_t weight, bool is_open) {
    if (anchor == YAML::NullAnchor) return;
    if (anchor >= anchors_.size()) anchors_.resize(anchor + 1);
    anchors_[anchor] = {node, weight, true, is_open};
  }

  void addToParent(std::uint32_t node, std::uint64_t weight) {
    if (open_.empty()) {
      // yaml-cpp reports one document per call; its root is the first node to complete here.
      document_.root = node;
      document_.has_root = true;
      root_weight_ = weight;
      return;
    }
    // Keys are not counted: a reader looks them up, it does not walk into them.
    Open& parent = open_.back();
    const bool key = document_.nodes[parent.node].kind == Kind::kMap &&
                     (pending_.size() - parent.first_pending) % 2 == 0;
    pending_.push_back(node);
    if (!key) parent.weight = saturate(parent.weight + weight);
  }

  void finish(std::uint32_t node, std::uint64_t weight, YAML::anchor_t anchor) {
    anchorAs(anchor, node, weight, false);
    addToParent(node, weight);
  }

  void open(Kind kind, const YAML::Mark& mark, YAML::anchor_t anchor) {
    const std::uint32_t node = addRecord(kind, lineOf(mark), 0, 0);
    anchorAs(anchor, node, 0, true);
    open_.push_back({node, pending_.size(), 1, anchor});
  }

  void close() {
    const Open done = open_.back();
    open_.pop_back();
    YamlDocument::Record& record = document_.nodes[done.node];
    record.first = checked(document_.children.size(), record.line);
    record.count = static_cast<std::uint32_t>(pending_.size() - done.first_pending);
    if (record.kind == Kind::kMap) record.count /= 2;
    document_.children.insert(document_.children.end(),
                              pending_.begin() + static_cast<std::ptrdiff_t>(done.first_pending),
                              pending_.end());
    checked(document_.children.size(), record.line);
    pending_.resize(done.first_pending);
    finish(done.node, done.weight, done.anchor);
  }

  // The first key (in file order) equal to an earlier one, reported with both lines.
  void checkUniqueKeys(std::size_t first_pending) const {
    std::vector<std::size_t> keys;  // positions in pending_ of the map's scalar keys
    for (std::size_t k = first_pending; k + 1 < pending_.size(); k += 2) {
      if (document_.nodes[pending_[k]].kind == Kind::kScalar) keys.push_back(k);
    }
    if (keys.size() < 2) return;
    const auto text = [&](std::size_t k) { return document_.scalar(document_.nodes[pending_[k]]); };
    std::stable_sort(keys.begin(), keys.end(),
                     [&](std::size_t a, std::size_t b) { return text(a) < text(b); });
    // Equal keys are neighbours now, in file order: each run's second is a repeat of its first.
    std::size_t repeat = 0, first = 0;
    bool found = false;
    for (std::size_t g = 0; g < keys.size();) {
      std::size_t end = g + 1;
      while (end < keys.size() && text(keys[end]) == text(keys[g])) ++end;
      if (end - g > 1 && (!found || keys[g + 1] < repeat)) {
        repeat = keys[g + 1];
        first = keys[g];
        found = true;
      }
      g = end;
    }
    if (!found) return;
    const auto line = [&](std::size_t k) {
      return std::to_string(document_.nodes[pending_[k]].line);
    };
    throw DataError(path_ + ":" + line(repeat) + ": key '" + std::string(text(repeat)) +
                    "' is repeated (first on line " + line(first) + ")");
  }

  YamlDocument& document_;
  const std::string& path_;
  std::uint64_t budget_;
  std::uint64_t root_weight_ = 0;
  std::vector<Open> open_;
  std::vector<std::uint32_t> pending_;
  std::vector<Anchored> anchors_;
};

}  // namespace

bool YamlNode::isNull() const { return document_ && document_->record(*this).kind == Kind::kNull; }
bool YamlNode::isScalar() const {
  return document_ && document_->record(*this).kind == Kind::kScalar;
}
bool YamlNode::isSequence() const {
  return document_ && document_->record(*this).kind == Kind::kSequence;
}
bool YamlNode::isMap() const { return document_ && document_->record(*this).kind == Kind::kMap; }

std::string YamlNode::scalar() const {
  return document_ ? std::string(document_->scalar(document_->record(*this))) : std::string();
}

std::size_t YamlNode::size() const {
  if (!document_) return 0;
  const auto& r = document_->record(*this);
  return r.kind == Kind::kSequence || r.kind == Kind::kMap ? r.count : 0;
}

YamlNode YamlNode::operator[](std::size_t i) const {
  if (isScalar())
    document_->subscriptOfScalar(document_->record(*this), "item " + std::to_string(i));
  if (!isSequence()) return {};
  const auto& r = document_->record(*this);
  if (i >= r.count) return {};
  return document_->node(document_->children[r.first + i]);
}

YamlNode YamlNode::operator[](std::string_view key) const {
  if (isScalar())
    document_->subscriptOfScalar(document_->record(*this), "'" + std::string(key) + "'");
  if (!isMap()) return {};
  const auto& r = document_->record(*this);
  for (std::uint32_t k = 0; k < r.count; ++k) {
    const auto& key_record = document_->nodes[document_->children[r.first + 2 * k]];
    if (key_record.kind == Kind::kScalar && document_->scalar(key_record) == key) {
      return document_->node(document_->children[r.first + 2 * k + 1]);
    }
  }
  return {};
}

int YamlNode::line() const {
  return document_ ? static_cast<int>(document_->record(*this).line) : 0;
}

YamlFile::YamlFile(std::string path) : path_(std::move(path)) {
  // A directory opens as a stream and fails on the first read with the C++ library's words;
  // a FIFO or a device would block the read or never end it.
  requireRegularFile(path_);
  std::ifstream in(path_, std::ios::binary);
  if (!in) throw DataError(path_ + ": cannot open file");
  std::error_code ignored;
  const std::uintmax_t bytes = std::filesystem::file_size(path_, ignored);
  // Written out, a file holds at most one node per byte (a scalar, "[]" or "{}" takes one);
  // 16 times that, and at least 10^7 (a second's walk), leaves room for the aliases a person
  // writes (a 300-object scene reused 300 times), not for exponential ones.
  const std::uint64_t budget =
      std::max<std::uint64_t>(16 * static_cast<std::uint64_t>(ignored ? 0 : bytes), 10000000);
  auto document = std::make_shared<detail::YamlDocument>();
  document->path = path_;
  Builder builder(*document, path_, budget);
  try {
    YAML::Parser parser(in);
    parser.HandleNextDocument(builder);
    // A second document ("---" and more) would be ignored: refused, so that nothing in the
    // file is; empty ones after the first are nothing to ignore. yaml-cpp can report empty
    // documents without end on some malformed input (found by the fuzzer), so a few are read.
    NextDocument next;
    for (int more = 0; parser.HandleNextDocument(next); ++more) {
      if (next.content) {
        throw DataError(path_ + ":" + std::to_string(next.line) +
                        ": a second YAML document; a file holds one");
      }
      if (more >= kMaxEmptyDocuments) {
        throw DataError(path_ + ":" + std::to_string(next.line) + ": more than " +
                        std::to_string(kMaxEmptyDocuments) +
                        " empty YAML documents after the first");
      }
    }
  } catch (const YAML::DeepRecursion& e) {
    throw DataError(path_ + ":" + std::to_string(lineOf(e.mark)) + ": nested " +
                    std::to_string(e.depth()) + " levels deep, more than the YAML parser allows");
  } catch (const YAML::Exception& e) {
    throw DataError(path_ + ":" + std::to_string(lineOf(e.mark)) + ": " + e.msg);
  }
  if (builder.rootWeight() > budget) {
    throw DataError(path_ +
                    ": aliases expand to more nodes than the reader walks (16 a byte of "
                    "the file, at least 10 million)");
  }
  document->nodes.shrink_to_fit();
  document->children.shrink_to_fit();
  document->text.shrink_to_fit();
  document_ = std::move(document);
  if (!root().isMap()) throw DataError(path_ + ":1: expected a map at the top level");
}

YamlNode YamlFile::root() const {
  return document_->has_root ? document_->node(document_->root) : YamlNode();
}

void YamlFile::fail(const YamlNode& node, const std::string& where,
                    const std::string& message) const {
  const int line = node.line();
  std::string prefix = path_ + ":";
  if (line > 0) prefix += std::to_string(line) + ":";
  throw DataError(prefix + " " + (where.empty() ? "" : where + ": ") + message);
}

YamlNode YamlFile::required(const YamlNode& node, const std::string& where,
                            const std::string& key) const {
  if (!node.isMap()) fail(node, where, "expected a map");
  YamlNode child = node[key];
  if (!child || child.isNull()) fail(node, where, "missing key '" + key + "'");
  return child;
}

std::string YamlFile::text(const YamlNode& node, const std::string& where) const {
  if (!node.isScalar()) fail(node, where, "expected a scalar");
  return node.scalar();
}

double YamlFile::number(const YamlNode& node, const std::string& where) const {
  const std::string s = text(node, where);
  const auto v = parseDouble(s);
  if (!v) fail(node, where, "expected a number, got '" + s + "'");
  if (!std::isfinite(*v)) fail(node, where, "expected a finite number, got '" + s + "'");
  return *v;
}

double YamlFile::angle(const YamlNode& node, const std::string& where) const {
  const std::string s = text(node, where);
  const auto v = parseAngle(s);
  if (!v) fail(node, where, "expected an angle (a number or a multiple of pi), got '" + s + "'");
  if (!std::isfinite(*v)) fail(node, where, "expected a finite angle, got '" + s + "'");
  return *v;
}

Eigen::VectorXd YamlFile::vector(const YamlNode& node, const std::string& where, int n,
                                 bool angles) const {
  if (!node.isSequence()) fail(node, where, "expected a list of " + std::to_string(n) + " numbers");
  if (static_cast<int>(node.size()) != n) {
    fail(node, where,
         "expected " + std::to_string(n) + " numbers, got " + std::to_string(node.size()));
  }
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) {
    const std::string w = where + "[" + std::to_string(i) + "]";
    const YamlNode item = node[static_cast<std::size_t>(i)];
    v[i] = angles ? angle(item, w) : number(item, w);
  }
  return v;
}

}  // namespace multigoal
