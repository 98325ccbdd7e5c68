// The report's section for a store whose experiment is not one of the paper's: the statistics
// of `ltt stats` per panel (as Markdown tables, the same columns), its significance marks, and
// the panel's figures (plot_data.h) that the figure script wrote.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "report/plot_data.h"
#include "report/report_common.h"

namespace ltt::report {

// The experiment names of the paper's four experiments (experiments/*.toml).
bool IsPaperExperiment(const std::string& name);

// Links the figures of `panels` found in out_dir/figures (report.md links from out_dir).
void GenericSection(const StoreData& d, const PlotStats& stats,
                    const std::vector<PlotPanel>& panels, const std::string& out_dir,
                    std::ostream& md);

}  // namespace ltt::report
