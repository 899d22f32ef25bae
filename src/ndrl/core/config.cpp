#include "ndrl/core/config.hpp"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <set>
#include <system_error>

#include "ndrl/core/files.hpp"

namespace ndrl {

namespace {

// yaml-cpp keeps both entries of a repeated key and node[key] finds the first: refuse it.
void check_unique_keys(const YAML::Node& node, const std::string& source, const std::string& path) {
  if (node.IsMap()) {
    std::set<std::string> keys;
    for (const auto& item : node) {
      const std::string key = item.first.IsScalar() ? item.first.Scalar() : detail::scalar_text(item.first);
      const std::string field = path.empty() ? key : path + "." + key;
      if (!keys.insert(key).second)
        throw BadInput("'" + source + "' sets '" + field + "' twice (line " + std::to_string(item.first.Mark().line + 1) +
                       "); keep one");
      check_unique_keys(item.second, source, field);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i)
      check_unique_keys(node[i], source, path + "[" + std::to_string(i) + "]");
  }
}

}  // namespace

YAML::Node load_yaml_text(const std::string& text, const std::string& source) {
  YAML::Node node;
  try {
    node = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    // e.what() holds "yaml-cpp: error at line L, column C: <what>"; keep the position and the reason.
    throw BadInput("'" + source + "' is not valid YAML (" + std::string(e.msg) + " at line " +
                   std::to_string(e.mark.line + 1) + ", column " + std::to_string(e.mark.column + 1) + ")");
  }
  check_unique_keys(node, source, "");
  return node;
}

YAML::Node load_yaml_file(const std::filesystem::path& path) {
  if (std::filesystem::is_directory(path)) throw BadInput("'" + path.string() + "' is a directory, not a YAML file");
  return load_yaml_text(read_file(path), path.string());
}

std::uint64_t parse_u64(const std::string& field, const std::string& text) {
  std::uint64_t value = 0;
  const char* end = text.data() + text.size();
  const auto result = std::from_chars(text.data(), end, value);
  if (text.empty() || result.ec != std::errc() || result.ptr != end)
    throw_bad_value(field, text, "must be an integer in [0, 18446744073709551615]");
  return value;
}

Config Config::from_file(const std::string& path) {
  if (std::filesystem::is_directory(path))
    throw BadInput("config '" + path + "' is a directory; give an experiment config file (e.g. configs/cartpole/transition.yaml)");
  std::ifstream in(path);
  if (!in) throw BadInput("config file '" + path + "' cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return from_string(text.str(), path);
}

Config Config::from_string(const std::string& yaml, const std::string& source) {
  Config config;
  config.source_ = source;
  YAML::Node node = load_yaml_text(yaml, source);
  if (node.IsNull()) return config;
  if (!node.IsMap()) throw BadInput("config '" + source + "' must be a map of settings at the top level");
  config.root_ = node;
  return config;
}

void Config::apply_override(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw BadInput("override '" + assignment + "' must have the form key=value (e.g. seed=3)");
  const std::string key = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  const auto blank = text.find_first_not_of(" \t") == std::string::npos;
  if (blank) throw BadInput("override '" + assignment + "' has no value; give one (e.g. " + key + "=3), or leave the key out for its default");
  const YAML::Node value = load_yaml_text(text, assignment);
  if (value.IsNull())
    throw BadInput("override '" + assignment + "' has a null value; give one, or leave the key out for its default");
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

void ConfigReader::require_plain(const YAML::Node& node, const std::string& field, const char* allowed) {
  // yaml-cpp tags a quoted scalar "!" and a plain one "?".
  if (node.Tag() == "!") throw_bad_value(field, "\"" + node.Scalar() + "\"", (std::string(allowed) + ", not a quoted string").c_str());
}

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

void require_fits_in_memory(const std::string& field, const std::string& value, double bytes) {
  const double physical = static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * static_cast<double>(::sysconf(_SC_PAGESIZE));
  if (physical > 0 && bytes <= 0.75 * physical) return;
  const double gib = 1024.0 * 1024.0 * 1024.0;
  char text[128];
  std::snprintf(text, sizeof text, "needs about %.1f GiB of memory; this machine has %.1f GiB", bytes / gib, physical / gib);
  throw_bad_value(field, value, text);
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
