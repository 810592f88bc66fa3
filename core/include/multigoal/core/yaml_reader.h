#pragma once
/// \file
/// \brief Reading values from YAML data files with errors that name the file, the line and the
/// key: "data/robots/ur5.yaml:7: dh.d1: expected a number, got 'abc'".

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>
#include <string>
#include <vector>

#include "multigoal/core/errors.h"

namespace multigoal {

/// \brief A YAML document with its file name, for error messages.
class YamlFile {
 public:
  /// \brief Loads and parses `path`; throws DataError with the line of a syntax error.
  explicit YamlFile(std::string path);

  const std::string& path() const { return path_; }
  const YAML::Node& root() const { return root_; }

  /// \brief The child `key` of `node` (a map). Throws DataError when it is missing.
  /// `where` is the dotted path of `node`, used in messages ("" for the root).
  YAML::Node required(const YAML::Node& node, const std::string& where,
                      const std::string& key) const;

  double number(const YAML::Node& node, const std::string& where) const;
  /// \brief A finite angle in radians; accepts multiples of pi ("-2*pi", "pi/2").
  double angle(const YAML::Node& node, const std::string& where) const;
  std::string text(const YAML::Node& node, const std::string& where) const;
  /// \brief A sequence of exactly `n` finite numbers (angles when `angles`).
  Eigen::VectorXd vector(const YAML::Node& node, const std::string& where, int n,
                         bool angles = false) const;

  /// \brief Throws DataError "FILE:LINE: WHERE: MESSAGE" for `node`'s line.
  [[noreturn]] void fail(const YAML::Node& node, const std::string& where,
                         const std::string& message) const;

 private:
  std::string path_;
  YAML::Node root_;
};

/// \brief yaml-cpp's own exception (a subscript of a scalar, a conversion) as DataError
/// "FILE:LINE: message", for the catch of a loader's function-try-block.
DataError yamlError(const std::string& path, const YAML::Exception& error);

}  // namespace multigoal
