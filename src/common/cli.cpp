#include "snake_ddqn/common/cli.h"

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <sstream>

#include "snake_ddqn/common/config_reader.h"
#include "snake_ddqn/common/exit_codes.h"

namespace snake_ddqn
{
namespace
{
std::string integerRange(long long lo, long long hi)
{
  if (hi == std::numeric_limits<long long>::max())
    return "an integer >= " + std::to_string(lo);
  return "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
}
}  // namespace

CommandLine::CommandLine(std::string program, std::string summary)
  : program_(std::move(program)), summary_(std::move(summary))
{
}

CommandLine& CommandLine::add(Option option)
{
  options_.push_back(std::move(option));
  return *this;
}

CommandLine& CommandLine::text(const std::string& flag, std::string& value, const std::string& help, bool required,
                               const std::string& value_name)
{
  return add({ flag, value_name, help, required, [&value](const std::string& v) {
                if (v.empty())
                  return std::string("a non-empty value");
                value = v;
                return std::string();
              } });
}

CommandLine& CommandLine::choice(const std::string& flag, std::string& value, const std::vector<std::string>& choices,
                                 const std::string& help, bool required)
{
  std::string expected = "one of";
  for (std::size_t i = 0; i < choices.size(); ++i)
    expected += (i ? ", " : " ") + choices[i];
  return add({ flag, "NAME", help, required, [&value, choices, expected](const std::string& v) {
                if (std::find(choices.begin(), choices.end(), v) == choices.end())
                  return expected;
                value = v;
                return std::string();
              } });
}

CommandLine& CommandLine::integer(const std::string& flag, long long& value, long long min_value, long long max_value,
                                  const std::string& help, bool required)
{
  return add({ flag, "N", help, required, [&value, min_value, max_value](const std::string& v) {
                long long parsed = 0;
                if (!parseIntegerText(v, parsed) || parsed < min_value || parsed > max_value)
                  return integerRange(min_value, max_value);
                value = parsed;
                return std::string();
              } });
}

CommandLine& CommandLine::integer(const std::string& flag, int& value, int min_value, int max_value,
                                  const std::string& help, bool required)
{
  return add({ flag, "N", help, required, [&value, min_value, max_value](const std::string& v) {
                long long parsed = 0;
                if (!parseIntegerText(v, parsed) || parsed < min_value || parsed > max_value)
                  return integerRange(min_value, max_value);
                value = static_cast<int>(parsed);
                return std::string();
              } });
}

CommandLine& CommandLine::number(const std::string& flag, double& value, double min_value, double max_value,
                                 const std::string& help)
{
  return add({ flag, "X", help, false, [&value, min_value, max_value](const std::string& v) {
                double parsed = 0.0;
                if (!parseNumberText(v, parsed) || parsed < min_value || parsed > max_value)
                {
                  std::ostringstream expected;
                  expected << "a number in [" << min_value << ", " << max_value << "]";
                  return expected.str();
                }
                value = parsed;
                return std::string();
              } });
}

CommandLine& CommandLine::flag(const std::string& flag, bool& value, const std::string& help)
{
  return add({ flag, "", help, false, [&value](const std::string&) {
                value = true;
                return std::string();
              } });
}

CommandLine& CommandLine::list(const std::string& flag, std::vector<std::string>& values, const std::string& help,
                              bool required, const std::string& value_name)
{
  return add({ flag, value_name, help, required, [&values](const std::string& v) {
                values.push_back(v);
                return std::string();
              } });
}

void CommandLine::parse(int argc, char** argv) const
{
  given_.clear();
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "-h" || arg == "--help")
    {
      std::cout << usage() << std::endl;
      std::exit(kExitSuccess);
    }
    const auto option = std::find_if(options_.begin(), options_.end(), [&](const Option& o) { return o.flag == arg; });
    if (option == options_.end())
      fail("unknown argument '" + arg + "'");
    std::string value;
    if (!option->value_name.empty())
    {
      if (i + 1 >= argc)
        fail(arg + ": missing value");
      value = argv[++i];
    }
    const std::string expected = option->set(value);
    if (!expected.empty())
      fail(arg + " '" + value + "': expected " + expected);
    given_.push_back(arg);
  }
  for (const Option& option : options_)
    if (option.required && !given(option.flag))
      fail(option.flag + " is required");
}

bool CommandLine::given(const std::string& flag) const
{
  return std::find(given_.begin(), given_.end(), flag) != given_.end();
}

std::string CommandLine::usage() const
{
  std::ostringstream out;
  out << "usage: " << program_;
  for (const Option& o : options_)
  {
    const std::string item = o.flag + (o.value_name.empty() ? "" : " " + o.value_name);
    out << " " << (o.required ? item : "[" + item + "]");
  }
  for (const Option& o : options_)
    out << "\n  " << o.flag << (o.value_name.empty() ? "" : " " + o.value_name) << "  " << o.help;
  if (!summary_.empty())
    out << "\n" << summary_;
  return out.str();
}

void CommandLine::fail(const std::string& message) const
{
  std::cerr << program_ << ": " << message << "\n" << usage() << std::endl;
  std::exit(kExitBadInput);
}

}  // namespace snake_ddqn
