// The experience replay memory: a fixed-capacity ring of compact transitions (observation codes, not tensors).
#ifndef SNAKE_DDQN_RL_REPLAY_MEMORY_H
#define SNAKE_DDQN_RL_REPLAY_MEMORY_H

#include <cstdint>
#include <random>
#include <vector>

#include "snake_ddqn/rl/task/observation.h"

namespace snake_ddqn
{
/// Flags of a stored transition.
enum TransitionFlag : std::uint8_t
{
  kTerminated = 1,  ///< s' is terminal: the target does not bootstrap
  kTruncated = 2    ///< the episode was cut after this step (time limit): the target still bootstraps
};

/// One transition (s, a, r, s', flags) as values; the memory stores it compactly (ReplayMemory).
struct Transition
{
  Observation state;
  std::int8_t action = 0;
  std::uint8_t flags = 0;
  float reward = 0.0f;
  Observation next_state;

  bool terminated() const { return (flags & kTerminated) != 0; }
  bool truncated() const { return (flags & kTruncated) != 0; }
  bool operator==(const Transition& o) const
  {
    return state == o.state && action == o.action && flags == o.flags && reward == o.reward &&
           next_state == o.next_state;
  }
};

/// Ring buffer: push() overwrites the oldest transition once full; sample() draws uniformly among the
/// filled slots only. Observations are kept in one flat pool of codes, `codes` per observation (s then s'
/// of each slot), beside columns of actions, flags and rewards: for the paper's task (one code, the beta
/// bin) 10 bytes per transition instead of two 6 x 121 float inputs.
class ReplayMemory
{
public:
  /// `codes` per observation (ObservationEncoder::codeCount()). Throws std::invalid_argument for
  /// capacity < 1 or codes < 1.
  explicit ReplayMemory(int capacity, int codes = 1);

  /// Throws std::invalid_argument when an observation has another number of codes than codesPerObservation().
  void push(const Transition& transition);
  /// Fills `indices` with `batch` distinct slot indices, uniform over the filled slots (sampling without
  /// replacement, as random.sample in the paper's Python set-up). Throws std::invalid_argument when
  /// batch > size() or batch < 1.
  void sample(std::mt19937_64& rng, int batch, std::vector<int>& indices) const;

  int size() const { return size_; }
  int capacity() const { return static_cast<int>(actions_.size()); }
  int codesPerObservation() const { return stride_; }
  /// Bytes stored per transition.
  int bytesPerTransition() const;
  /// Slot the next push writes to (the oldest transition once full).
  int nextSlot() const { return next_; }
  /// Transition in slot `index` (0 <= index < size()).
  Transition at(int index) const;
  /// The i-th oldest stored transition (0 = oldest).
  Transition oldest(int i) const;
  /// The slot of the i-th oldest transition (std::out_of_range outside 0..size()-1).
  int oldestSlot(int i) const;
  // Slot `index` in place (0 <= index < size(), unchecked), for the agent's batches.
  const ObservationCode* stateCodes(int index) const { return &codes_[static_cast<std::size_t>(index) * 2 * stride_]; }
  const ObservationCode* nextStateCodes(int index) const { return stateCodes(index) + stride_; }
  int action(int index) const { return actions_[index]; }
  std::uint8_t flags(int index) const { return flags_[index]; }
  float reward(int index) const { return rewards_[index]; }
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
  void write(int index, const Transition& transition);

  int stride_;                           ///< codes per observation
  std::vector<ObservationCode> codes_;   ///< [capacity][2][stride_]: s, then s'
  std::vector<std::int8_t> actions_;
  std::vector<std::uint8_t> flags_;
  std::vector<float> rewards_;
  int size_ = 0;
  int next_ = 0;
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_RL_REPLAY_MEMORY_H
