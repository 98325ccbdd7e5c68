// Action-specific feature sets: (state, move) -> a fixed-length vector. A learner's value of
// a move is bias + weights . features. Extraction writes into buffers the
// caller owns and allocates nothing; an instance keeps scratch space, so give each thread
// its own.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "ltt/domains/pacman/engine/game_state.h"
#include "ltt/domains/pacman/engine/maze.h"

namespace ltt {

class FeatureSet {
 public:
  virtual ~FeatureSet() = default;
  virtual std::string_view name() const = 0;
  virtual int size() const = 0;
  // A short name of feature i (0 <= i < size()), for people reading features: "f3" unless
  // the set names its own.
  virtual std::string FeatureName(int i) const { return "f" + std::to_string(i); }
  // Features of `move` (legal at Pac-Man's node) in `state`; out.size() == size().
  virtual void Extract(const GameState& state, Move move, std::span<double> out) = 0;
  // Features of every move of `moves`, row after row (moves.size() * size() values).
  // Sets whose features share per-state work override this.
  virtual void ExtractAll(const GameState& state, const MoveList& moves, std::span<double> out);
};

// "depth" (16 features) or "custom" (7); throws ltt::Error naming the value otherwise.
std::unique_ptr<FeatureSet> MakeFeatureSet(const std::string& name,
                                           std::shared_ptr<const Maze> maze);
// The number of features of a named set, without building it.
int FeatureSetSize(const std::string& name);

}  // namespace ltt
