#include "trajan/io/yaml_reader.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "trajan/core/error.h"

namespace trajan::io {

YAML::Node YamlReader::load(const std::string& text) const {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    std::ostringstream m;
    m << source_ << ":" << e.mark.line + 1 << ":" << e.mark.column + 1 << ": not valid YAML: " << e.msg;
    throw InvalidInput(m.str());
  }
}

void YamlReader::rethrow(const YAML::Exception& e) const {
  std::ostringstream m;
  m << source_ << ":" << e.mark.line + 1 << ":" << e.mark.column + 1 << ": " << e.msg;
  throw InvalidInput(m.str());
}

void YamlReader::fail(const YAML::Node& node, const std::string& field, const std::string& message) const {
  std::ostringstream m;
  m << source_;
  if (node.IsDefined() && node.Mark().line >= 0) m << ":" << node.Mark().line + 1 << ":" << node.Mark().column + 1;
  m << ": " << field << ": " << message;
  throw InvalidInput(m.str());
}

void YamlReader::only_known_fields(const YAML::Node& map, const std::string& field,
                                   const std::set<std::string>& known) const {
  if (!map.IsMap()) fail(map, field, "must be a mapping");
  for (const auto& entry : map) {
    const std::string key = entry.first.as<std::string>();
    if (!known.count(key)) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      fail(entry.first, field.empty() ? key : field + "." + key, "unknown field (known: " + list + ")");
    }
  }
}

double YamlReader::number(const YAML::Node& node, const std::string& field) const {
  if (!node.IsScalar()) fail(node, field, "must be a number");
  double value;
  if (!YAML::convert<double>::decode(node, value)) fail(node, field, "'" + node.Scalar() + "' is not a number");
  return value;
}

double YamlReader::number_or(const YAML::Node& node, const std::string& field, double fallback) const {
  if (!node.IsDefined()) return fallback;
  const double value = number(node, field);
  if (std::isnan(value)) fail(node, field, "must not be NaN");
  return value;
}

double YamlReader::finite(const YAML::Node& node, const std::string& field) const {
  const double value = number(node, field);
  if (!std::isfinite(value)) fail(node, field, node.Scalar() + " must be finite");
  return value;
}

std::string YamlReader::text(const YAML::Node& node, const std::string& field) const {
  if (!node.IsScalar()) fail(node, field, "must be a string");
  return node.Scalar();
}

std::string YamlReader::file(const YAML::Node& node, const std::string& field) const {
  const std::filesystem::path path = text(node, field);
  if (path.is_absolute()) return path.string();
  return (std::filesystem::path(source_).parent_path() / path).lexically_normal().string();
}

Eigen::VectorXd YamlReader::vector(const YAML::Node& node, const std::string& field, int size, bool per_joint) const {
  if (!node.IsSequence()) fail(node, field, "must be a list of numbers");
  if (size >= 0 && static_cast<int>(node.size()) != size) {
    std::ostringstream m;
    m << "has " << node.size() << " entries; expected " << size;
    fail(node, field, m.str());
  }
  Eigen::VectorXd v(static_cast<int>(node.size()));
  for (std::size_t i = 0; i < node.size(); ++i) {
    std::ostringstream name;
    name << field << "[" << i << "]";
    if (per_joint) name << " (joint " << i + 1 << ")";
    v[static_cast<int>(i)] = finite(node[i], name.str());
  }
  return v;
}

Eigen::VectorXd YamlReader::per_joint(const YAML::Node& node, const std::string& field, int joints) const {
  Eigen::VectorXd v(joints);
  if (node.IsScalar()) {
    v.setConstant(number(node, field));
  } else if (node.IsSequence() && static_cast<int>(node.size()) == joints) {
    for (int i = 0; i < joints; ++i) v[i] = number(node[i], field + "[" + std::to_string(i) + "]");
  } else {
    std::ostringstream m;
    m << "must be one number or a list of " << joints << " (one per joint)";
    if (node.IsSequence()) m << "; it has " << node.size();
    fail(node, field, m.str());
  }
  for (int i = 0; i < joints; ++i) {
    if (std::isnan(v[i])) fail(node, field, "must not be NaN");
  }
  return v;
}

Eigen::VectorXd YamlReader::limit(const YAML::Node& node, const std::string& field, int joints) const {
  const Eigen::VectorXd v = per_joint(node, field, joints);
  for (int i = 0; i < joints; ++i) {
    if (!(v[i] > 0.0)) {
      std::ostringstream m;
      m << (node.IsScalar() ? field : field + "[" + std::to_string(i) + "]") << " (joint " << i + 1 << ")";
      std::ostringstream value;
      value << v[i] << ": must be positive";
      fail(node.IsScalar() ? node : node[i], m.str(), value.str());
    }
  }
  return v;
}

}  // namespace trajan::io
