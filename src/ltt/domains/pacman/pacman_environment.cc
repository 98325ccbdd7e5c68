#include "ltt/domains/pacman/pacman_environment.h"

#include "ltt/core/error.h"
#include "ltt/domains/pacman/engine/state_string.h"

namespace ltt {

PacmanEnvironment::PacmanEnvironment(std::shared_ptr<const Game> game,
                                     std::shared_ptr<const GhostController> ghosts,
                                     const std::vector<std::string>& views)
    : game_(std::move(game)), ghosts_(std::move(ghosts)), view_names_(views) {
  for (const std::string& name : views) {
    views_.push_back(MakeFeatureSet(name, game_->maze_ptr()));
    if (views_.back()->size() > kMaxFeatures)
      throw Error("feature set '" + name + "': " + std::to_string(views_.back()->size()) +
                  " features, more than a Pac-Man policy file holds (" +
                  std::to_string(kMaxFeatures) + ")");
  }
  state_ = game_->NewGame();
}

int PacmanEnvironment::ViewIndex(const std::string& name) const {
  for (std::size_t i = 0; i < view_names_.size(); ++i)
    if (view_names_[i] == name) return static_cast<int>(i);
  return -1;
}

int PacmanEnvironment::ViewSize(int view) const {
  return views_[static_cast<std::size_t>(view)]->size();
}

void PacmanEnvironment::Reset(std::uint64_t episode_seed) {
  ResetTo(game_->NewGame(), episode_seed);
}

void PacmanEnvironment::ResetTo(const GameState& state, std::uint64_t episode_seed) {
  state_ = state;
  last_ = StepEvents{};
  engine_rng_.Seed(DeriveSeed(episode_seed, 0, 1));
  ghost_rng_.Seed(DeriveSeed(episode_seed, 0, 2));
}

void PacmanEnvironment::Observe(int view, Observation& out) {
  FeatureSet& features = *views_[static_cast<std::size_t>(view)];
  const MoveList& legal = game_->LegalMoves(state_);
  out.Reset(legal.size(), features.size());
  for (int i = 0; i < legal.size(); ++i) out.set_action(i, Index(legal[i]));
  features.ExtractAll(state_, legal, out.mutable_rows());
}

std::string PacmanEnvironment::SaveState() const { return FormatState(game_->maze(), state_); }

void PacmanEnvironment::LoadState(std::string_view text, std::uint64_t episode_seed) {
  GameState state = ParseState(game_->maze(), text);
  // The state string has no game-over flag (the reference framework's format), but a state
  // in which the game has ended says so itself: no life left, the level cleared or its time
  // used up (what Game::Step ends a game on). Without this a saved end loads as a game still
  // running, and the next step plays on past the end.
  const bool cleared = state.pills_left() == 0 && state.power_pills_left() == 0;
  const bool out_of_time = state.level_time >= game_->rules().level_limit;
  state.game_over = state.lives <= 0 || cleared || out_of_time;
  ResetTo(state, episode_seed);
  // the end's events as the step that ended the game had them, so that truncated() (the
  // time limit, without a capture) says of the loaded end what it said of the saved one
  last_.caught = state.lives <= 0;
  last_.level_cleared = cleared;
  last_.time_limit = out_of_time && !cleared;
  last_.game_over = state.game_over;
}

double PacmanEnvironment::Step(int action_id) {
  const GhostCommands commands = ghosts_->Decide(*game_, state_, ghost_rng_);
  return StepWith(MoveFromIndex(action_id), commands).reward;
}

StepEvents PacmanEnvironment::StepWith(Move pacman, const GhostCommands& ghosts) {
  last_ = game_->Step(state_, pacman, ghosts, engine_rng_);
  return last_;
}

}  // namespace ltt
