// ToJson of StoreStats: the field names are documented in store_stats.h.
#include <optional>

#include "ltt/analysis/store_stats.h"

namespace ltt {
namespace {

// null, not NaN or a sentinel, for a value that could not be computed: JSON has no NaN
nlohmann::json Value(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json ArmJson(const ArmStats& a) {
  return {{"arm", a.arm},
          {"panel", a.panel},
          {"student", a.student},
          {"teacher", a.teacher},
          {"n", a.n},
          {"failed", a.failed},
          {"mean", Value(a.mean)},
          {"sd", Value(a.sd)},
          {"cv", Value(a.cv)},
          {"ci_low", Value(a.ci_low)},
          {"ci_high", Value(a.ci_high)},
          {"iqm", Value(a.iqm)},
          {"iqm_ci_low", Value(a.iqm_ci_low)},
          {"iqm_ci_high", Value(a.iqm_ci_high)},
          {"auc_mean", Value(a.auc_mean)},
          {"advice_used_mean", Value(a.advice_used_mean)},
          {"budget_finish_episode_mean", Value(a.budget_finish_episode_mean)},
          {"budget_finished", a.budget_finished},
          {"budget_unfinished", a.budget_unfinished}};
}

nlohmann::json ComparisonJson(const ArmComparison& c) {
  return {{"first", c.first},
          {"second", c.second},
          {"n_pairs", c.n_pairs},
          {"mean_difference", Value(c.mean_difference)},
          {"paired_t", Value(c.paired_t)},
          {"paired_df", Value(c.paired_df)},
          {"paired_p", Value(c.paired_p)},
          {"p_adjusted", Value(c.p_adjusted)},
          {"significant", c.significant},
          {"welch_difference", Value(c.welch_difference)},
          {"welch_t", Value(c.welch_t)},
          {"welch_df", Value(c.welch_df)},
          {"welch_p", Value(c.welch_p)},
          {"welch_p_greater", Value(c.welch_p_greater)},
          {"welch_p_less", Value(c.welch_p_less)},
          {"poi", Value(c.poi)},
          {"poi_ci_low", Value(c.poi_ci_low)},
          {"poi_ci_high", Value(c.poi_ci_high)},
          {"notes", c.notes}};
}

nlohmann::json PanelJson(const PanelStats& p) {
  nlohmann::json comparisons = nlohmann::json::array();
  for (const ArmComparison& c : p.comparisons) comparisons.push_back(ComparisonJson(c));
  return {{"panel", p.panel}, {"arms", p.arms}, {"comparisons", comparisons}};
}

nlohmann::json ImprovementJson(const Improvement& i) {
  return {{"panel", i.panel},
          {"baseline", i.baseline},
          {"arm", i.arm},
          {"n_pairs", i.n_pairs},
          {"mean_difference", Value(i.mean_difference)},
          {"sd", Value(i.sd)},
          {"ci_low", Value(i.ci_low)},
          {"ci_high", Value(i.ci_high)}};
}

nlohmann::json ActingJson(const ActingGroup& g) {
  nlohmann::json instances = nlohmann::json::array();
  for (const ActingInstance& i : g.instances) {
    instances.push_back({{"arm", i.arm},
                         {"index", i.index},
                         {"mean", Value(i.mean)},
                         {"sd", Value(i.sd)},
                         {"cv", Value(i.cv)},
                         {"td_error_pct", Value(i.td_error_pct)}});
  }
  return {{"group", g.group},
          {"n", g.instances.size()},
          {"failed", g.failed},
          {"mean", Value(g.mean)},
          {"sd", Value(g.sd)},
          {"cv", Value(g.cv)},
          {"td_error_pct", Value(g.td_error_pct)},
          {"instances", instances}};
}

nlohmann::json TeacherJson(const TeacherStats& t) {
  return {{"arm", t.arm},
          {"name", t.name},
          {"teacher_kind", t.teacher_kind},
          {"mean_session_episodes", Value(t.mean_session_episodes)},
          {"failed", t.failed},
          {"error", t.error}};
}

template <typename T, typename F>
nlohmann::json Array(const std::vector<T>& items, F to_json) {
  nlohmann::json out = nlohmann::json::array();
  for (const T& item : items) out.push_back(to_json(item));
  return out;
}

}  // namespace

nlohmann::json ToJson(const StoreStats& s) {
  return {{"store", s.store},
          {"metric", s.metric},
          {"seed", s.seed},
          {"resamples", s.resamples},
          {"level", s.level},
          {"alpha", s.alpha},
          {"records", s.records},
          {"ignored_records", s.ignored_records},
          {"arms", Array(s.arms, ArmJson)},
          {"panels", Array(s.panels, PanelJson)},
          {"improvements", Array(s.improvements, ImprovementJson)},
          {"acting", Array(s.acting, ActingJson)},
          {"teachers", Array(s.teachers, TeacherJson)}};
}

}  // namespace ltt
