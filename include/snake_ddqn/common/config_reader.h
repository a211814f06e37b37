// Reads plain config structs from YAML, one validated path for files and rosparam values alike.
#ifndef SNAKE_DDQN_COMMON_CONFIG_READER_H
#define SNAKE_DDQN_COMMON_CONFIG_READER_H

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <set>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace snake_ddqn
{
/// Any bad configuration input: the message names the source, the key, the value and what was expected.
class ConfigError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// Largest configuration file loadYamlFile reads [bytes]; the shipped files are a few kB.
constexpr std::size_t kMaxYamlFileBytes = 4u << 20;
/// Most values (scalars, lists, mappings, keys) a configuration document may hold, counting a node reached
/// through an alias once per use: keeps a small "billion laughs" file of nested aliases from exploding when
/// merged, cloned or logged.
constexpr std::size_t kMaxYamlNodes = 200000;
/// Deepest nesting of lists and mappings a configuration document may have.
constexpr std::size_t kMaxYamlDepth = 64;

/// Loads a YAML file; a missing, unreadable, malformed, empty, oversized (kMaxYamlFileBytes, read bounded even
/// from a FIFO or device) or over-large (checkYamlSize) file, or a directory, is a ConfigError naming the file.
YAML::Node loadYamlFile(const std::string& path);

/// Parses YAML text (a mapping at the top level, checked with checkYamlSize); `source` names it in errors.
YAML::Node parseYamlText(const std::string& text, const std::string& source);

/// Throws ConfigError naming `source` when `root` holds more than kMaxYamlNodes values (aliases expanded) or
/// is nested deeper than kMaxYamlDepth.
void checkYamlSize(const YAML::Node& root, const std::string& source);

/// Deep merge: two mappings merge key by key (recursively); anything else in `over` replaces `base`; an
/// absent or null `over` keeps `base`. Neither input is modified. (Node parameters and tool overrides over
/// the shipped files.) Linear in the size of both: keys are matched through a hash index.
YAML::Node mergeYaml(const YAML::Node& base, const YAML::Node& over);

/// The value of `key` in `map` (the first one if the key repeats), or an undefined node when `map` is not a
/// mapping or lacks the key. Never inserts anything (unlike yaml-cpp's non-const operator[]).
YAML::Node yamlMember(const YAML::Node& map, const std::string& key);

/// The candidate closest to `word` by edit distance, or "" when none is close enough to be a likely typo.
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);

/// The whole of `text` as a finite number / a decimal integer; false (and `out` unspecified) otherwise.
bool parseNumberText(const std::string& text, double& out);
bool parseIntegerText(const std::string& text, long long& out);

/// Text of a double that parses back to the same value and always contains '.', 'e', "inf" or "nan"
/// (0.1 stays "0.1"): values in effect and stored configurations read back exactly.
std::string doubleToYamlText(double value);
/// "a number in [lo, hi]" and "an integer in [lo, hi]": the expected range in every error message.
std::string describeRange(double lo, double hi);
std::string describeIntegerRange(long long lo, long long hi);

/// Most names an error message lists (describeChoices); the rest are counted.
constexpr std::size_t kMaxListedNames = 30;
/// "a, b, c" for at most kMaxListedNames names, then "... and N more": an error stays one readable line
/// however many names a user's file defines.
std::string describeChoices(const std::vector<std::string>& names);
/// ConfigError "<context>: unknown <what> '<name>': expected one of <known> (did you mean '<nearest>'?)", the
/// hint only for a near miss.
ConfigError unknownNameError(const std::string& context, const std::string& what, const std::string& name,
                             const std::vector<std::string>& known);

/// Reads one YAML mapping and remembers which keys were read, so that finish() can reject unknown keys
/// (with a "did you mean" for a near miss). Absent keys take the documented default passed by the caller.
/// Integers are accepted where a double is expected (rosparam writes `1` for 1.0).
class ConfigReader
{
public:
  /// `context` names where the mapping came from, e.g. "config/snake.yaml: physics".
  ConfigReader(const YAML::Node& node, std::string context);

  double getDouble(const std::string& key, double default_value, double min_value, double max_value);
  int getInt(const std::string& key, int default_value, int min_value, int max_value);
  long long getInt64(const std::string& key, long long default_value, long long min_value, long long max_value);
  bool getBool(const std::string& key, bool default_value);
  /// `allowed` empty means any string.
  std::string getString(const std::string& key, const std::string& default_value,
                        const std::vector<std::string>& allowed = {});
  /// A list of doubles, each in [min, max]; `size` 0 means any length.
  std::vector<double> getDoubleList(const std::string& key, const std::vector<double>& default_value,
                                    double min_value, double max_value, std::size_t size = 0);

  /// A list of strings, each one of `allowed` (empty: any string).
  std::vector<std::string> getStringList(const std::string& key, const std::vector<std::string>& default_value,
                                         const std::vector<std::string>& allowed = {});
  /// A list of mappings, each read by its own reader named "<context>: <key>[i]"; absent gives none.
  std::vector<ConfigReader> childList(const std::string& key);

  bool has(const std::string& key) const;
  /// What `key` holds, for a key that may take more than one form (a list or a mapping); does not mark it read.
  enum class ValueKind { absent, null, scalar, list, mapping };
  ValueKind kind(const std::string& key) const;
  /// A nested mapping; absent gives an empty mapping (all defaults). Marks the key as read.
  ConfigReader child(const std::string& key);
  /// All keys of this mapping, in file order.
  std::vector<std::string> keys() const;

  /// Throws ConfigError for every key that was never read.
  void finish() const;

  const std::string& context() const { return context_; }
  /// Throws a ConfigError "<context>: key '<key>': value '<value>' is invalid: expected <expected>".
  [[noreturn]] void fail(const std::string& key, const std::string& value, const std::string& expected) const;

private:
  /// The value of `key` (marking it read), or an undefined node when absent.
  YAML::Node lookup(const std::string& key);
  std::string scalarText(const YAML::Node& value) const;
  /// fail() with a "did you mean" unless `text` is one of `allowed` (or `allowed` is empty).
  void requireChoice(const std::string& key, const std::string& text, const std::vector<std::string>& allowed,
                     const std::string& expected) const;

  YAML::Node node_;
  std::string context_;
  std::set<std::string> read_keys_;
  /// The mapping's entries in file order and an index of each key's first entry: a lookup costs O(1), so
  /// reading a mapping of n keys is linear in n (a file of 20,000 terrains).
  std::vector<std::pair<std::string, YAML::Node>> entries_;
  std::unordered_map<std::string, std::size_t> index_;
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_COMMON_CONFIG_READER_H
