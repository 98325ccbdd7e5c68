// The terminal report of `ltt stats`: the StoreStats as aligned tables.
#pragma once

#include <string>

#include "ltt/analysis/store_stats.h"

namespace ltt {

// Sections for the arms, each panel's comparisons, the improvements over a baseline, the
// acting policies and the learned teachers; empty sections are left out. A value that could
// not be computed prints as "-", and each comparison's notes say why.
std::string FormatStoreStats(const StoreStats& stats);

}  // namespace ltt
