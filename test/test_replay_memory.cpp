// The replay ring (overwrite oldest, uniform sampling of filled slots only) and the epsilon schedule.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "snake_ddqn/rl/training/epsilon_schedule.h"
#include "snake_ddqn/common/random_utils.h"
#include "snake_ddqn/rl/training/replay_memory.h"

namespace snake_ddqn
{
namespace
{
Transition numbered(int k)
{
  Transition t;
  t.state = Observation(k % 121);
  t.action = static_cast<std::int8_t>(k % 3);
  t.reward = static_cast<float>(k);  // identifies the transition
  t.next_state = Observation((k + 1) % 121);
  t.flags = k % 7 == 0 ? kTerminated : 0;
  return t;
}

TEST(ReplayMemory, TransitionIsCompact)
{
  // One code per observation (the paper's beta bin): two codes, the action, the flags and the reward.
  EXPECT_LE(ReplayMemory(4).bytesPerTransition(), 12);
  EXPECT_EQ(ReplayMemory(4, 6).bytesPerTransition(), ReplayMemory(4).bytesPerTransition() + 2 * 5 * 2);
}

TEST(ReplayMemory, StoresObservationsOfSeveralCodes)
{
  ReplayMemory memory(3, 2);
  EXPECT_EQ(memory.codesPerObservation(), 2);
  for (int k = 0; k < 4; ++k)
  {
    Transition t = numbered(k);
    t.state = Observation{ k, 100 + k };
    t.next_state = Observation{ 200 + k, -k };
    memory.push(t);
  }
  // Capacity 3: 1, 2, 3 remain; each slot's codes stay with their transition.
  for (int i = 0; i < 3; ++i)
  {
    const Transition t = memory.oldest(i);
    EXPECT_EQ(t.reward, static_cast<float>(i + 1));
    EXPECT_EQ(t.state, (Observation{ i + 1, 101 + i }));
    EXPECT_EQ(t.next_state, (Observation{ 201 + i, -1 - i }));
    const int slot = memory.oldestSlot(i);
    EXPECT_EQ(memory.stateCodes(slot)[1], 101 + i);
    EXPECT_EQ(memory.nextStateCodes(slot)[0], 201 + i);
  }
  ReplayMemory copy(3, 2);
  copy.assign(memory.contents(), memory.nextSlot());
  EXPECT_EQ(copy.contents(), memory.contents());
  // An observation of another number of codes is refused.
  EXPECT_THROW(memory.push(numbered(9)), std::invalid_argument);
  EXPECT_THROW(ReplayMemory(3, 0), std::invalid_argument);
}

TEST(ReplayMemory, RingOverwritesTheOldest)
{
  ReplayMemory memory(5);
  EXPECT_EQ(memory.size(), 0);
  for (int k = 0; k < 3; ++k)
    memory.push(numbered(k));
  EXPECT_EQ(memory.size(), 3);
  EXPECT_EQ(memory.oldest(0).reward, 0.0f);
  for (int k = 3; k < 8; ++k)
    memory.push(numbered(k));
  // Capacity 5 after 8 pushes: 3..7 remain, 3 is the oldest; 0, 1, 2 were overwritten.
  EXPECT_EQ(memory.size(), 5);
  EXPECT_EQ(memory.nextSlot(), 3);
  std::vector<float> kept;
  for (int i = 0; i < memory.size(); ++i)
    kept.push_back(memory.oldest(i).reward);
  EXPECT_EQ(kept, (std::vector<float>{ 3, 4, 5, 6, 7 }));
  EXPECT_EQ(memory.at(0).reward, 5.0f);  // slot 0 holds the 6th push
  EXPECT_THROW(memory.oldest(5), std::out_of_range);
}

TEST(ReplayMemory, ContentsRoundTrip)
{
  ReplayMemory a(4);
  for (int k = 0; k < 6; ++k)
    a.push(numbered(k));
  ReplayMemory b(4);
  b.assign(a.contents());
  ASSERT_EQ(b.size(), 4);
  for (int i = 0; i < 4; ++i)
    EXPECT_EQ(b.oldest(i), a.oldest(i));
  // After the restore the next push overwrites the same (oldest) transition in both.
  a.push(numbered(100));
  b.push(numbered(100));
  EXPECT_EQ(a.contents(), b.contents());
  ReplayMemory small(2);
  EXPECT_THROW(small.assign(a.contents()), std::invalid_argument);
}

TEST(ReplayMemory, RestoringTheSlotLayoutGivesTheSameBatches)
{
  // A wrapped ring restored oldest first holds the same transitions in other slots: the same generator
  // state then draws other batches. Restored with its next slot, it draws the same ones.
  ReplayMemory a(5);
  for (int k = 0; k < 8; ++k)
    a.push(numbered(k));
  ReplayMemory oldest_first(5), layout(5);
  oldest_first.assign(a.contents());
  layout.assign(a.contents(), a.nextSlot());
  EXPECT_EQ(layout.nextSlot(), a.nextSlot());
  for (int i = 0; i < 5; ++i)
    EXPECT_EQ(layout.at(i), a.at(i)) << "slot " << i;
  EXPECT_FALSE(oldest_first.at(0) == a.at(0));
  std::mt19937_64 rng_a(9), rng_b(9);
  std::vector<int> batch_a, batch_b;
  a.sample(rng_a, 3, batch_a);
  layout.sample(rng_b, 3, batch_b);
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(a.at(batch_a[i]), layout.at(batch_b[i]));
  a.push(numbered(100));
  layout.push(numbered(100));
  EXPECT_EQ(a.contents(), layout.contents());
  // A ring that is not full: the next slot is the count.
  ReplayMemory partial(5);
  EXPECT_NO_THROW(partial.assign({ numbered(1), numbered(2) }, 2));
  EXPECT_THROW(partial.assign({ numbered(1), numbered(2) }, 0), std::invalid_argument);
  EXPECT_THROW(partial.assign(a.contents(), 5), std::invalid_argument);
}

TEST(ReplayMemory, NeverSamplesEmptySlots)
{
  ReplayMemory memory(1000);
  for (int k = 0; k < 70; ++k)
    memory.push(numbered(k));
  std::mt19937_64 rng(7);
  std::vector<int> idx;
  for (int round = 0; round < 2000; ++round)
  {
    memory.sample(rng, 64, idx);
    ASSERT_EQ(idx.size(), 64u);
    for (int i : idx)
    {
      ASSERT_GE(i, 0);
      ASSERT_LT(i, 70);  // only the 70 filled slots
    }
    std::set<int> distinct(idx.begin(), idx.end());
    ASSERT_EQ(distinct.size(), 64u);  // without replacement within a batch
  }
  EXPECT_THROW(memory.sample(rng, 71, idx), std::invalid_argument);
  ReplayMemory empty(10);
  EXPECT_THROW(empty.sample(rng, 1, idx), std::invalid_argument);
}

TEST(ReplayMemory, SamplesUniformly)
{
  // 600 of 1000 slots filled, 4000 batches of 64: every slot is expected 4000 * 64 / 600 = 426.7 times.
  // Pearson's chi-square over 600 cells has 599 degrees of freedom: mean 599, sd 34.6; a bound of 760
  // (4.6 sd) fails a biased sampler (e.g. one that favours low slots or skips the newest) with a fixed seed.
  ReplayMemory memory(1000);
  for (int k = 0; k < 600; ++k)
    memory.push(numbered(k));
  std::mt19937_64 rng(12345);
  std::vector<int> counts(600, 0);
  std::vector<int> idx;
  const int rounds = 4000;
  for (int round = 0; round < rounds; ++round)
  {
    memory.sample(rng, 64, idx);
    for (int i : idx)
      ++counts[i];
  }
  const double expected = rounds * 64.0 / 600.0;
  double chi2 = 0.0;
  for (int c : counts)
    chi2 += (c - expected) * (c - expected) / expected;
  EXPECT_LT(chi2, 760.0);
  EXPECT_GT(chi2, 440.0);  // suspiciously even counts would mean it is not random
  // The newest and oldest slots are as likely as the rest.
  EXPECT_GT(counts.front(), expected * 0.75);
  EXPECT_GT(counts.back(), expected * 0.75);
}

TEST(ReplayMemory, SamplingAfterWrapCoversTheWholeRing)
{
  ReplayMemory memory(100);
  for (int k = 0; k < 250; ++k)
    memory.push(numbered(k));
  std::mt19937_64 rng(3);
  std::vector<int> idx;
  std::set<float> seen;
  for (int round = 0; round < 200; ++round)
  {
    memory.sample(rng, 10, idx);
    for (int i : idx)
      seen.insert(memory.at(i).reward);
  }
  EXPECT_EQ(seen.size(), 100u);
  EXPECT_EQ(*seen.begin(), 150.0f);  // nothing older than the 100 newest
  EXPECT_EQ(*seen.rbegin(), 249.0f);
}

TEST(ReplayMemory, SameSeedSameBatches)
{
  ReplayMemory memory(1000);
  for (int k = 0; k < 500; ++k)
    memory.push(numbered(k));
  std::mt19937_64 a(99), b(99);
  std::vector<int> ia, ib;
  for (int round = 0; round < 10; ++round)
  {
    memory.sample(a, 64, ia);
    memory.sample(b, 64, ib);
    EXPECT_EQ(ia, ib);
  }
}

TEST(RandomUtils, GeneratorStateRoundTrip)
{
  std::mt19937_64 rng(5);
  for (int i = 0; i < 1000; ++i)
    rng();
  std::mt19937_64 copy;
  rngFromText(rngToText(rng), copy);
  for (int i = 0; i < 100; ++i)
    ASSERT_EQ(rng(), copy());
  EXPECT_THROW(rngFromText("not a state", copy), std::invalid_argument);
  EXPECT_NE(streamSeed(1, 1), streamSeed(1, 2));
  EXPECT_NE(streamSeed(1, 1), streamSeed(2, 1));
}

TEST(EpsilonSchedule, PaperValues)
{
  // Linear from 1.0 to 0.1, reaching 0.1 at 20,000 steps (Fig. 7), updated every step.
  const EpsilonSchedule schedule(1.0, 0.1, 20000, 1);
  EXPECT_DOUBLE_EQ(schedule.value(0), 1.0);
  EXPECT_DOUBLE_EQ(schedule.value(10000), 0.55);
  EXPECT_NEAR(schedule.value(20000), 0.1, 1e-15);
  EXPECT_NEAR(schedule.value(30000), 0.1, 1e-15);
  EXPECT_NEAR(schedule.value(1), 1.0 - 0.9 / 20000.0, 1e-15);  // changes after every step
  EXPECT_NEAR(schedule.value(19999), 0.1 + 0.9 / 20000.0, 1e-12);
  EXPECT_GT(schedule.value(19999), schedule.value(20000));
}

TEST(EpsilonSchedule, UpdateEveryHoldsTheValue)
{
  const EpsilonSchedule schedule(1.0, 0.0, 100, 10);
  EXPECT_DOUBLE_EQ(schedule.value(9), 1.0);
  EXPECT_DOUBLE_EQ(schedule.value(10), 0.9);
  EXPECT_DOUBLE_EQ(schedule.value(19), 0.9);
  EXPECT_THROW(EpsilonSchedule(1.5, 0.1, 10), std::invalid_argument);
  EXPECT_THROW(EpsilonSchedule(1.0, 0.1, 0), std::invalid_argument);
}

}  // namespace
}  // namespace snake_ddqn
