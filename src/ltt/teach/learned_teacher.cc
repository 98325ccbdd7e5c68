#include "ltt/teach/learned_teacher.h"

#include <algorithm>
#include <cmath>

#include "ltt/core/error.h"
#include "ltt/teach/q_teaching.h"
#include "ltt/teach/zimmer_teacher.h"

namespace ltt {

TeacherKind ParseTeacherKind(const std::string& name) {
  if (name == "qteach-off") return TeacherKind::kQTeachOff;
  if (name == "qteach-on") return TeacherKind::kQTeachOn;
  if (name == "zimmer") return TeacherKind::kZimmer;
  throw Error("learned teacher '" + name + "': expected qteach-off, qteach-on or zimmer");
}

std::string TeacherKindName(TeacherKind kind) {
  switch (kind) {
    case TeacherKind::kQTeachOff:
      return "qteach-off";
    case TeacherKind::kQTeachOn:
      return "qteach-on";
    case TeacherKind::kZimmer:
      return "zimmer";
  }
  return "?";
}

TeachingValueForm ParseTeachingValueForm(const std::string& name) {
  if (name == "separate") return TeachingValueForm::kSeparate;
  if (name == "shared") return TeachingValueForm::kShared;
  if (name == "afterstate") return TeachingValueForm::kAfterstate;
  if (name == "tiled") return TeachingValueForm::kTiled;
  throw Error("teaching value form '" + name + "': expected separate, shared, afterstate or tiled");
}

std::string TeachingValueFormName(TeachingValueForm form) {
  switch (form) {
    case TeachingValueForm::kSeparate:
      return "separate";
    case TeachingValueForm::kShared:
      return "shared";
    case TeachingValueForm::kAfterstate:
      return "afterstate";
    case TeachingValueForm::kTiled:
      return "tiled";
  }
  return "?";
}

void LearnedTeacherConfig::Validate() const {
  if (budget < 1) throw Error("teacher budget " + std::to_string(budget) + ": expected >= 1");
  if (budget_tiles < 0 || budget_tiles > kMaxBudgetTiles)
    throw Error("teacher budget tiles " + std::to_string(budget_tiles) + ": expected 0.." +
                std::to_string(kMaxBudgetTiles));
  if (horizon < 1) throw Error("teacher horizon " + std::to_string(horizon) + ": expected >= 1");
  if (!(gap_scale >= 0.0) || !std::isfinite(gap_scale))
    throw Error("teacher gap scale " + std::to_string(gap_scale) +
                ": expected 0 (no gap feature) or a positive number");
  const int most_acting = tiled() ? kMaxTiledStateFeatures : kMaxActingFeatures;
  if ((acting_state || tiled()) && (acting_features < 1 || acting_features > most_acting))
    throw Error("acting features " + std::to_string(acting_features) + ": expected 1.." +
                std::to_string(most_acting));
  if (tiled() && kind != TeacherKind::kZimmer)
    throw Error(
        "the tiled value form is Zimmer's teacher's (its state and Sarsa(lambda)); Q-Teaching "
        "takes separate, shared or afterstate");
  if (tiled() && (tilings < 1 || tilings > 64))
    throw Error("teacher tilings " + std::to_string(tilings) + ": expected 1..64");
  if (tiled() && (episode_bins < 1 || episode_bins > 100000))
    throw Error("teacher episode bins " + std::to_string(episode_bins) + ": expected 1..100000");
  if (tiled() && (advice_bins < 1 || advice_bins > 100000))
    throw Error("teacher advice bins " + std::to_string(advice_bins) + ": expected 1..100000");
  if (intention_one_hot && !intention_known)
    throw Error("the one-hot announced action (f4) needs the intention known");
  if (afterstate() && kind == TeacherKind::kZimmer)
    throw Error(
        "the afterstate value form needs a reward known when the teacher decides "
        "(Q-Teaching's); Zimmer's reward is the student's later progress: use tiled, separate "
        "or shared");
  if (afterstate() && budget_tiles < 1)
    throw Error("the afterstate value form needs budget tiles >= 1, got " +
                std::to_string(budget_tiles));
  if ((kind == TeacherKind::kQTeachOn || kind == TeacherKind::kZimmer) && !intention_known)
    throw Error(TeacherKindName(kind) +
                " needs the student's intended action: use intention known");
  params.Validate();
}

int LearnedTeacherConfig::num_weights() const {
  if (tiled()) {
    // as zimmer_state_tiles.h lays them out: the state's features, then per tiling the
    // intended action's bins and the episode's and the advice's with their end bins
    return 2 * (acting_features + tilings * (kMaxActions + episode_bins + 2 + advice_bins + 2));
  }
  return afterstate() ? budget_tiles * (state_size() + 1) : 2 * (state_size() + 1);
}

LearnedTeacherConfig DefaultTeachingConfig(TeacherKind kind) {
  LearnedTeacherConfig c;
  c.kind = kind;
  c.params = LearnedTeacherConfig::Defaults();
  if (kind == TeacherKind::kZimmer) {
    c.value_form = TeachingValueForm::kTiled;
    c.params.alpha = 0.02;
    c.params.lambda = 0.999;
    c.params.gamma = 0.999;
    c.params.epsilon = 0.0001;
    c.keep_best = true;
    return c;
  }
  c.value_form = TeachingValueForm::kAfterstate;
  c.budget_tiles = 16;
  c.gap_scale = kAutoGapScale;
  c.params.alpha = 0.01;
  c.params.gamma = 0.9999;
  return c;
}

namespace {

// checked before any storage is sized from it
const LearnedTeacherConfig& Validated(const LearnedTeacherConfig& config) {
  config.Validate();
  return config;
}

// The linear value a teacher of this config holds: its own, or the smallest when it uses
// another form.
LearnedTeacherConfig LinearPart(const LearnedTeacherConfig& c) {
  if (!c.afterstate() && !c.tiled()) return c;
  LearnedTeacherConfig small = c;
  small.value_form = TeachingValueForm::kSeparate;
  small.acting_state = false;
  small.gap_scale = 0.0;
  small.intention_known = false;
  small.budget_feature = false;
  return small;
}

}  // namespace

LearnedTeacher::LearnedTeacher(const LearnedTeacherConfig& config)
    : config_(Validated(config)), linear_(LinearPart(config_)) {}

double LearnedTeacher::bias() const { return other_ ? 0.0 : linear_.learner().q().bias(); }

std::span<const double> LearnedTeacher::weights() const {
  return other_ ? other_->weights() : linear_.learner().q().weights();
}

void LearnedTeacher::SetWeights(double bias, std::span<const double> weights) {
  if (other_)
    other_->SetWeights(weights);
  else
    linear_.learner().q().SetWeights(bias, {weights.begin(), weights.end()});
}

bool LearnedTeacher::AllFinite() const {
  return other_ ? other_->AllFinite() : linear_.learner().q().AllFinite();
}

QLambda& LearnedTeacher::q_learner() {
  if (other_)
    throw Error("the " + TeachingValueFormName(config_.value_form) +
                " teaching value has no linear action-value learner");
  return linear_.learner();
}

std::unique_ptr<LearnedTeacher> MakeLearnedTeacher(const LearnedTeacherConfig& config) {
  if (config.kind == TeacherKind::kZimmer) return std::make_unique<ZimmerTeacher>(config);
  return std::make_unique<QTeaching>(config);
}

}  // namespace ltt
