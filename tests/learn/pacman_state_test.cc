// Pac-Man's environment through the state strings: a saved state loads back exactly, two
// environments loaded with the same state and seed play on alike, a bad string names its
// field, the level's time limit counts as truncation while a capture does not, and a saved
// end loads as an end.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "ltt/core/error.h"
#include "ltt/core/rng.h"
#include "ltt/domains/pacman/engine/ghosts.h"
#include "ltt/domains/pacman/pacman_environment.h"

namespace ltt {
namespace {

PacmanEnvironment MakeEnv() {
  return PacmanEnvironment(std::make_shared<const Game>(Maze::A()),
                           std::make_shared<StandardGhosts>(), {"custom"});
}

// The state string with comma-separated field `field` (0-based) replaced.
std::string WithField(const std::string& state, int field, const std::string& value) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t comma; (comma = state.find(',', start)) != std::string::npos; start = comma + 1)
    parts.push_back(state.substr(start, comma - start));
  parts.push_back(state.substr(start));
  parts[static_cast<std::size_t>(field)] = value;
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : ",") + p;
  return out;
}

int RandomLegal(PacmanEnvironment& env, Observation& obs, Rng& rng) {
  env.Observe(0, obs);
  return obs.action(static_cast<int>(rng.Below(static_cast<std::uint32_t>(obs.num_actions()))));
}

TEST(PacmanStateTest, RoundTripAndTheSameFutureFromTheSameSeed) {
  PacmanEnvironment env = MakeEnv(), a = MakeEnv(), b = MakeEnv();
  Observation obs;
  Rng rng(8);
  env.Reset(3);
  int checked = 0;
  while (!env.terminal()) {
    const std::string saved = env.SaveState();
    if (checked++ % 25 == 0) {
      a.LoadState(saved, 99);
      b.LoadState(saved, 99);
      EXPECT_EQ(a.SaveState(), saved);
      EXPECT_EQ(a.episode_steps(), env.episode_steps());
      EXPECT_EQ(a.episode_return(), env.episode_return());
      Rng actions(static_cast<std::uint64_t>(checked));
      for (int k = 0; k < 30 && !a.terminal(); ++k) {
        const int move = RandomLegal(a, obs, actions);
        EXPECT_EQ(a.Step(move), b.Step(move));
        EXPECT_EQ(a.SaveState(), b.SaveState());
      }
    }
    env.Step(RandomLegal(env, obs, rng));
  }
  EXPECT_GT(checked, 25);
}

TEST(PacmanStateTest, TheTimeLimitTruncatesAndACaptureTerminates) {
  PacmanEnvironment env = MakeEnv();
  Observation obs;
  env.Reset(1);
  // the start, one step before the level's limit: the ghosts are still in the lair
  const std::string start = env.SaveState();
  env.LoadState(WithField(WithField(start, 1, "1999"), 3, "1999"), 1);
  EXPECT_FALSE(env.terminal());
  env.Observe(0, obs);
  env.Step(obs.action(0));
  EXPECT_TRUE(env.terminal());
  EXPECT_TRUE(env.truncated());
  EXPECT_EQ(env.episode_steps(), 2000);
  // random play from the start ends in a capture long before the limit
  Rng rng(2);
  env.Reset(2);
  while (!env.terminal()) env.Step(RandomLegal(env, obs, rng));
  EXPECT_LT(env.episode_steps(), 2000);
  EXPECT_FALSE(env.truncated());
}

// The state string has no game-over flag: a saved end (a capture, the time limit) must load
// as an end, not as a game that plays on, and say the same of truncation.
TEST(PacmanStateTest, ASavedEndLoadsAsAnEnd) {
  PacmanEnvironment env = MakeEnv(), copy = MakeEnv();
  Observation obs;
  Rng rng(2);
  env.Reset(2);
  EXPECT_FALSE(env.terminal());
  copy.LoadState(env.SaveState(), 1);
  EXPECT_FALSE(copy.terminal());
  while (!env.terminal()) env.Step(RandomLegal(env, obs, rng));
  ASSERT_FALSE(env.truncated());  // a capture
  copy.LoadState(env.SaveState(), 1);
  EXPECT_TRUE(copy.terminal());
  EXPECT_FALSE(copy.truncated());
  EXPECT_EQ(copy.SaveState(), env.SaveState());
  // one step before the limit, then the limit
  env.Reset(1);
  env.LoadState(WithField(WithField(env.SaveState(), 1, "1999"), 3, "1999"), 1);
  env.Observe(0, obs);
  env.Step(obs.action(0));
  ASSERT_TRUE(env.truncated());
  copy.LoadState(env.SaveState(), 1);
  EXPECT_TRUE(copy.terminal());
  EXPECT_TRUE(copy.truncated());
  // and a game loaded from the start plays again
  env.Reset(1);
  copy.LoadState(env.SaveState(), 1);
  EXPECT_FALSE(copy.terminal());
  EXPECT_FALSE(copy.truncated());
}

TEST(PacmanStateTest, BadStringsNameTheFieldAndChangeNothing) {
  PacmanEnvironment env = MakeEnv();
  env.Reset(1);
  const std::string start = env.SaveState();
  try {
    env.LoadState(WithField(start, 2, "lots"), 1);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("field 3 (score): 'lots'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(env.LoadState("1,2,3", 1), Error);
  EXPECT_EQ(env.SaveState(), start);
}

}  // namespace
}  // namespace ltt
