#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <initializer_list>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace hydestoc {

/// Strict, validating access to one YAML file.
///
/// Every accessor names the field it reads; a missing field, a value of the
/// wrong type, a NaN or a value out of range throws InputError with
/// "<file>: <dotted.path>: expected <what>, got <value>". Keys are tracked as
/// they are read, and check_no_unknown_keys() refuses any key that nothing
/// read, so a typo in a configuration file is an error, not a silent default.
/// Copyable: copies share the file's record of which keys were read.
class ConfigNode {
 public:
  /// Parses `file`; a missing, unreadable or malformed file is refused.
  static ConfigNode load_file(const std::filesystem::path& file);
  /// Parses YAML text; `origin` names it in messages.
  static ConfigNode load_string(const std::string& text, const std::string& origin);

  double number(std::string_view key, double min, double max) const;
  long long integer(std::string_view key, long long min, long long max) const;
  bool boolean(std::string_view key) const;
  std::string text(std::string_view key) const;
  std::string choice(std::string_view key, const std::vector<std::string>& allowed) const;
  /// A sequence of exactly `size` numbers, each in [min, max].
  std::vector<double> numbers(std::string_view key, std::size_t size, double min, double max) const;

  ConfigNode child(std::string_view key) const;
  bool has(std::string_view key) const;
  /// Keys of this map node, in file order.
  std::vector<std::string> keys() const;
  /// Keys that are names (plain_name.h), in file order; refuses one that is not.
  std::vector<std::string> name_keys() const;
  /// A text value that is a name (plain_name.h).
  std::string name(std::string_view key) const;

  /// Throws for the first key under this node that no accessor has read.
  void check_no_unknown_keys() const;

  const std::string& origin() const { return origin_; }
  std::string path_of(std::string_view key) const;

 private:
  ConfigNode(YAML::Node node, std::string origin, std::string path,
             std::shared_ptr<std::set<std::string>> read_keys);
  YAML::Node required(std::string_view key, std::string_view expected) const;
  [[noreturn]] void fail(std::string_view key, std::string_view expected,
                         const YAML::Node& got) const;
  /// `got` as a T, where it is a scalar that YAML reads as one; else
  /// refused as not `expected` (at `key`).
  template <typename T>
  T scalar_as(std::string_view key, std::string_view expected, const YAML::Node& got) const;
  /// `got` as a finite number in [min, max]; else refused as not `expected`.
  double number_in(std::string_view key, std::string_view expected, const YAML::Node& got,
                   double min, double max) const;
  void collect_unknown(const YAML::Node& node, const std::string& path) const;

  YAML::Node node_;
  std::string origin_;
  std::string path_;
  std::shared_ptr<std::set<std::string>> read_keys_;
};

}  // namespace hydestoc
