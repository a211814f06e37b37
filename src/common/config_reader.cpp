#include "snake_ddqn/common/config_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

namespace snake_ddqn
{
std::string describeRange(double lo, double hi)
{
  std::ostringstream out;
  out << "a number in [" << lo << ", " << hi << "]";
  return out.str();
}

std::string describeIntegerRange(long long lo, long long hi)
{
  return "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
}

namespace
{

/// Edits that turn `a` into `b`: insertions, deletions, substitutions and swaps of two neighbouring letters
/// (optimal string alignment), so that "lenght" is one edit from "length", as a typist would count it.
std::size_t editDistance(const std::string& a, const std::string& b)
{
  // d[i][j]: edits from a's first i letters to b's first j; three rows suffice (a swap looks two back).
  std::vector<std::size_t> two_back(b.size() + 1), previous(b.size() + 1), current(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    previous[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
  {
    current[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
    {
      current[j] = std::min({ previous[j] + 1, current[j - 1] + 1, previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1) });
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        current[j] = std::min(current[j], two_back[j - 2] + 1);
    }
    std::swap(two_back, previous);
    std::swap(previous, current);
  }
  return previous[b.size()];
}
}  // namespace

YAML::Node parseYamlText(const std::string& text, const std::string& source)
{
  YAML::Node root;
  try
  {
    root = YAML::Load(text);
  }
  catch (const YAML::Exception& e)
  {
    throw ConfigError(source + ": malformed YAML at line " + std::to_string(e.mark.line + 1) + ", column " +
                      std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  if (!root || root.IsNull())
    throw ConfigError(source + ": the file is empty: expected a YAML mapping of keys to values");
  if (!root.IsMap())
    throw ConfigError(source + ": the top level is not a mapping: expected 'key: value' lines");
  checkYamlSize(root, source);
  return root;
}

void checkYamlSize(const YAML::Node& root, const std::string& source)
{
  // Iterative, so that the check itself cannot overflow the stack. A node reached through several aliases is
  // counted once per path: that is the size a clone, a merge or an emitter walks.
  std::vector<std::pair<YAML::Node, std::size_t>> pending{ { root, 1 } };
  std::size_t nodes = 0;
  while (!pending.empty())
  {
    const auto [node, depth] = pending.back();
    pending.pop_back();
    if (++nodes > kMaxYamlNodes)
      throw ConfigError(source + ": the YAML document holds more than " + std::to_string(kMaxYamlNodes) +
                        " values (anchors and aliases count once per use): expected a configuration of at most "
                        "that size");
    if (depth > kMaxYamlDepth)
      throw ConfigError(source + ": the YAML document is nested deeper than " + std::to_string(kMaxYamlDepth) +
                        " levels: expected a configuration file");
    if (node.IsMap())
    {
      for (auto it = node.begin(); it != node.end(); ++it)
      {
        pending.emplace_back(it->first, depth + 1);
        pending.emplace_back(it->second, depth + 1);
      }
    }
    else if (node.IsSequence())
    {
      for (auto it = node.begin(); it != node.end(); ++it)
        pending.emplace_back(*it, depth + 1);
    }
  }
}

YAML::Node loadYamlFile(const std::string& path)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (fs::is_directory(status))
    throw ConfigError(path + ": is a directory: expected a YAML file");
  if (fs::is_regular_file(status))
  {
    const std::uintmax_t size = fs::file_size(path, ec);
    if (!ec && size > kMaxYamlFileBytes)
      throw ConfigError(path + ": the file is " + std::to_string(size) + " bytes: expected a YAML configuration "
                        "file of at most " + std::to_string(kMaxYamlFileBytes) + " bytes");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw ConfigError(path + ": cannot open the file (missing or unreadable)");
  // A bounded read also for what is not a regular file (a FIFO, /dev/zero) or grows while being read.
  std::string text;
  char buffer[65536];
  while (in.read(buffer, sizeof(buffer)) || in.gcount() > 0)
  {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxYamlFileBytes)
      throw ConfigError(path + ": more than " + std::to_string(kMaxYamlFileBytes) +
                        " bytes: expected a YAML configuration file of at most that size");
  }
  if (in.bad())
    throw ConfigError(path + ": reading the file failed");
  return parseYamlText(text, path);
}

YAML::Node mergeYaml(const YAML::Node& base, const YAML::Node& over)
{
  if (!over.IsDefined() || over.IsNull())
    return YAML::Clone(base);
  if (!base.IsDefined() || !base.IsMap() || !over.IsMap())
    return YAML::Clone(over);
  // Built entry by entry with force_insert: yaml-cpp's operator[] searches the mapping linearly, which made
  // a merge of two large mappings quadratic.
  std::unordered_map<std::string, YAML::Node> over_by_key;
  for (auto it = over.begin(); it != over.end(); ++it)
    over_by_key.emplace(it->first.Scalar(), it->second);
  YAML::Node merged(YAML::NodeType::Map);
  std::set<std::string> done;
  for (auto it = base.begin(); it != base.end(); ++it)
  {
    const std::string key = it->first.Scalar();
    if (!done.insert(key).second)
      continue;
    const auto replacement = over_by_key.find(key);
    merged.force_insert(key, replacement == over_by_key.end() ? YAML::Clone(it->second)
                                                              : mergeYaml(it->second, replacement->second));
  }
  for (auto it = over.begin(); it != over.end(); ++it)
  {
    const std::string key = it->first.Scalar();
    if (done.insert(key).second)
      merged.force_insert(key, mergeYaml(YAML::Node(), it->second));
  }
  return merged;
}

YAML::Node yamlMember(const YAML::Node& map, const std::string& key)
{
  if (map && map.IsMap())
    for (auto it = map.begin(); it != map.end(); ++it)
      if (it->first.Scalar() == key)
        return it->second;
  return YAML::Node(YAML::NodeType::Undefined);
}

std::string describeChoices(const std::vector<std::string>& names)
{
  std::string out;
  const std::size_t listed = std::min(names.size(), kMaxListedNames);
  for (std::size_t i = 0; i < listed; ++i)
    out += (i ? ", " : "") + names[i];
  if (names.size() > listed)
    out += ", ... and " + std::to_string(names.size() - listed) + " more";
  return out;
}

ConfigError unknownNameError(const std::string& context, const std::string& what, const std::string& name,
                             const std::vector<std::string>& known)
{
  const std::string near = closestMatch(name, known);
  return ConfigError(context + ": unknown " + what + " '" + name + "': expected one of " + describeChoices(known) +
                     (near.empty() ? "" : " (did you mean '" + near + "'?)"));
}

std::string doubleToYamlText(double value)
{
  if (std::isnan(value))
    return ".nan";
  if (std::isinf(value))
    return value > 0 ? ".inf" : "-.inf";
  char text[64];
  // Shortest text that reads back exactly (0.1 stays "0.1").
  const auto result = std::to_chars(text, text + sizeof(text), value);
  std::string out(text, result.ptr);
  if (out.find_first_of(".eE") == std::string::npos)
    out += ".0";
  return out;
}

std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates)
{
  std::string best;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  for (const auto& candidate : candidates)
  {
    const std::size_t d = editDistance(word, candidate);
    if (d < best_distance)
    {
      best_distance = d;
      best = candidate;
    }
  }
  // A near miss: at most a third of the word's letters differ (and at least one edit allowed).
  const std::size_t allowed = std::max<std::size_t>(1, word.size() / 3);
  return best_distance <= allowed ? best : std::string();
}

ConfigReader::ConfigReader(const YAML::Node& node, std::string context) : node_(node), context_(std::move(context))
{
  if (node_ && !node_.IsNull() && !node_.IsMap())
    throw ConfigError(context_ + ": expected a mapping of keys to values");
  if (!node_ || node_.IsNull())
    return;
  for (auto it = node_.begin(); it != node_.end(); ++it)
  {
    entries_.emplace_back(it->first.Scalar(), it->second);
    index_.emplace(entries_.back().first, entries_.size() - 1);  // keeps the first of a repeated key
  }
}

void ConfigReader::fail(const std::string& key, const std::string& value, const std::string& expected) const
{
  throw ConfigError(context_ + ": key '" + key + "': value '" + value + "' is invalid: expected " + expected);
}

YAML::Node ConfigReader::lookup(const std::string& key)
{
  read_keys_.insert(key);
  const auto it = index_.find(key);
  return it == index_.end() ? YAML::Node(YAML::NodeType::Undefined) : entries_[it->second].second;
}

std::string ConfigReader::scalarText(const YAML::Node& value) const
{
  if (value.IsScalar())
    return value.Scalar();
  if (value.IsSequence())
    return "<a list>";
  if (value.IsMap())
    return "<a mapping>";
  return "<null>";
}

bool ConfigReader::has(const std::string& key) const
{
  return index_.count(key) > 0;
}

ConfigReader::ValueKind ConfigReader::kind(const std::string& key) const
{
  const auto it = index_.find(key);
  if (it == index_.end())
    return ValueKind::absent;
  const YAML::Node& value = entries_[it->second].second;
  if (value.IsSequence())
    return ValueKind::list;
  if (value.IsMap())
    return ValueKind::mapping;
  return value.IsScalar() ? ValueKind::scalar : ValueKind::null;
}

std::vector<std::string> ConfigReader::keys() const
{
  std::vector<std::string> out;
  out.reserve(entries_.size());
  for (const auto& entry : entries_)
    out.push_back(entry.first);
  return out;
}

bool parseNumberText(const std::string& text, double& out)
{
  if (text.empty())
    return false;
  try
  {
    std::size_t used = 0;
    out = std::stod(text, &used);
    return used == text.size() && std::isfinite(out);
  }
  catch (const std::exception&)
  {
    return false;
  }
}

bool parseIntegerText(const std::string& text, long long& out)
{
  if (text.empty())
    return false;
  try
  {
    std::size_t used = 0;
    out = std::stoll(text, &used, 10);
    return used == text.size();
  }
  catch (const std::exception&)
  {
    return false;
  }
}

namespace
{
// A YAML scalar as a finite double or a decimal integer; false for anything else (bools, text, lists).
bool parseDouble(const YAML::Node& value, double& out)
{
  return value.IsScalar() && parseNumberText(value.Scalar(), out);
}

bool parseInteger(const YAML::Node& value, long long& out)
{
  return value.IsScalar() && parseIntegerText(value.Scalar(), out);
}
}  // namespace

double ConfigReader::getDouble(const std::string& key, double default_value, double min_value, double max_value)
{
  const YAML::Node value = lookup(key);
  if (!value.IsDefined())
    return default_value;
  double parsed = 0.0;
  if (!parseDouble(value, parsed))
    fail(key, scalarText(value), describeRange(min_value, max_value));
  if (parsed < min_value || parsed > max_value)
    fail(key, value.Scalar(), describeRange(min_value, max_value));
  return parsed;
}

long long ConfigReader::getInt64(const std::string& key, long long default_value, long long min_value,
                                 long long max_value)
{
  const YAML::Node value = lookup(key);
  const std::string expected = describeIntegerRange(min_value, max_value);
  if (!value.IsDefined())
    return default_value;
  long long parsed = 0;
  if (!parseInteger(value, parsed))
    fail(key, scalarText(value), expected);
  if (parsed < min_value || parsed > max_value)
    fail(key, value.Scalar(), expected);
  return parsed;
}

int ConfigReader::getInt(const std::string& key, int default_value, int min_value, int max_value)
{
  return static_cast<int>(getInt64(key, default_value, min_value, max_value));
}

bool ConfigReader::getBool(const std::string& key, bool default_value)
{
  const YAML::Node value = lookup(key);
  if (!value.IsDefined())
    return default_value;
  if (value.IsScalar())
  {
    const std::string& text = value.Scalar();
    if (text == "true" || text == "True" || text == "TRUE")
      return true;
    if (text == "false" || text == "False" || text == "FALSE")
      return false;
  }
  fail(key, scalarText(value), "true or false");
}

void ConfigReader::requireChoice(const std::string& key, const std::string& text,
                                 const std::vector<std::string>& allowed, const std::string& expected) const
{
  if (allowed.empty() || std::find(allowed.begin(), allowed.end(), text) != allowed.end())
    return;
  const std::string near = closestMatch(text, allowed);
  fail(key, text, expected + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
}

std::string ConfigReader::getString(const std::string& key, const std::string& default_value,
                                    const std::vector<std::string>& allowed)
{
  const YAML::Node value = lookup(key);
  const std::string expected = allowed.empty() ? "a string" : "one of " + describeChoices(allowed);
  if (!value.IsDefined())
    return default_value;
  if (!value.IsScalar())
    fail(key, scalarText(value), expected);
  const std::string text = value.Scalar();
  requireChoice(key, text, allowed, expected);
  return text;
}

std::vector<double> ConfigReader::getDoubleList(const std::string& key, const std::vector<double>& default_value,
                                                double min_value, double max_value, std::size_t size)
{
  const YAML::Node value = lookup(key);
  std::string expected = "a list of " + (size ? std::to_string(size) + " " : std::string()) + "numbers in [" +
                         std::to_string(min_value) + ", " + std::to_string(max_value) + "]";
  if (!value.IsDefined())
    return default_value;
  if (!value.IsSequence())
    fail(key, scalarText(value), expected);
  if (size && value.size() != size)
    fail(key, "<a list of " + std::to_string(value.size()) + ">", expected);
  std::vector<double> out;
  for (const auto& item : value)
  {
    double parsed = 0.0;
    if (!parseDouble(item, parsed) || parsed < min_value || parsed > max_value)
      fail(key, scalarText(item), expected);
    out.push_back(parsed);
  }
  return out;
}

std::vector<std::string> ConfigReader::getStringList(const std::string& key,
                                                    const std::vector<std::string>& default_value,
                                                    const std::vector<std::string>& allowed)
{
  const YAML::Node value = lookup(key);
  const std::string expected =
      allowed.empty() ? "a list of strings" : "a list of names out of " + describeChoices(allowed);
  if (!value.IsDefined())
    return default_value;
  if (!value.IsSequence())
    fail(key, scalarText(value), expected);
  std::vector<std::string> out;
  for (const auto& item : value)
  {
    if (!item.IsScalar())
      fail(key, scalarText(item), expected);
    const std::string text = item.Scalar();
    requireChoice(key, text, allowed, expected);
    out.push_back(text);
  }
  return out;
}

std::vector<ConfigReader> ConfigReader::childList(const std::string& key)
{
  const YAML::Node value = lookup(key);
  std::vector<ConfigReader> out;
  if (!value.IsDefined() || value.IsNull())
    return out;
  if (!value.IsSequence())
    fail(key, scalarText(value), "a list of mappings");
  std::size_t i = 0;
  for (const auto& item : value)
  {
    const std::string name = context_ + ": " + key + "[" + std::to_string(i++) + "]";
    if (!item.IsMap())
      throw ConfigError(name + ": value '" + scalarText(item) + "' is invalid: expected a mapping of keys to values");
    out.emplace_back(item, name);
  }
  return out;
}

ConfigReader ConfigReader::child(const std::string& key)
{
  const YAML::Node value = lookup(key);
  if (value.IsDefined() && !value.IsNull() && !value.IsMap())
    fail(key, scalarText(value), "a mapping of keys to values");
  return ConfigReader(value.IsDefined() ? value : YAML::Node(), context_ + ": " + key);
}

void ConfigReader::finish() const
{
  std::vector<std::string> known(read_keys_.begin(), read_keys_.end());
  for (const auto& [key, value] : entries_)
  {
    if (read_keys_.count(key))
      continue;
    const std::string near = closestMatch(key, known);
    throw ConfigError(context_ + ": unknown key '" + key + "'" +
                      (near.empty() ? std::string() : " (did you mean '" + near + "'?)"));
  }
}

}  // namespace snake_ddqn
