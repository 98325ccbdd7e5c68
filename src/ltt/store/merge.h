// Combines the stores of the shards of one experiment into one store.
#pragma once

#include <string>
#include <vector>

#include "ltt/core/error.h"

namespace ltt {

// All inputs must share one config_hash (else ltt::Error naming the odd file). A trial or
// artifact present in several inputs must be identical in all of them, but for a trial's wall
// time (`seconds`, which differs between two runs of one job), else an Error naming both files,
// and is kept once (as the first input has it). `out` must not exist yet, nor be an input by
// another name. Inputs must be regular files (checked before anything is opened). Everything is
// checked before anything is written, and the store is built in a unique temporary beside `out` and
// renamed at the end, so a failed merge leaves no `out` behind. The merged manifest is the first
// input's, as shard 0 of 1, with merged_shards listing the shards of the inputs. `out` is locked as
// a store being written (StoreLock) for the whole merge.
void MergeStores(const std::string& out, const std::vector<std::string>& inputs);

}  // namespace ltt
