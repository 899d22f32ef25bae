#include "ndrl/core/config.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <set>

namespace ndrl {

Config Config::from_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw BadInput("config file '" + path + "' cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return from_string(text.str(), path);
}

Config Config::from_string(const std::string& yaml, const std::string& source) {
  Config config;
  config.source_ = source;
  try {
    YAML::Node node = YAML::Load(yaml);
    if (node.IsNull()) return config;
    if (!node.IsMap()) throw BadInput("config '" + source + "' must be a map of settings at the top level");
    config.root_ = node;
  } catch (const YAML::Exception& e) {
    throw BadInput("config '" + source + "' is not valid YAML: " + e.what());
  }
  return config;
}

void Config::apply_override(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw BadInput("override '" + assignment + "' must have the form key=value (e.g. seed=3)");
  const std::string key = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw BadInput("override '" + assignment + "': value is not valid YAML: " + e.what());
  }
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const auto dot = key.find('.', start);
    parts.push_back(key.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  for (const auto& part : parts)
    if (part.empty()) throw BadInput("override '" + assignment + "' has an empty key segment");
  // yaml-cpp nodes are handles: walk with fresh handles, never reassigning one (that would
  // rebind it instead of writing into the tree).
  std::vector<YAML::Node> chain{root_};
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node next = chain.back()[parts[i]];
    if (next && !next.IsNull() && !next.IsMap())
      throw BadInput("override '" + assignment + "': '" + parts[i] + "' is not a section");
    if (!next || next.IsNull()) {
      chain.back()[parts[i]] = YAML::Node(YAML::NodeType::Map);
      next = chain.back()[parts[i]];
    }
    chain.push_back(next);
  }
  chain.back()[parts.back()] = value;
}

void Config::apply_overrides(const std::vector<std::string>& assignments) {
  for (const auto& a : assignments) apply_override(a);
}

namespace detail {
std::string scalar_text(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}
}  // namespace detail

ConfigReader::ConfigReader(YAML::Node node, std::string prefix)
    : node_(std::move(node)), prefix_(std::move(prefix)) {}

std::string ConfigReader::node_kind(const YAML::Node& node) {
  if (node.IsMap()) return "map";
  if (node.IsSequence()) return "list";
  return "value";
}

void ConfigReader::finish() const {
  if (!node_ || !node_.IsMap()) return;
  const std::set<std::string> known(seen_.begin(), seen_.end());
  for (const auto& item : node_) {
    const std::string key = item.first.Scalar();
    if (known.count(key)) continue;
    std::vector<std::string> names(seen_.begin(), seen_.end());
    std::string message = "unknown config key '" + path(key.c_str()) + "'";
    const std::string near = nearest_name(key, names);
    if (!near.empty()) message += " (did you mean '" + path(near.c_str()) + "'?)";
    std::sort(names.begin(), names.end());
    message += "; allowed here: ";
    for (std::size_t i = 0; i < names.size(); ++i) message += (i ? ", " : "") + names[i];
    throw BadInput(message);
  }
}

std::string ConfigWriter::format_number(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  std::string text(buffer, result.ptr);
  // Keep floats recognisable as floats when read back by humans and by YAML.
  if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
  return text;
}

YAML::Node ConfigWriter::canonical_node(const YAML::Node& node) {
  if (node.IsMap()) {
    YAML::Node out(YAML::NodeType::Map);
    if (node.size() == 0) return out;
    out.SetStyle(node.Style());
    for (const auto& kv : node) out[YAML::Clone(kv.first)] = canonical_node(kv.second);
    return out;
  }
  if (node.IsSequence()) {
    YAML::Node out(YAML::NodeType::Sequence);
    if (node.size() == 0) return out;
    out.SetStyle(node.Style());
    for (const auto& item : node) out.push_back(canonical_node(item));
    return out;
  }
  return YAML::Clone(node);
}

std::string yaml_text(const YAML::Node& node) {
  YAML::Emitter out;
  out << node;
  return std::string(out.c_str()) + "\n";
}

void require_one_of(const std::string& field, const std::string& value,
                    const std::vector<std::string>& allowed) {
  if (std::find(allowed.begin(), allowed.end(), value) != allowed.end()) return;
  std::string text = "must be one of ";
  for (std::size_t i = 0; i < allowed.size(); ++i) text += (i ? ", " : "") + allowed[i];
  const std::string near = nearest_name(value, allowed);
  if (!near.empty()) text += " (did you mean '" + near + "'?)";
  throw_bad_value(field, value, text);
}

}  // namespace ndrl
