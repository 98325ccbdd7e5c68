#include "play/play_session.h"

#include "ltt/domains/pacman/engine/state_string.h"

namespace ltt::play {

std::optional<Move> EffectiveMove(const Game& game, const GameState& state, Move key) {
  const Maze& maze = game.maze();
  if (maze.neighbour(state.pacman_node, key) != kNoNode) return key;
  if (maze.neighbour(state.pacman_node, state.pacman_last_move) != kNoNode)
    return state.pacman_last_move;
  return std::nullopt;
}

PlaySession::PlaySession(std::shared_ptr<const PlayConfig> config, std::uint64_t game_seed,
                         std::string player)
    : config_(std::move(config)),
      seed_(game_seed),
      player_(std::move(player)),
      env_(config_->game, config_->ghosts, {}) {
  // the same streams as `ltt watch` for a game seed: engine and ghosts from the episode seed
  env_.Reset(seed_);
  if (config_->advising()) advisor_.emplace(*config_, DeriveSeed(seed_, 0, 3));
  if (config_->agent) agent_.emplace(*config_->agent, *config_->game);
}

std::optional<int> PlaySession::budget_left() const {
  if (!advisor_) return std::nullopt;
  return advisor_->budget().remaining();
}

void PlaySession::CloseHint() {
  if (!hint_) return;
  steps_[hint_record_].followed = hint_->followed;
  if (hint_->followed) ++followed_;
  hint_.reset();
}

bool PlaySession::Step() {
  if (paused_ || over()) return false;
  if (!started_) started_ = std::chrono::steady_clock::now();
  const GameState& before = env_.state();
  const int step = before.total_time;
  if (agent_) key_ = agent_->Choose(before);
  std::optional<Move> given;
  if (advisor_) given = advisor_->Consider(before, EffectiveMove(*config_->game, before, key_));
  StepRecord record;
  record.step = step;
  record.state = FormatState(config_->game->maze(), before);
  record.key = key_;
  record.move = given && config_->mode == HintMode::kObey ? *given : key_;
  record.hint = given;
  if (given) {
    CloseHint();  // a new hint replaces the one drawn
    ++hints_;
    hint_ = ShownHint{*given, step, step + config_->hint_steps, false};
    hint_record_ = steps_.size();
  }
  if (hint_ && key_ == hint_->move) hint_->followed = true;
  const Move command = record.move;
  steps_.push_back(std::move(record));
  // the move the command makes, read before the step changes the state
  const std::optional<Move> executed =
      advisor_ ? EffectiveMove(*config_->game, before, command) : std::nullopt;
  const double reward = env_.Step(Index(command));
  if (advisor_) advisor_->AfterStep(executed, reward, env_.terminal());
  if (hint_ && env_.state().total_time >= hint_->until) CloseHint();
  if (env_.terminal()) {
    CloseHint();
    const StepEvents& ev = env_.last_events();
    ending_ = ev.caught          ? "caught"
              : ev.level_cleared ? "level cleared"
              : ev.time_limit    ? "time limit"
                                 : "over";
    if (advisor_) advisor_->EndGame(env_.state().score);
    seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - *started_).count();
  }
  return true;
}

void PlaySession::Abandon(const std::string& why) {
  if (over()) return;
  CloseHint();
  abandoned_ = true;
  ending_ = why;
  if (advisor_) advisor_->EndGame(env_.state().score);
  if (started_)
    seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - *started_).count();
}

GameRecord PlaySession::TakeRecord() {
  GameRecord g;
  g.condition = config_->Condition();
  g.teacher = config_->teacher.text;
  g.mode = HintModeName(config_->mode);
  g.player = player_;
  g.student = config_->agent ? "agent:" + config_->agent_name : "human";
  g.rules = config_->rules_name;
  g.seed = seed_;
  g.score = env_.state().score;
  g.length = env_.state().total_time;
  g.budget = config_->advising() ? config_->budget : 0;
  g.hints = hints_;
  g.hints_followed = followed_;
  g.ending = ending_;
  g.complete = complete();
  g.seconds = seconds_;
  g.steps = std::move(steps_);
  steps_.clear();
  return g;
}

}  // namespace ltt::play
