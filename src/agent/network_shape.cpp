#include <sstream>

#include "snake_ddqn/agent/checkpoint.h"
#include "snake_ddqn/rl/task/state_encoding.h"

namespace snake_ddqn
{
bool NetworkShape::operator==(const NetworkShape& o) const
{
  return rows == o.rows && bins == o.bins && conv_channels == o.conv_channels && kernel_size == o.kernel_size &&
         stride == o.stride && hidden_units == o.hidden_units && actions == o.actions;
}

int NetworkShape::flattenSize() const
{
  if (stride < 1 || kernel_size > rows || kernel_size > bins)
    return 0;
  const int h = (rows - kernel_size) / stride + 1;  // "valid" convolution
  const int w = (bins - kernel_size) / stride + 1;
  return conv_channels * h * w;
}

std::string NetworkShape::describe() const
{
  std::ostringstream out;
  const int h = stride >= 1 ? (rows - kernel_size) / stride + 1 : 0;
  const int w = stride >= 1 ? (bins - kernel_size) / stride + 1 : 0;
  out << "input 1@" << rows << "x" << bins << ", conv " << conv_channels << " k" << kernel_size << " s" << stride
      << " -> " << conv_channels << "@" << h << "x" << w << " (flatten " << flattenSize() << "), fc "
      << hidden_units << ", " << actions << " actions";
  return out.str();
}

NetworkShape networkShapeOf(const NetworkConfig& network, int actions, int rows, int columns)
{
  NetworkShape s;
  s.rows = rows;
  s.bins = columns;
  s.conv_channels = network.conv_channels;
  s.kernel_size = network.kernel_size;
  s.stride = network.stride;
  s.hidden_units = network.hidden_units;
  s.actions = actions;
  return s;
}

}  // namespace snake_ddqn
