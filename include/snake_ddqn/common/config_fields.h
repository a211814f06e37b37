// A config struct's fields named once: a table of key, member, range, unit and doc that the YAML reader,
// the validator of programmatic values and the emitter of the values in effect all walk.
#ifndef SNAKE_DDQN_COMMON_CONFIG_FIELDS_H
#define SNAKE_DDQN_COMMON_CONFIG_FIELDS_H

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "snake_ddqn/common/config_reader.h"

namespace snake_ddqn
{
/// A field whose YAML form is one name out of `ConfigField::choices` (an enum, or a constant such as
/// "optimizer: adam" that documents the one implemented choice).
template <class S>
struct NamedMember
{
  std::string (*get)(const S&);
  void (*set)(S&, const std::string&);  ///< called with one of the choices
};

/// One field of struct S. Numbers are range-checked by the reader and by checkFields alike.
template <class S>
struct ConfigField
{
  std::string key;
  std::variant<double S::*, int S::*, long long S::*, std::uint64_t S::*, bool S::*, std::string S::*,
               NamedMember<S>>
      member;
  double min_value = 0.0;  ///< doubles
  double max_value = 0.0;
  long long min_int = 0;   ///< integers
  long long max_int = 0;
  std::vector<std::string> choices;  ///< NamedMember: the allowed names; strings: empty (any text)
  std::string unit;                  ///< e.g. "m", "1/s"; "" for none
  std::string doc;
};
template <class S>
using FieldTable = std::vector<ConfigField<S>>;

/// Table rows: a number in [lo, hi], an integer in [lo, hi], a bool, a string, one of `choices`.
template <class S, class M>
ConfigField<S> field(const char* key, M member, const char* unit, const char* doc)
{
  ConfigField<S> f;
  f.key = key;
  f.member = member;
  f.unit = unit;
  f.doc = doc;
  return f;
}
template <class S>
ConfigField<S> field(const char* key, double S::*m, double lo, double hi, const char* unit, const char* doc)
{
  ConfigField<S> f = field<S>(key, m, unit, doc);
  f.min_value = lo;
  f.max_value = hi;
  return f;
}
template <class S, class Int, class = std::enable_if_t<std::is_integral_v<Int> && !std::is_same_v<Int, bool>>>
ConfigField<S> field(const char* key, Int S::*m, long long lo, long long hi, const char* unit, const char* doc)
{
  ConfigField<S> f = field<S>(key, m, unit, doc);
  f.min_int = lo;
  f.max_int = hi;
  return f;
}
template <class S>
ConfigField<S> field(const char* key, bool S::*m, const char* doc)
{
  return field<S>(key, m, "", doc);
}
template <class S>
ConfigField<S> field(const char* key, std::string S::*m, const char* doc)
{
  return field<S>(key, m, "", doc);
}
template <class S>
ConfigField<S> field(const char* key, NamedMember<S> m, std::vector<std::string> choices, const char* doc)
{
  ConfigField<S> f = field<S>(key, m, "", doc);
  f.choices = std::move(choices);
  return f;
}

/// Reads every field of `table` from `reader` into `s`; an absent key keeps the value `s` holds (the
/// struct's default). Does not call reader.finish().
template <class S>
void readFields(ConfigReader& reader, const FieldTable<S>& table, S& s)
{
  for (const ConfigField<S>& f : table)
  {
    std::visit(
        [&](auto m) {
          using M = decltype(m);
          if constexpr (std::is_same_v<M, double S::*>)
            s.*m = reader.getDouble(f.key, s.*m, f.min_value, f.max_value);
          else if constexpr (std::is_same_v<M, bool S::*>)
            s.*m = reader.getBool(f.key, s.*m);
          else if constexpr (std::is_same_v<M, std::string S::*>)
            s.*m = reader.getString(f.key, s.*m, f.choices);
          else if constexpr (std::is_same_v<M, NamedMember<S>>)
            m.set(s, reader.getString(f.key, m.get(s), f.choices));
          else
            s.*m = static_cast<std::remove_reference_t<decltype(s.*m)>>(
                reader.getInt64(f.key, static_cast<long long>(s.*m), f.min_int, f.max_int));
        },
        f.member);
  }
}

/// Reads the sub-section `key` of `reader` (absent: every field keeps its default) into `s` with `table`, and
/// refuses a key in it that the table does not name.
template <class S>
void readChildFields(ConfigReader& reader, const std::string& key, const FieldTable<S>& table, S& s)
{
  ConfigReader child = reader.child(key);
  readFields(child, table, s);
  child.finish();
}

/// Throws ConfigError "<context>: key '<key>': value '<value>' is invalid: expected <range>" for the first
/// field of `s` outside its range (values set by a program rather than read from YAML).
template <class S>
void checkFields(const std::string& context, const FieldTable<S>& table, const S& s)
{
  for (const ConfigField<S>& f : table)
  {
    std::string value, expected;
    std::visit(
        [&](auto m) {
          using M = decltype(m);
          if constexpr (std::is_same_v<M, double S::*>)
          {
            if (!(s.*m >= f.min_value && s.*m <= f.max_value))
            {
              value = doubleToYamlText(s.*m);
              expected = describeRange(f.min_value, f.max_value);
            }
          }
          else if constexpr (std::is_same_v<M, int S::*> || std::is_same_v<M, long long S::*>)
          {
            if (s.*m < f.min_int || s.*m > f.max_int)
            {
              value = std::to_string(s.*m);
              expected = describeIntegerRange(f.min_int, f.max_int);
            }
          }
          else if constexpr (std::is_same_v<M, std::uint64_t S::*>)
          {
            if (s.*m > static_cast<std::uint64_t>(f.max_int) || static_cast<long long>(s.*m) < f.min_int)
            {
              value = std::to_string(s.*m);
              expected = describeIntegerRange(f.min_int, f.max_int);
            }
          }
        },
        f.member);
    if (!expected.empty())
      throw ConfigError(context + ": key '" + f.key + "': value '" + value + "' is invalid: expected " + expected);
  }
}

/// Writes every field of `s` as "key: value" pairs into the open mapping of `out`, in table order. Doubles
/// as their shortest exact text, strings double-quoted: what readFields reads back exactly.
template <class S>
void emitFields(YAML::Emitter& out, const FieldTable<S>& table, const S& s)
{
  for (const ConfigField<S>& f : table)
  {
    out << YAML::Key << f.key << YAML::Value;
    std::visit(
        [&](auto m) {
          using M = decltype(m);
          if constexpr (std::is_same_v<M, double S::*>)
            out << doubleToYamlText(s.*m);
          else if constexpr (std::is_same_v<M, bool S::*>)
            out << (s.*m ? "true" : "false");
          else if constexpr (std::is_same_v<M, std::string S::*>)
            out << YAML::DoubleQuoted << s.*m;
          else if constexpr (std::is_same_v<M, NamedMember<S>>)
            out << m.get(s);
          else if constexpr (std::is_same_v<M, std::uint64_t S::*>)
            out << static_cast<unsigned long long>(s.*m);
          else
            out << static_cast<long long>(s.*m);
        },
        f.member);
  }
}

/// s.validate() (the rules between fields), its ConfigError prefixed with `source`, where the values came from.
template <class S>
void validateFrom(const std::string& source, const S& s)
{
  try
  {
    s.validate();
  }
  catch (const ConfigError& e)
  {
    throw ConfigError(source + ": " + e.what());
  }
}

/// The fields of `s` as a YAML mapping (emitFields, parsed): a section of the values in effect.
template <class S>
YAML::Node fieldsToYaml(const FieldTable<S>& table, const S& s)
{
  YAML::Emitter out;
  out << YAML::BeginMap;
  emitFields(out, table, s);
  out << YAML::EndMap;
  return YAML::Load(out.c_str());
}

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_COMMON_CONFIG_FIELDS_H
