// The settings of a learned teacher (one config, read and written by teacher files), the
// kinds and the forms of its teaching value, and the settings each kind is trained with by
// default. learned_teacher.h is the teachers themselves.
#pragma once

#include <cstdint>
#include <string>

#include "ltt/learn/learner.h"
#include "ltt/learn/observation.h"
#include "ltt/teach/teaching_defaults.h"

namespace ltt {

enum class TeacherKind { kQTeachOff, kQTeachOn, kZimmer };
// How Q_T is represented (and learned):
//   separate   linear in the teaching state x, one block (x, 1) per teaching action,
//              Watkins Q(lambda): the paper's reading (linear_teaching_value.h)
//   shared     linear, a value block both actions share plus an advise-only block
//   afterstate Q-Teaching only: Q_T(advise) = r_T + gamma W(b - 1, x), W tiled over the
//              budget (afterstate_value.h)
//   tiled      Zimmer only: Zimmer's own tile-coded state and Sarsa(lambda) with replacing
//              traces (zimmer_state_tiles.h, sparse_sarsa.h)
enum class TeachingValueForm { kSeparate, kShared, kAfterstate, kTiled };
TeachingValueForm ParseTeachingValueForm(const std::string& name);
std::string TeachingValueFormName(TeachingValueForm form);
TeacherKind ParseTeacherKind(const std::string& name);  // qteach-off, qteach-on, zimmer
std::string TeacherKindName(TeacherKind kind);

// The most acting features a linear teaching state takes: any dense view (Pac-Man's 16 depth
// features, the gridworld's 20 coordinates); sparse views leave phi_Sigma out of it. The
// tiled form takes a sparse view's tiles, up to kMaxTiledStateFeatures.
inline constexpr int kMaxActingFeatures = 4096;
inline constexpr int kMaxTiledStateFeatures = 1 << 16;
// gap_scale's "measure it": training sets the scale to the mean gap over the first
// kGapScaleEpisodes episodes of a student learning without advice.
inline constexpr double kAutoGapScale = -1.0;
inline constexpr int kGapScaleEpisodes = 5;
// The most hat functions f2 may take.
inline constexpr int kMaxBudgetTiles = 1024;

struct LearnedTeacherConfig {
  TeacherKind kind = TeacherKind::kQTeachOff;
  bool intention_known = false;  // adds f4
  // f4 as the announced action, one-hot over the kMaxActions action ids, instead of the
  // indicator "the announced action is not the acting policy's"
  bool intention_one_hot = false;
  int budget = kDefaultBudget;  // B, normaliser of f2
  int horizon = 500;            // H, normaliser of f3 (Zimmer: episodes per session)
  int acting_features = 7;      // size of phi_Sigma (a dense view's, up to kMaxActingFeatures)
  LearnerParams params = Defaults();
  // Beyond the paper's teaching state (each off by default, so the paper's state is kept):
  // gap_scale > 0 adds the acting policy's importance gap / gap_scale as a feature, so a
  // linear Q_T can learn a threshold on how important a state is, and, when the intention
  // is known, the size of the student's mistake (Q_Sigma(s, a*) - Q_Sigma(s, intended)) /
  // gap_scale; acting_state = false drops phi_Sigma(s, a*). (No reward scale: with linear
  // Q_T from zero weights, scaling the reward scales every weight and changes no choice.)
  double gap_scale = 0.0;
  bool acting_state = true;
  // budget_feature = false leaves f2 (budget left / B) out of the teaching state
  bool budget_feature = true;
  // budget_tiles = K > 0 gives f2 as K + 1 hat functions over b / B (budget_hat.h) instead
  // of one linear feature. 0 keeps the single linear f2.
  int budget_tiles = 0;
  TeachingValueForm value_form = TeachingValueForm::kSeparate;
  // The tiled form (Zimmer's): tilings, the episode's and the advice's bins, the seed of
  // the tilings' offsets, and whether phi_Sigma is a sparse view's tiles.
  int tilings = 8;
  int episode_bins = 30;
  int advice_bins = 16;
  std::uint64_t tiling_seed = 1;
  bool acting_sparse = false;
  // Training keeps the best teacher: after each learning session a greedy session, and the
  // weights whose greedy session earned the most teaching reward are the ones kept
  // (Zimmer's protocol; theirs keeps ties' later one).
  bool keep_best = false;

  static LearnerParams Defaults() {
    LearnerParams p;
    p.alpha = 0.002;
    p.lambda = 0.9;
    p.gamma = 0.999;
    p.epsilon = 0.0;
    return p;
  }
  // |x|: the teaching features of one action block, without its bias (linear and
  // afterstate forms)
  int state_size() const {
    return 2 + budget_size() + intention_size() + (gap_scale > 0 ? (intention_known ? 2 : 1) : 0) +
           (acting_state ? acting_features : 0);
  }
  bool afterstate() const { return value_form == TeachingValueForm::kAfterstate; }
  bool tiled() const { return value_form == TeachingValueForm::kTiled; }
  int intention_size() const { return intention_known ? (intention_one_hot ? kMaxActions : 1) : 0; }
  int num_weights() const;
  // the features f2 takes in x: none, one linear, or budget_tiles + 1 hats (afterstate:
  // none, the budget is W's tiling)
  int budget_size() const {
    if (!budget_feature || afterstate()) return 0;
    return budget_tiles > 0 ? budget_tiles + 1 : 1;
  }
  void Validate() const;  // throws ltt::Error naming the bad value
};

// The settings a teacher of this kind is trained with unless told otherwise (ltt
// train-teacher's and [[teacher]] blocks' defaults). Q-Teaching: the afterstate value over 16
// budget tiles, the gap feature at its measured scale, alpha 0.01, lambda 0.9, gamma_T
// 0.9999 (chosen on the teaching-only task and Pac-Man: docs/results/learned-teachers.md).
// Zimmer's teacher: Zimmer's own (smile's defaults): the tiled form, 8 tilings, alpha 0.02
// (0.02 / 8 a tile), lambda 0.999, gamma 0.999, epsilon 0.0001, the best of its greedy
// sessions kept.
LearnedTeacherConfig DefaultTeachingConfig(TeacherKind kind);

}  // namespace ltt
