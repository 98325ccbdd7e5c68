#include "progress.h"

#include <fmt/core.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>

#include "ltt/store/records.h"
#include "ltt/store/summaries.h"

namespace ltt::cli {

Progress::Progress(std::string label, long total)
    : label_(std::move(label)),
      total_(total),
      enabled_(isatty(STDERR_FILENO) != 0 && total > 0),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

Progress::~Progress() {
  if (enabled_) std::fprintf(stderr, "\r\033[K");
}

void Progress::Update(long done, const std::string& note) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (done < total_ && now - last_draw_ < std::chrono::milliseconds(200)) return;
  last_draw_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double share = static_cast<double>(done) / static_cast<double>(total_);
  const double eta = share > 0 ? elapsed * (1.0 - share) / share : 0.0;
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(share * kWidth);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(kWidth, '.');
  std::fprintf(stderr, "\r%s [%s] %ld/%ld  ETA %.0fs%s%s\033[K", label_.c_str(), bar.c_str(), done,
               total_, eta, note.empty() ? "" : "  last: ", note.c_str());
  std::fflush(stderr);
}

std::string JobHeadline(const TrialRecord& r) {
  std::string head = r.arm + " #" + std::to_string(r.trial);
  if (r.failed) return head + " failed";
  const std::string where = "record " + r.arm + "/" + std::to_string(r.trial);
  const std::string kind = SummaryKind(r.summary, where);
  if (kind == TrialSummary::kKind) {
    const TrialSummary s = TrialSummary::FromJson(r.summary, where);
    if (std::isfinite(s.average_score))
      head += fmt::format(": score {:.1f}, advice {}", s.average_score, s.advice_used);
  } else if (kind == ActingSummary::kKind) {
    const double mean = ActingSummary::FromJson(r.summary, where).mean;
    if (std::isfinite(mean)) head += fmt::format(": mean {:.1f}", mean);
  } else if (kind == SelectionSummary::kKind) {
    const double mean = SelectionSummary::FromJson(r.summary, where).mean;
    if (std::isfinite(mean)) head += fmt::format(": mean {:.1f}", mean);
  }
  return head;
}

}  // namespace ltt::cli
