#include "ltt/domains/pacman/features/feature_set.h"

#include "ltt/core/error.h"
#include "ltt/domains/pacman/features/custom_features.h"
#include "ltt/domains/pacman/features/depth_features.h"

namespace ltt {

void FeatureSet::ExtractAll(const GameState& state, const MoveList& moves, std::span<double> out) {
  const auto n = static_cast<std::size_t>(size());
  for (int i = 0; i < moves.size(); ++i)
    Extract(state, moves[i], out.subspan(static_cast<std::size_t>(i) * n, n));
}

std::unique_ptr<FeatureSet> MakeFeatureSet(const std::string& name,
                                           std::shared_ptr<const Maze> maze) {
  if (name == "depth") return std::make_unique<DepthFeatures>(std::move(maze));
  if (name == "custom") return std::make_unique<CustomFeatures>(std::move(maze));
  throw Error("feature set '" + name + "': expected 'depth' or 'custom'");
}

int FeatureSetSize(const std::string& name) {
  if (name == "depth") return DepthFeatures::kSize;
  if (name == "custom") return CustomFeatures::kSize;
  throw Error("feature set '" + name + "': expected 'depth' or 'custom'");
}

}  // namespace ltt
