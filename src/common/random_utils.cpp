#include "snake_ddqn/common/random_utils.h"

#include <sstream>

namespace snake_ddqn
{
std::string rngToText(const std::mt19937_64& rng)
{
  std::ostringstream out;
  out << rng;
  return out.str();
}

void rngFromText(const std::string& text, std::mt19937_64& rng)
{
  std::istringstream in(text);
  std::mt19937_64 parsed;
  in >> parsed;
  if (in.fail())
    throw std::invalid_argument("not the text of a std::mt19937_64 state");
  rng = parsed;
}

}  // namespace snake_ddqn
