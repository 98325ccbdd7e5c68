// The terminal report of `ltt stats`: the StoreStats as aligned tables.
#pragma once

#include <string>
#include <vector>

#include "ltt/analysis/store_stats.h"

namespace ltt {

// The cells of one of the tables below, so that `ltt report` can show the very columns
// `ltt stats` prints (as Markdown) without a second copy of their formatting.
struct StatsTableCells {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};
// The student arms (of one panel, or of every panel when `panel` is empty).
StatsTableCells ArmCells(const StoreStats& stats, const std::string& panel = "");
// A panel's pairwise comparisons.
StatsTableCells ComparisonCells(const StoreStats& stats, const PanelStats& panel);

// Sections for the arms, each panel's comparisons, the improvements over a baseline, the
// acting policies and the learned teachers; empty sections are left out. A value that could
// not be computed prints as "-", and each comparison's notes say why.
std::string FormatStoreStats(const StoreStats& stats);

}  // namespace ltt
