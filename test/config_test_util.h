// Shared helpers of the tests of inputs: the message of a thrown error, and a substring expectation.
#ifndef SNAKE_DDQN_TEST_CONFIG_TEST_UTIL_H
#define SNAKE_DDQN_TEST_CONFIG_TEST_UTIL_H

#include <gtest/gtest.h>

#include <exception>
#include <string>

#include "snake_ddqn/common/config_reader.h"

namespace snake_ddqn
{
namespace test
{
/// The message of the ConfigError that `f` throws; "" when it throws none.
template <typename F>
std::string errorOf(F f)
{
  try
  {
    f();
  }
  catch (const ConfigError& e)
  {
    return e.what();
  }
  return "";
}

/// The message of any std::exception that `f` throws (files, sizes and weights as well as configuration); ""
/// when it throws none.
template <typename F>
std::string exceptionMessageOf(F f)
{
  try
  {
    f();
  }
  catch (const std::exception& e)
  {
    return e.what();
  }
  return "";
}

inline void expectContains(const std::string& text, const std::string& part)
{
  EXPECT_NE(text.find(part), std::string::npos) << "'" << part << "' not in: '" << text << "'";
}

}  // namespace test
}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_TEST_CONFIG_TEST_UTIL_H
