#include "shaping/relay.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "core/error.h"

namespace lagea::shaping {
namespace {

TEST(RelaySchedule, FreqFromChoicesAndStartAgentAlternates) {
  RelaySchedule relay(RelayConfig{}, 5);
  std::set<int> seen;
  for (int e = 0; e < 40; ++e) {
    relay.begin_episode();
    seen.insert(relay.freq());
    Agent first = e % 2 == 0 ? Agent::kMain : Agent::kPlain;
    Agent second = first == Agent::kMain ? Agent::kPlain : Agent::kMain;
    int f = relay.freq();
    EXPECT_EQ(relay.agent_at(0), first);
    EXPECT_EQ(relay.agent_at(f - 1), first);
    EXPECT_EQ(relay.agent_at(f), second);
    EXPECT_EQ(relay.agent_at(2 * f), first);
  }
  EXPECT_EQ(seen, (std::set<int>{50, 100, 150, 200}));
  EXPECT_DOUBLE_EQ(relay.noise_std(), 0.2);
}

TEST(RelaySchedule, StopsForGoodAfterEnoughSuccessFrames) {
  RelaySchedule relay(RelayConfig{}, 1);
  relay.end_episode(2499);
  EXPECT_TRUE(relay.active());
  relay.end_episode(1);
  EXPECT_FALSE(relay.active());
  for (int e = 0; e < 4; ++e) {
    relay.begin_episode();
    for (int t = 0; t < 500; t += 25) EXPECT_EQ(relay.agent_at(t), Agent::kMain);
  }
}

RelayConfig with_freqs(std::string freqs) {
  RelayConfig c;
  c.freqs = std::move(freqs);
  return c;
}

TEST(RelaySchedule, BadFrequencyListIsAnError) {
  EXPECT_THROW(RelaySchedule(with_freqs("50,x"), 0), lagea::Error);
  EXPECT_THROW(RelaySchedule(with_freqs("0"), 0), lagea::Error);
  EXPECT_THROW(RelaySchedule(with_freqs(""), 0), lagea::Error);
  RelaySchedule spaced(with_freqs("50, 100"), 0);  // spaces around an item are fine
  spaced.begin_episode();
  EXPECT_TRUE(spaced.freq() == 50 || spaced.freq() == 100);
}

}  // namespace
}  // namespace lagea::shaping
