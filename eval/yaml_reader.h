// Strict, typed reading of a YAML scenario: every key is declared by the code that reads it,
// unknown keys, wrong types and out-of-range values are errors that name the file, line and key.
#pragma once

#include <initializer_list>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace tiltwing {

/// Invalid scenario input; the message already names the file, line and key.
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A string read from a scenario, with where it was written ("file:line").
struct LocatedString {
  std::string value;
  std::string where;
};

/// A YAML mapping being read; call finish() once all known keys are read.
class YamlMap {
 public:
  /// Longest list any key may hold (checks, waypoints, segments, gusts, ...): a scenario is written
  /// by hand, and two million `checks:` once took 2 GB and 24 s.
  static constexpr size_t kMaxListLength = 10000;
  /// Most files one `include` may name.
  static constexpr size_t kMaxIncludes = 16;

  /// Wraps `node` (must be a map) found at dotted `path` in `file`.
  YamlMap(YAML::Node node, std::string file, std::string path);

  bool has(const char* key) const;
  /// True when `key` is present and holds a mapping (e.g. a distribution rather than a number).
  bool isMap(const char* key) const;
  /// Optional number in [lo, hi]; finite by construction.
  double number(const char* key, double def, double lo, double hi);
  /// Required number in [lo, hi].
  double requireNumber(const char* key, double lo, double hi);
  /// Optional integer in [lo, hi].
  long integer(const char* key, long def, long lo, long hi);
  bool boolean(const char* key, bool def);
  /// Optional string; empty `options` accepts any.
  std::string string(const char* key, const std::string& def, std::initializer_list<const char*> options = {});
  std::string requireString(const char* key, std::initializer_list<const char*> options = {});
  /// Optional list of numbers, each in [lo, hi], with `size` entries (0: any size >= 1).
  std::vector<double> numbers(const char* key, std::vector<double> def, size_t size, double lo, double hi);
  /// Optional nested map.
  std::optional<YamlMap> map(const char* key);
  /// Required nested map.
  YamlMap requireMap(const char* key);
  /// Optional list of maps.
  std::vector<YamlMap> mapList(const char* key);
  /// Optional list of strings (e.g. checks), each with its own line for messages.
  std::vector<LocatedString> stringList(const char* key);
  /// Optional list of numeric lists (e.g. waypoints), each with `size` entries.
  std::vector<std::vector<double>> numberTable(const char* key, size_t size, double lo, double hi);

  /// Merges the sections of the files named by `key` (one file or a list; relative to `base_dir`)
  /// into this map, before anything else is read. An included file holds mapping sections only
  /// (e.g. `controller:`), no scalars and no `include` of its own; a section given both here and
  /// in an included file (or in two included files) is an error naming both places. Errors inside
  /// an included section name the included file.
  /// Returns the included files' paths.
  std::vector<std::string> mergeIncludes(const char* key, const std::string& base_dir);

  /// The map's keys, in the order written (e.g. a plugin's free-form settings).
  std::vector<std::string> keys() const;

  /// Errors for every key that was never read.
  void finish() const;

  /// An error located at `key` (or at the map itself when key is null).
  [[noreturn]] void fail(const char* key, const std::string& reason) const;

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }

 private:
  YAML::Node get(const char* key);
  std::string where(const YAML::Node& n) const;
  /// The file a key's value was written in: an included file, or this map's own.
  const std::string& fileOf(const char* key) const;
  std::string keyPath(const char* key) const;
  double toNumber(const YAML::Node& n, const std::string& key) const;
  /// Refuses a list longer than kMaxListLength.
  void requireListLength(const char* key, const YAML::Node& list) const;

  YAML::Node node_;
  std::string file_, path_;
  std::set<std::string> used_;
  std::map<std::string, std::string> origin_;  // included sections: key -> file
};

/// Largest scenario or included file, in bytes (the shipped ones are a few KiB).
constexpr size_t kMaxYamlFileBytes = 1u << 20;

/// Parses YAML text holding exactly one document; syntax errors, a nesting too deep for the
/// parser and a second document (`---`) become ScenarioError with `file` and the line.
YAML::Node parseYamlText(const std::string& text, const std::string& file);

/// Reads (at most kMaxYamlFileBytes, a UTF-8 BOM dropped) and parses a YAML file; `what` names it in
/// errors ("scenario file", "included file").
YAML::Node loadYamlFile(const std::string& file, const std::string& what);

}  // namespace tiltwing
