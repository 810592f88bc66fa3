#pragma once
/// \file
/// \brief Reading values from YAML data files with errors that name the file, the line and the
/// key: "data/robots/ur5.yaml:7: dh.d1: expected a number, got 'abc'".
///
/// yaml-cpp parses (its event parser); the document is kept compactly: a 16-byte record a node,
/// 4 bytes a child, the scalars' text in one buffer, an alias as a second reference to its
/// node: a tenth of yaml-cpp's own node tree in memory (measured: docs/benchmarks.md).

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "multigoal/core/errors.h"

namespace multigoal {

namespace detail {
struct YamlDocument;
}

/// \brief A node of a YamlFile's document: a scalar, a sequence, a map, a null (`~`, `null`
/// or nothing), or undefined (a key or an index that is not there; false in a test). A handle,
/// cheap to copy, valid while its YamlFile (or a copy of it) lives.
class YamlNode {
 public:
  YamlNode() = default;

  explicit operator bool() const { return isDefined(); }
  bool isDefined() const { return document_ != nullptr; }
  bool isNull() const;
  bool isScalar() const;
  bool isSequence() const;
  bool isMap() const;

  /// \brief The text of a scalar; "" for any other node.
  std::string scalar() const;
  /// \brief The items of a sequence, the pairs of a map; 0 for any other node.
  std::size_t size() const;
  /// \brief Item `i` of a sequence; undefined when out of range, or in a map or a null.
  /// Throws DataError with the file and the line when the node is a scalar.
  YamlNode operator[](std::size_t i) const;
  /// \brief The value of `key` in a map; undefined when absent, or in a list or a null.
  /// Throws DataError with the file and the line when the node is a scalar.
  YamlNode operator[](std::string_view key) const;
  /// \brief The 1-based line where the node starts; 0 when not known.
  int line() const;

 private:
  friend struct detail::YamlDocument;
  YamlNode(const detail::YamlDocument* document, std::uint32_t index)
      : document_(document), index_(index) {}

  const detail::YamlDocument* document_ = nullptr;
  std::uint32_t index_ = 0;
};

/// \brief A YAML document with its file name, for error messages.
class YamlFile {
 public:
  /// \brief Loads and parses `path`; throws DataError with the line of a syntax error, of a
  /// repeated key, of an alias to a node that holds it; and when aliases expand to more than
  /// 16 nodes a byte of the file (at least 10^7), which a reader would take for ever to walk.
  explicit YamlFile(std::string path);

  const std::string& path() const { return path_; }
  YamlNode root() const;

  /// \brief The child `key` of `node` (a map). Throws DataError when it is missing.
  /// `where` is the dotted path of `node`, used in messages ("" for the root).
  YamlNode required(const YamlNode& node, const std::string& where, const std::string& key) const;

  double number(const YamlNode& node, const std::string& where) const;
  /// \brief A finite angle in radians; accepts multiples of pi ("-2*pi", "pi/2").
  double angle(const YamlNode& node, const std::string& where) const;
  std::string text(const YamlNode& node, const std::string& where) const;
  /// \brief A sequence of exactly `n` finite numbers (angles when `angles`).
  Eigen::VectorXd vector(const YamlNode& node, const std::string& where, int n,
                         bool angles = false) const;

  /// \brief Throws DataError "FILE:LINE: WHERE: MESSAGE" for `node`'s line.
  [[noreturn]] void fail(const YamlNode& node, const std::string& where,
                         const std::string& message) const;

 private:
  std::string path_;
  std::shared_ptr<const detail::YamlDocument> document_;
};

}  // namespace multigoal
