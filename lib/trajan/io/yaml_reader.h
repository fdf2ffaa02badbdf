#pragma once

// Reading YAML documents field by field, with every complaint worded "source:line:col: field: message" and unknown
// fields refused: shared by the problem, robot and simulation readers. Internal to io.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <set>
#include <string>

namespace trajan::io {

class YamlReader {
 public:
  explicit YamlReader(std::string source) : source_(std::move(source)) {}
  const std::string& source() const { return source_; }

  // The document, or InvalidInput "source:line:col: not valid YAML: ...".
  YAML::Node load(const std::string& text) const;
  // yaml-cpp's own complaint about a value of the wrong kind, worded like the others.
  [[noreturn]] void rethrow(const YAML::Exception& e) const;
  [[noreturn]] void fail(const YAML::Node& node, const std::string& field, const std::string& message) const;
  // A mapping whose keys are all in `known`.
  void only_known_fields(const YAML::Node& map, const std::string& field, const std::set<std::string>& known) const;
  double number(const YAML::Node& node, const std::string& field) const;  // any number (.inf included)
  double number_or(const YAML::Node& node, const std::string& field, double fallback) const;  // absent: fallback
  double finite(const YAML::Node& node, const std::string& field) const;
  std::string text(const YAML::Node& node, const std::string& field) const;
  // A file the document names: relative to the source's folder unless absolute.
  std::string file(const YAML::Node& node, const std::string& field) const;
  // A list of finite numbers of the given length (any length when `size` < 0); entries of per-joint lists are named
  // with their joint in messages.
  Eigen::VectorXd vector(const YAML::Node& node, const std::string& field, int size, bool per_joint = true) const;
  // One number for every joint, or a list of one per joint.
  Eigen::VectorXd per_joint(const YAML::Node& node, const std::string& field, int joints) const;
  // The same, each positive (.inf allowed: no limit).
  Eigen::VectorXd limit(const YAML::Node& node, const std::string& field, int joints) const;

 private:
  std::string source_;
};

}  // namespace trajan::io
