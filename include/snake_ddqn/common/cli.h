// A small command-line parser for the tools: "--flag VALUE" options and "--flag" switches, typed and
// range-checked values, a usage text, and one error message (exit status kExitBadInput) naming the flag and
// the value.
#ifndef SNAKE_DDQN_COMMON_CLI_H
#define SNAKE_DDQN_COMMON_CLI_H

#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace snake_ddqn
{
/// Declares options bound to variables (their current values are the defaults), then parse() fills them.
/// -h/--help prints the usage and exits 0; any bad argument prints "<program>: <what>" and the usage on
/// stderr and exits kExitBadInput.
class CommandLine
{
public:
  /// `summary` is printed under the option list (what the program does, its exit status).
  CommandLine(std::string program, std::string summary);

  /// --flag VALUE, any non-empty text (`required`: parse() fails when it is absent); `value_name` shows in the
  /// usage (NAME, FILE, DIR...).
  CommandLine& text(const std::string& flag, std::string& value, const std::string& help, bool required = false,
                    const std::string& value_name = "VALUE");
  /// --flag VALUE, one of `choices`.
  CommandLine& choice(const std::string& flag, std::string& value, const std::vector<std::string>& choices,
                      const std::string& help, bool required = false);
  /// --flag N, an integer in [min_value, max_value].
  CommandLine& integer(const std::string& flag, long long& value, long long min_value, long long max_value,
                       const std::string& help, bool required = false);
  CommandLine& integer(const std::string& flag, int& value, int min_value, int max_value, const std::string& help,
                       bool required = false);
  /// --flag X, a finite number in [min_value, max_value].
  CommandLine& number(const std::string& flag, double& value, double min_value, double max_value,
                      const std::string& help);
  /// --flag (no value): sets `value` to true.
  CommandLine& flag(const std::string& flag, bool& value, const std::string& help);
  /// --flag VALUE, repeatable: each value is appended (`required`: at least once).
  CommandLine& list(const std::string& flag, std::vector<std::string>& values, const std::string& help,
                    bool required = false, const std::string& value_name = "VALUE");

  /// Parses argv[1..argc-1]. Returns only when every argument is valid.
  void parse(int argc, char** argv) const;
  /// Whether `flag` was given on the command line (after parse()).
  bool given(const std::string& flag) const;

  std::string usage() const;
  /// Prints "<program>: <message>" and the usage on stderr and exits kExitBadInput.
  [[noreturn]] void fail(const std::string& message) const;

private:
  struct Option
  {
    std::string flag;
    std::string value_name;  ///< "" for a switch
    std::string help;
    bool required = false;
    /// Stores the value, or returns what was expected ("" when accepted).
    std::function<std::string(const std::string&)> set;
  };
  CommandLine& add(Option option);

  std::string program_;
  std::string summary_;
  std::vector<Option> options_;
  mutable std::vector<std::string> given_;
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_COMMON_CLI_H
