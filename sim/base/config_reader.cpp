#include "sim/base/config_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "sim/base/input_error.h"
#include "sim/base/plain_name.h"

namespace hydestoc {
namespace {

std::string describe(const YAML::Node& node) {
  if (!node.IsDefined())
    return "nothing (the field is missing)";
  if (node.IsNull())
    return "an empty value";
  if (node.IsMap())
    return "a map";
  if (node.IsSequence())
    return fmt::format("a list of {}", node.size());
  return fmt::format("'{}'", node.Scalar());
}

/// A map's key as text; YAML allows a map or a list as a key (`? {a: 1}`),
/// which no file of ours has.
std::string key_text(const YAML::Node& key, const std::string& origin, const std::string& path) {
  if (!key.IsScalar()) {
    throw InputError(fmt::format("{}: {}: expected a name as a key, got {}", origin,
                                 path.empty() ? "(top level)" : path, describe(key)));
  }
  return key.Scalar();
}

}  // namespace

ConfigNode::ConfigNode(YAML::Node node, std::string origin, std::string path,
                       std::shared_ptr<std::set<std::string>> read_keys)
    : node_(std::move(node)),
      origin_(std::move(origin)),
      path_(std::move(path)),
      read_keys_(std::move(read_keys)) {}

ConfigNode ConfigNode::load_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in)
    throw InputError(fmt::format("{}: cannot open the file", file.string()));
  std::stringstream text;
  text << in.rdbuf();
  return load_string(text.str(), file.string());
}

ConfigNode ConfigNode::load_string(const std::string& text, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(fmt::format("{}: malformed YAML at line {}, column {}: {}", origin,
                                 e.mark.line + 1, e.mark.column + 1, e.msg));
  }
  if (!root.IsMap())
    throw InputError(fmt::format("{}: expected a YAML map at the top", origin));
  return ConfigNode(root, origin, "", std::make_shared<std::set<std::string>>());
}

std::string ConfigNode::path_of(std::string_view key) const {
  return path_.empty() ? std::string(key) : fmt::format("{}.{}", path_, key);
}

void ConfigNode::fail(std::string_view key, std::string_view expected,
                      const YAML::Node& got) const {
  throw InputError(
      fmt::format("{}: {}: expected {}, got {}", origin_, path_of(key), expected, describe(got)));
}

template <typename T>
T ConfigNode::scalar_as(std::string_view key, std::string_view expected,
                        const YAML::Node& got) const {
  if (!got.IsScalar())
    fail(key, expected, got);
  try {
    return got.as<T>();
  } catch (const YAML::Exception&) {
    fail(key, expected, got);
  }
}

double ConfigNode::number_in(std::string_view key, std::string_view expected, const YAML::Node& got,
                             double min, double max) const {
  const double parsed = scalar_as<double>(key, expected, got);
  if (!std::isfinite(parsed) || parsed < min || parsed > max)
    fail(key, expected, got);
  return parsed;
}

YAML::Node ConfigNode::required(std::string_view key, std::string_view expected) const {
  const YAML::Node& self = node_;
  YAML::Node value = self[std::string(key)];
  if (!value.IsDefined())
    fail(key, expected, value);
  read_keys_->insert(path_of(key));
  return value;
}

bool ConfigNode::has(std::string_view key) const {
  const YAML::Node& self = node_;
  return self[std::string(key)].IsDefined();
}

double ConfigNode::number(std::string_view key, double min, double max) const {
  const std::string range = fmt::format("a number in [{}, {}]", min, max);
  return number_in(key, range, required(key, range), min, max);
}

long long ConfigNode::integer(std::string_view key, long long min, long long max) const {
  const std::string range = fmt::format("an integer in [{}, {}]", min, max);
  const YAML::Node value = required(key, range);
  const long long parsed = scalar_as<long long>(key, range, value);
  if (parsed < min || parsed > max)
    fail(key, range, value);
  return parsed;
}

bool ConfigNode::boolean(std::string_view key) const {
  return scalar_as<bool>(key, "true or false", required(key, "true or false"));
}

std::string ConfigNode::text(std::string_view key) const {
  const YAML::Node value = required(key, "a non-empty text");
  if (!value.IsScalar() || value.Scalar().empty())
    fail(key, "a non-empty text", value);
  return value.Scalar();
}

std::string ConfigNode::choice(std::string_view key,
                               const std::vector<std::string>& allowed) const {
  std::string names;
  for (const std::string& name : allowed)
    names += fmt::format("{}'{}'", names.empty() ? "" : ", ", name);
  const std::string expected = fmt::format("one of {}", names);
  const YAML::Node value = required(key, expected);
  if (!value.IsScalar())
    fail(key, expected, value);
  const std::string got = value.Scalar();
  if (std::find(allowed.begin(), allowed.end(), got) == allowed.end())
    fail(key, expected, value);
  return got;
}

std::vector<double> ConfigNode::numbers(std::string_view key, std::size_t size, double min,
                                        double max) const {
  const std::string expected = fmt::format("a list of {} numbers in [{}, {}]", size, min, max);
  const YAML::Node value = required(key, expected);
  if (!value.IsSequence() || value.size() != size)
    fail(key, expected, value);
  std::vector<double> out;
  for (const YAML::Node& item : value)
    out.push_back(number_in(key, expected, item, min, max));
  return out;
}

ConfigNode ConfigNode::child(std::string_view key) const {
  const YAML::Node value = required(key, "a map");
  if (!value.IsMap())
    fail(key, "a map", value);
  return ConfigNode(value, origin_, path_of(key), read_keys_);
}

std::vector<std::string> ConfigNode::keys() const {
  std::vector<std::string> out;
  for (const auto& item : node_)
    out.push_back(key_text(item.first, origin_, path_));
  return out;
}

std::vector<std::string> ConfigNode::name_keys() const {
  std::vector<std::string> out = keys();
  for (const std::string& key : out)
    check_plain_name(key, fmt::format("{}: {}", origin_, path_.empty() ? "(top level)" : path_));
  return out;
}

std::string ConfigNode::name(std::string_view key) const {
  const std::string out = text(key);
  check_plain_name(out, fmt::format("{}: {}", origin_, path_of(key)));
  return out;
}

void ConfigNode::collect_unknown(const YAML::Node& node, const std::string& path) const {
  for (const auto& item : node) {
    const std::string key = key_text(item.first, origin_, path);
    const std::string full = path.empty() ? key : fmt::format("{}.{}", path, key);
    if (read_keys_->count(full) == 0) {
      throw InputError(
          fmt::format("{}: {}: unknown field (misspelt, or not used here)", origin_, full));
    }
    if (item.second.IsMap())
      collect_unknown(item.second, full);
  }
}

void ConfigNode::check_no_unknown_keys() const {
  collect_unknown(node_, path_);
}

}  // namespace hydestoc
