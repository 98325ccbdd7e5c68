// Ms. Pac-Man as an Environment: Pac-Man's legal moves are the actions (their Move index is
// the action id), each feature set is a view, the reward is the score difference. Per step,
// the ghosts decide on the same pre-step state as Pac-Man (as in the reference harness).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "ltt/domains/pacman/engine/ghosts.h"
#include "ltt/domains/pacman/features/feature_set.h"
#include "ltt/learn/environment.h"

namespace ltt {

class PacmanEnvironment final : public Environment {
 public:
  // `views`: feature set names, e.g. {"depth", "custom"}.
  PacmanEnvironment(std::shared_ptr<const Game> game, std::shared_ptr<const GhostController> ghosts,
                    const std::vector<std::string>& views);

  int ViewIndex(const std::string& name) const override;
  int ViewSize(int view) const override;
  void Reset(std::uint64_t episode_seed) override;
  bool terminal() const override { return state_.game_over; }
  void Observe(int view, Observation& out) override;
  double Step(int action_id) override;
  double episode_return() const override { return state_.score; }
  int episode_steps() const override { return state_.total_time; }
  std::string FeatureName(int view, int i) const override {
    return views_[static_cast<std::size_t>(view)]->FeatureName(i);
  }
  // cut off by the level's time limit, neither caught nor the maze cleared
  bool truncated() const override { return state_.game_over && last_.time_limit && !last_.caught; }
  // The reference framework's 28-field state string (state_string.h); the engine's
  // and the ghosts' random numbers after a load come from the seed given.
  std::string SaveState() const override;
  // In words too, the state string is the one a person can give to `ltt inspect --state`.
  std::string DescribeState() const override { return SaveState(); }
  void LoadState(std::string_view text, std::uint64_t episode_seed) override;

  // For replays and tools: start from a given state, step with given ghost commands.
  void ResetTo(const GameState& state, std::uint64_t episode_seed);
  StepEvents StepWith(Move pacman, const GhostCommands& ghosts);

  const GameState& state() const { return state_; }
  const Game& game() const { return *game_; }
  const StepEvents& last_events() const { return last_; }

 private:
  std::shared_ptr<const Game> game_;
  std::shared_ptr<const GhostController> ghosts_;
  std::vector<std::string> view_names_;
  std::vector<std::unique_ptr<FeatureSet>> views_;
  GameState state_;
  StepEvents last_;
  Rng engine_rng_, ghost_rng_;
};

}  // namespace ltt
