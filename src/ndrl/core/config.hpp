// Configuration: YAML files plus `key=value` overrides, read into plain structs.
//
// A config struct lists its fields once, in a `fields(V&)` member template:
//
//   struct CartPoleParams {
//     double force_mag = 10.0;
//     template <class V> void fields(V& v) { v("force_mag", force_mag); }
//     void validate(const std::string& prefix) const;
//   };
//
// The same list serves reading (ConfigReader: typed, unknown keys rejected with the nearest
// valid name) and writing the resolved config back out (to_yaml), so the two never drift.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "ndrl/core/error.hpp"

namespace ndrl {

// A YAML file as a node. BadInput naming the file when it cannot be read, is not valid YAML or
// repeats a key in one map (yaml-cpp would keep the first silently); an empty file is a Null node.
YAML::Node load_yaml_file(const std::filesystem::path& path);
// The same for a text; `source` names it in messages.
YAML::Node load_yaml_text(const std::string& text, const std::string& source);

// An unsigned 64-bit integer (a seed) from its decimal text; BadInput "field 'f' = v: must be an
// integer in [0, 18446744073709551615]" for anything else (a sign, a fraction, too many digits).
std::uint64_t parse_u64(const std::string& field, const std::string& text);

// A YAML document with command-line overrides applied.
class Config {
 public:
  Config() : root_(YAML::NodeType::Map) {}
  static Config from_file(const std::string& path);
  static Config from_string(const std::string& yaml, const std::string& source = "<string>");

  // `a.b.c=value`: the value is parsed as YAML (so `[1, 2]`, `true`, `3e-4` keep their types);
  // intermediate maps are created. Malformed overrides are bad input, and so is an empty value
  // (`epochs=`), which would otherwise reset the key to its default. A key given twice takes the
  // later value, as on most command lines.
  void apply_override(const std::string& assignment);
  void apply_overrides(const std::vector<std::string>& assignments);

  const YAML::Node& root() const { return root_; }
  YAML::Node& root() { return root_; }
  const std::string& source() const { return source_; }

 private:
  YAML::Node root_;
  std::string source_;
};

void require_one_of(const std::string& field, const std::string& value,
                    const std::vector<std::string>& allowed);

// An enum setting: its namespace defines `enum_names(E)` (found by argument-dependent lookup),
// returning the (value, name) pairs; the names are what configs and config.yaml hold. Configs
// read into the enum once; a name outside the list is BadInput as require_one_of words it.
template <class E>
std::vector<std::string> enum_name_list() {
  std::vector<std::string> names;
  for (const auto& [value, name] : enum_names(E{})) names.emplace_back(name);
  return names;
}
template <class E>
const char* enum_name(E value) {
  for (const auto& [v, name] : enum_names(E{}))
    if (v == value) return name;
  return "?";
}
template <class E>
E parse_enum(const std::string& field, const std::string& text) {
  for (const auto& [value, name] : enum_names(E{}))
    if (text == name) return value;
  require_one_of(field, text, enum_name_list<E>());
  return E{};  // not reached: require_one_of threw
}

namespace detail {
// fields() is a template over the visitor, so probe it with a visitor that accepts anything.
struct ProbeVisitor {
  template <class U>
  void operator()(const char*, U&) {}
};
template <class T, class = void>
struct is_section : std::false_type {};
template <class T>
struct is_section<T, std::void_t<decltype(std::declval<T&>().fields(std::declval<ProbeVisitor&>()))>>
    : std::true_type {};

std::string scalar_text(const YAML::Node& node);
}  // namespace detail

// Reads a struct's fields from a YAML map; missing keys keep their defaults.
class ConfigReader {
 public:
  ConfigReader(YAML::Node node, std::string prefix);

  template <class T>
  void operator()(const char* key, T& field) {
    seen_.emplace_back(key);
    if (!node_ || !node_.IsMap()) return;
    const YAML::Node child = node_[key];
    if (!child || child.IsNull()) return;
    read_value(child, path(key), field);
  }

  // Throws BadInput naming the first key that no field claimed.
  void finish() const;

  // One value read as a config field is (e.g. a manifest's counter), with the same messages.
  template <class T>
  static T read_scalar(const YAML::Node& node, const std::string& field) {
    T value{};
    read_value(node, field, value);
    return value;
  }

  template <class T>
  static void read(const YAML::Node& node, const std::string& prefix, T& object) {
    ConfigReader reader(node, prefix);
    object.fields(reader);
    reader.finish();
  }

  // Reads only the fields `object` names, with the same checks, and leaves the map's other keys
  // to a later full read: the few keys whose values choose other keys' defaults (the env, the
  // method), read typed before the rest instead of peeked at.
  template <class T>
  static void read_some(const YAML::Node& node, const std::string& prefix, T& object) {
    ConfigReader reader(node, prefix);
    object.fields(reader);
  }

 private:
  std::string path(const char* key) const { return prefix_.empty() ? key : prefix_ + "." + key; }

  template <class T>
  static void read_value(const YAML::Node& node, const std::string& field, T& out) {
    if constexpr (detail::is_section<T>::value) {
      if (!node.IsMap()) throw_bad_value(field, detail::scalar_text(node), "must be a map of settings");
      read(node, field, out);
    } else if constexpr (std::is_same_v<T, YAML::Node>) {
      // A free-form map checked by its consumer (e.g. env options, validated by make_env).
      if (!node.IsMap()) throw_bad_value(field, detail::scalar_text(node), "must be a map of settings");
      out = YAML::Clone(node);
    } else if constexpr (std::is_same_v<T, bool>) {
      out = convert<bool>(node, field, "must be true or false");
    } else if constexpr (std::is_integral_v<T> && std::is_unsigned_v<T>) {
      if (!node.IsScalar()) throw_bad_value(field, "<" + node_kind(node) + ">", integer_range<T>().c_str());
      require_plain(node, field, integer_range<T>().c_str());
      const std::uint64_t value = parse_u64(field, node.Scalar());
      if (value > static_cast<std::uint64_t>(std::numeric_limits<T>::max()))
        throw_bad_value(field, node.Scalar(), integer_range<T>().c_str());
      out = static_cast<T>(value);
    } else if constexpr (std::is_integral_v<T>) {
      const auto value = convert<long long>(node, field, integer_range<T>().c_str());
      if (value < static_cast<long long>(std::numeric_limits<T>::min()) ||
          value > static_cast<long long>(std::numeric_limits<T>::max()))
        throw_bad_value(field, detail::scalar_text(node), integer_range<T>().c_str());
      out = static_cast<T>(value);
    } else if constexpr (std::is_floating_point_v<T>) {
      out = static_cast<T>(convert<double>(node, field, "must be a number"));
    } else if constexpr (std::is_enum_v<T>) {
      if (!node.IsScalar()) throw_bad_value(field, "<" + node_kind(node) + ">", "must be a name");
      out = parse_enum<T>(field, node.Scalar());
    } else if constexpr (std::is_same_v<T, std::string>) {
      if (!node.IsScalar()) throw_bad_value(field, "<" + node_kind(node) + ">", "must be a string");
      out = node.Scalar();
    } else {
      // std::vector<U>
      if (!node.IsSequence()) throw_bad_value(field, detail::scalar_text(node), "must be a list");
      out.clear();
      for (std::size_t i = 0; i < node.size(); ++i) {
        typename T::value_type item{};
        read_value(node[i], field + "[" + std::to_string(i) + "]", item);
        out.push_back(item);
      }
    }
  }

  template <class T>
  static std::string integer_range() {
    return "must be an integer in [" + std::to_string(std::numeric_limits<T>::min()) + ", " +
           std::to_string(std::numeric_limits<T>::max()) + "]";
  }
  // A number or a boolean written in quotes ("0.9") is a string to YAML: refused, not decoded.
  static void require_plain(const YAML::Node& node, const std::string& field, const char* allowed);

  template <class U>
  static U convert(const YAML::Node& node, const std::string& field, const char* allowed) {
    if (!node.IsScalar()) throw_bad_value(field, "<" + node_kind(node) + ">", allowed);
    require_plain(node, field, allowed);
    U value{};
    if (!YAML::convert<U>::decode(node, value)) throw_bad_value(field, node.Scalar(), allowed);
    if constexpr (std::is_floating_point_v<U>) {
      if (!std::isfinite(value)) throw_bad_value(field, node.Scalar(), "must be a finite number");
    }
    return value;
  }
  static std::string node_kind(const YAML::Node& node);

  YAML::Node node_;
  std::string prefix_;
  std::vector<std::string> seen_;
};

// Writes a struct's fields into a YAML map (the resolved config).
class ConfigWriter {
 public:
  explicit ConfigWriter(YAML::Node& node) : node_(node) {}

  template <class T>
  void operator()(const char* key, const T& field) {
    node_[key] = write_value(field);
  }

  template <class T>
  static YAML::Node to_yaml(const T& object) {
    YAML::Node node(YAML::NodeType::Map);
    ConfigWriter writer(node);
    const_cast<T&>(object).fields(writer);
    return node;
  }

 private:
  template <class T>
  static YAML::Node write_value(const T& value) {
    if constexpr (detail::is_section<T>::value) {
      return to_yaml(value);
    } else if constexpr (std::is_same_v<T, YAML::Node>) {
      return value && value.IsMap() ? canonical_node(value) : YAML::Node(YAML::NodeType::Map);
    } else if constexpr (std::is_enum_v<T>) {
      return YAML::Node(std::string(enum_name(value)));
    } else if constexpr (std::is_floating_point_v<T>) {
      return YAML::Node(format_number(static_cast<double>(value)));
    } else if constexpr (std::is_arithmetic_v<T> || std::is_same_v<T, std::string>) {
      return YAML::Node(value);
    } else {
      YAML::Node seq(YAML::NodeType::Sequence);
      for (const auto& item : value) seq.push_back(write_value(item));
      seq.SetStyle(YAML::EmitterStyle::Flow);
      return seq;
    }
  }
  // Shortest text that reads back to the same double.
  static std::string format_number(double value);
  // A deep copy whose empty maps and sequences are fresh nodes: an empty block map is written
  // "{}", which reads back as a flow map written differently, so config.yaml would not read
  // back to its own text without this.
  static YAML::Node canonical_node(const YAML::Node& node);

  YAML::Node& node_;
};

// Emits a YAML node as text with a stable key order (insertion order) and format.
std::string yaml_text(const YAML::Node& node);

// A resolved config as its run directory's config.yaml holds it.
template <class T>
std::string resolved_yaml_text(const T& config) {
  return yaml_text(ConfigWriter::to_yaml(config));
}

// validate() helpers: each throws BadInput "field 'p.k' = v: <allowed>".
template <class T>
std::string value_text(const T& value) {
  std::ostringstream s;
  s << value;
  return s.str();
}
template <class T>
void require(bool ok, const std::string& field, const T& value, const char* allowed) {
  if (!ok) throw_bad_value(field, value_text(value), allowed);
}
// Refuses a setting whose estimated memory, `bytes`, exceeds 3/4 of this machine's physical
// memory: "field 'f' = v: needs about 120.0 GiB of memory, this machine has 23.4 GiB".
void require_fits_in_memory(const std::string& field, const std::string& value, double bytes);
inline std::string join_field(const std::string& prefix, const char* key) {
  return prefix.empty() ? std::string(key) : prefix + "." + key;
}

}  // namespace ndrl
