// The experience replay memory: a fixed-capacity ring of compact transitions (state bins, not tensors).
#ifndef SNAKE_DDQN_RL_REPLAY_MEMORY_H
#define SNAKE_DDQN_RL_REPLAY_MEMORY_H

#include <cstdint>
#include <random>
#include <vector>

namespace snake_ddqn
{
/// Flags of a stored transition.
enum TransitionFlag : std::uint8_t
{
  kTerminated = 1,  ///< s' is terminal: the target does not bootstrap
  kTruncated = 2    ///< the episode was cut after this step (time limit): the target still bootstraps
};

/// One transition (s, a, r, s', flags) in 12 bytes: states are encoded bins (0..120), not 6 x 121 floats.
struct Transition
{
  std::int16_t state = 0;
  std::int8_t action = 0;
  std::uint8_t flags = 0;
  float reward = 0.0f;
  std::int16_t next_state = 0;

  bool terminated() const { return (flags & kTerminated) != 0; }
  bool truncated() const { return (flags & kTruncated) != 0; }
  bool operator==(const Transition& o) const
  {
    return state == o.state && action == o.action && flags == o.flags && reward == o.reward &&
           next_state == o.next_state;
  }
};

/// Ring buffer: push() overwrites the oldest transition once full; sample() draws uniformly among the
/// filled slots only.
class ReplayMemory
{
public:
  /// Throws std::invalid_argument for capacity < 1.
  explicit ReplayMemory(int capacity);

  void push(const Transition& transition);
  /// Fills `indices` with `batch` distinct slot indices, uniform over the filled slots (sampling without
  /// replacement, as random.sample in the paper's Python set-up). Throws std::invalid_argument when
  /// batch > size() or batch < 1.
  void sample(std::mt19937_64& rng, int batch, std::vector<int>& indices) const;

  int size() const { return size_; }
  int capacity() const { return static_cast<int>(slots_.size()); }
  /// Slot the next push writes to (the oldest transition once full).
  int nextSlot() const { return next_; }
  /// Transition in slot `index` (0 <= index < size()).
  const Transition& at(int index) const { return slots_[index]; }
  /// The i-th oldest stored transition (0 = oldest).
  const Transition& oldest(int i) const;
  void clear();

  /// Replaces the contents with `transitions` given oldest first (at most capacity(); throws
  /// std::invalid_argument otherwise). Used to restore a checkpoint.
  void assign(const std::vector<Transition>& transitions_oldest_first);
  /// The same, restoring the slot layout of a ring whose nextSlot() was `next_slot`: when the transitions fill
  /// the ring, the oldest goes to slot next_slot and the others follow, so that sample() draws the same
  /// transitions from the same generator state as the ring that was saved (a resumed run repeats the
  /// uninterrupted one exactly). When they do not fill it, next_slot must equal their count
  /// (std::invalid_argument otherwise, or when next_slot is outside [0, capacity())).
  void assign(const std::vector<Transition>& transitions_oldest_first, int next_slot);
  /// All stored transitions, oldest first.
  std::vector<Transition> contents() const;

private:
  std::vector<Transition> slots_;
  int size_ = 0;
  int next_ = 0;
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_RL_REPLAY_MEMORY_H
