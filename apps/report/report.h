// `ltt report`: reads results stores and writes report.md. For the paper's experiments: every
// table next to the paper's numbers, significance marks, and the paper's claims marked held /
// not held / not shown / underpowered, each with the rule it is judged by, or "not tested at
// this scale" when a store was not made at the paper's sizes. A store of any other experiment gets
// a section titled by its name instead: per panel the statistics `ltt stats` prints and the figures
// of `ltt plot` (plot_data.h), and no word about the paper. Beside report.md: the figures' data as
// CSV, and the figures themselves, drawn by the compiled-in matplotlib script run with Debian's
// python3 (skipped, and said so, without python3 or matplotlib; a script that fails otherwise is an
// error, after report.md is written). Two stores of one experiment, or one store given twice, are
// refused.
#pragma once

#include <string>
#include <vector>

namespace ltt {

struct ReportOptions {
  std::vector<std::string> stores;
  std::string out_dir;
  std::string python = "/usr/bin/python3";
  bool figures = true;
  std::string title_note;  // e.g. the command and wall time of the run
};

struct ReportResult {
  std::string report_path;
  std::vector<std::string> figures;  // written
  bool figures_skipped = false;
  bool figures_unavailable = false;  // python3 or its matplotlib is missing: tables only
  std::string figures_note;
  bool paper = false;  // a store of the paper's experiments was given: claims were tested
  int claims_held = 0, claims_total = 0;
  int claims_not_shown = 0;           // a difference the claim needs is not significant
  int claims_underpowered = 0;        // "no difference" claims the test could not have refuted
  int claims_not_at_paper_sizes = 0;  // from stores made at other sizes: not counted
  int claims_not_tested = 0;          // without the data
};

ReportResult WriteReport(const ReportOptions& options);

// The summary line of the claims: "k of n claims tested at the paper's sizes held, ..." or,
// when no store was made at the paper's sizes, a line that counts none.
std::string ClaimsLine(const ReportResult& result);

}  // namespace ltt
