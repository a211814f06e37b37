#include "snake_ddqn/rl/training/replay_memory.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "snake_ddqn/common/random_utils.h"

namespace snake_ddqn
{
ReplayMemory::ReplayMemory(int capacity, int codes) : stride_(codes)
{
  if (capacity < 1)
    throw std::invalid_argument("ReplayMemory: capacity " + std::to_string(capacity) + " < 1");
  if (codes < 1)
    throw std::invalid_argument("ReplayMemory: " + std::to_string(codes) + " codes per observation < 1");
  const auto n = static_cast<std::size_t>(capacity);
  codes_.resize(n * 2 * static_cast<std::size_t>(codes));
  actions_.resize(n);
  flags_.resize(n);
  rewards_.resize(n);
}

int ReplayMemory::bytesPerTransition() const
{
  return static_cast<int>(2 * stride_ * sizeof(ObservationCode) + sizeof(std::int8_t) + sizeof(std::uint8_t) +
                          sizeof(float));
}

void ReplayMemory::write(int index, const Transition& t)
{
  ObservationCode* codes = &codes_[static_cast<std::size_t>(index) * 2 * stride_];
  std::copy(t.state.data(), t.state.data() + stride_, codes);
  std::copy(t.next_state.data(), t.next_state.data() + stride_, codes + stride_);
  actions_[index] = t.action;
  flags_[index] = t.flags;
  rewards_[index] = t.reward;
}

Transition ReplayMemory::at(int index) const
{
  Transition t;
  t.state = Observation(stateCodes(index), stride_);
  t.action = actions_[index];
  t.flags = flags_[index];
  t.reward = rewards_[index];
  t.next_state = Observation(nextStateCodes(index), stride_);
  return t;
}

void ReplayMemory::push(const Transition& transition)
{
  if (transition.state.size() != stride_ || transition.next_state.size() != stride_)
    throw std::invalid_argument("ReplayMemory::push: observations of " + std::to_string(transition.state.size()) +
                                " and " + std::to_string(transition.next_state.size()) + " codes, expected " +
                                std::to_string(stride_));
  write(next_, transition);
  next_ = (next_ + 1) % capacity();
  size_ = std::min(size_ + 1, capacity());
}

void ReplayMemory::sample(std::mt19937_64& rng, int batch, std::vector<int>& indices) const
{
  if (batch < 1 || batch > size_)
    throw std::invalid_argument("ReplayMemory::sample: batch " + std::to_string(batch) + " with " +
                                std::to_string(size_) + " stored transitions");
  indices.resize(static_cast<std::size_t>(batch));
  // Rejection of repeats: batch (64) is much smaller than the filled memory (>= 500) so this is cheap, and
  // every batch-subset of the filled slots is equally likely.
  for (int k = 0; k < batch; ++k)
  {
    int candidate = 0;
    bool repeated = true;
    while (repeated)
    {
      candidate = static_cast<int>(uniformIndex(rng, static_cast<std::uint64_t>(size_)));
      repeated = std::find(indices.begin(), indices.begin() + k, candidate) != indices.begin() + k;
    }
    indices[k] = candidate;
  }
}

Transition ReplayMemory::oldest(int i) const
{
  return at(oldestSlot(i));
}

int ReplayMemory::oldestSlot(int i) const
{
  if (i < 0 || i >= size_)
    throw std::out_of_range("ReplayMemory::oldest: " + std::to_string(i) + " outside 0.." +
                            std::to_string(size_ - 1));
  const int start = size_ < capacity() ? 0 : next_;
  return (start + i) % capacity();
}

void ReplayMemory::clear()
{
  size_ = 0;
  next_ = 0;
}

void ReplayMemory::assign(const std::vector<Transition>& transitions_oldest_first)
{
  if (transitions_oldest_first.size() > static_cast<std::size_t>(capacity()))
    throw std::invalid_argument("ReplayMemory::assign: " + std::to_string(transitions_oldest_first.size()) +
                                " transitions exceed the capacity " + std::to_string(capacity()));
  clear();
  for (const Transition& t : transitions_oldest_first)
    push(t);
}

void ReplayMemory::assign(const std::vector<Transition>& transitions_oldest_first, int next_slot)
{
  const int count = static_cast<int>(transitions_oldest_first.size());
  if (next_slot < 0 || next_slot >= capacity() || (count < capacity() && next_slot != count % capacity()))
    throw std::invalid_argument("ReplayMemory::assign: next slot " + std::to_string(next_slot) + " for " +
                                std::to_string(count) + " transitions in a ring of " + std::to_string(capacity()));
  assign(transitions_oldest_first);
  if (count < capacity())
    return;
  for (int i = 0; i < count; ++i)
    write((next_slot + i) % count, transitions_oldest_first[i]);
  next_ = next_slot;
}

std::vector<Transition> ReplayMemory::contents() const
{
  std::vector<Transition> out;
  out.reserve(static_cast<std::size_t>(size_));
  for (int i = 0; i < size_; ++i)
    out.push_back(oldest(i));
  return out;
}

}  // namespace snake_ddqn
