// Pairs two streams of messages by identical stamps (a colour image and its depth image), in a bounded queue.
#ifndef SNAKE_DDQN_ROS_STAMP_PAIRING_H
#define SNAKE_DDQN_ROS_STAMP_PAIRING_H

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <utility>

namespace snake_ddqn
{
/// Holds the messages of streams A and B that wait for their partner: the one of the other stream with the
/// identical stamp [ns]. Each stream arrives in stamp order, so once a pair is made every older message still
/// waiting (on either side) has lost its partner and is dropped; so is the oldest when a side holds more than
/// `capacity`. Dropped messages are counted. ROS-free (stamps are plain integers), not thread-safe.
template <class A, class B>
class StampPairing
{
public:
  explicit StampPairing(std::size_t capacity) : capacity_(capacity < 1 ? 1 : capacity) {}

  /// `a` stamped `stamp_ns`; the pair if a B of that stamp was waiting.
  std::optional<std::pair<A, B>> addA(std::uint64_t stamp_ns, A a)
  {
    return add(waiting_a_, waiting_b_, dropped_a_, dropped_b_, stamp_ns, std::move(a),
               [](A& mine, B& theirs) { return std::make_pair(std::move(mine), std::move(theirs)); });
  }
  std::optional<std::pair<A, B>> addB(std::uint64_t stamp_ns, B b)
  {
    return add(waiting_b_, waiting_a_, dropped_b_, dropped_a_, stamp_ns, std::move(b),
               [](B& mine, A& theirs) { return std::make_pair(std::move(theirs), std::move(mine)); });
  }

  long long droppedA() const { return dropped_a_; }  ///< A messages that never met their B
  long long droppedB() const { return dropped_b_; }
  std::size_t waitingA() const { return waiting_a_.size(); }
  std::size_t waitingB() const { return waiting_b_.size(); }

private:
  template <class Mine, class Theirs, class MakePair>
  std::optional<std::pair<A, B>> add(std::deque<std::pair<std::uint64_t, Mine>>& mine,
                                     std::deque<std::pair<std::uint64_t, Theirs>>& theirs, long long& dropped_mine,
                                     long long& dropped_theirs, std::uint64_t stamp_ns, Mine message,
                                     MakePair pair_of)
  {
    for (auto it = theirs.begin(); it != theirs.end(); ++it)
      if (it->first == stamp_ns)
      {
        std::optional<std::pair<A, B>> pair = pair_of(message, it->second);
        const std::size_t older = static_cast<std::size_t>(it - theirs.begin());
        theirs.erase(theirs.begin(), it + 1);
        dropped_theirs += static_cast<long long>(older);
        while (!mine.empty() && mine.front().first < stamp_ns)
        {
          mine.pop_front();
          ++dropped_mine;
        }
        return pair;
      }
    mine.emplace_back(stamp_ns, std::move(message));
    if (mine.size() > capacity_)
    {
      mine.pop_front();
      ++dropped_mine;
    }
    return std::nullopt;
  }

  std::size_t capacity_;
  std::deque<std::pair<std::uint64_t, A>> waiting_a_;
  std::deque<std::pair<std::uint64_t, B>> waiting_b_;
  long long dropped_a_ = 0, dropped_b_ = 0;
};

}  // namespace snake_ddqn

#endif  // SNAKE_DDQN_ROS_STAMP_PAIRING_H
