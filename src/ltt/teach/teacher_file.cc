#include "ltt/teach/teacher_file.h"

#include <algorithm>
#include <array>
#include <sstream>
#include <string_view>

#include "ltt/core/error.h"
#include "ltt/core/line_file.h"
#include "ltt/core/text_file.h"

namespace ltt {
namespace {

// KEY 'VALUE': expected a whole number >= lo
int WholeNumber(const LineField& f, int lo) {
  return static_cast<int>(f.Whole(lo, 1e9, "a whole number >= " + std::to_string(lo)));
}

struct Reading {
  TeacherFile f;
  bool have_kind = false, have_bias = false, have_weights = false;
};

struct TeacherKey {
  std::string_view name;
  void (*read)(const LineField& f, Reading& r);
};

// A parser of the learned-teacher layer whose error becomes the line's.
template <typename Parse>
auto OnLine(const LineField& f, Parse parse) {
  try {
    return parse(f.value());
  } catch (const Error& e) {
    f.Fail(e.what());
  }
}

constexpr std::array<TeacherKey, 33> kTeacherKeys{{
    {"kind",
     [](const LineField& f, Reading& r) {
       r.f.config.kind = OnLine(f, ParseTeacherKind);
       r.have_kind = true;
     }},
    {"intention",
     [](const LineField& f, Reading& r) {
       if (f.value() != "known" && f.value() != "unknown")
         f.Fail("intention '" + f.value() + "': expected known or unknown");
       r.f.config.intention_known = f.value() == "known";
     }},
    {"budget", [](const LineField& f, Reading& r) { r.f.config.budget = WholeNumber(f, 1); }},
    {"horizon", [](const LineField& f, Reading& r) { r.f.config.horizon = WholeNumber(f, 1); }},
    {"domain",
     [](const LineField& f, Reading& r) {
       const std::string& v = f.value();
       if (v.empty() || v.size() > 64 || v.find_first_of(" \t") != std::string::npos)
         f.Fail("domain '" + Shorten(v) + "': expected a domain name");
       r.f.domain = v;
     }},
    {"acting-features",
     [](const LineField& f, Reading& r) {
       // which views the domain has is checked where the file is used (CheckTeacherFileFits)
       if (f.value().empty() || f.value().size() > 64)
         f.Fail("acting-features '" + Shorten(f.value()) + "': expected a feature view name");
       r.f.acting_features = f.value();
     }},
    {"acting-size",
     [](const LineField& f, Reading& r) { r.f.config.acting_features = WholeNumber(f, 1); }},
    {"alpha", [](const LineField& f, Reading& r) { r.f.config.params.alpha = f.Number(); }},
    {"lambda", [](const LineField& f, Reading& r) { r.f.config.params.lambda = f.Number(); }},
    {"gamma", [](const LineField& f, Reading& r) { r.f.config.params.gamma = f.Number(); }},
    {"gap-feature", [](const LineField& f, Reading& r) { r.f.config.gap_scale = f.Number(); }},
    {"acting-state", [](const LineField& f, Reading& r) { r.f.config.acting_state = f.YesNo(); }},
    {"budget-feature",
     [](const LineField& f, Reading& r) { r.f.config.budget_feature = f.YesNo(); }},
    {"intention-feature",
     [](const LineField& f, Reading& r) {
       if (f.value() != "indicator" && f.value() != "one-hot")
         f.Fail("intention-feature '" + f.value() + "': expected indicator or one-hot");
       r.f.config.intention_one_hot = f.value() == "one-hot";
     }},
    {"budget-tiles",
     [](const LineField& f, Reading& r) {
       r.f.config.budget_tiles = WholeNumber(f, 0);
       if (r.f.config.budget_tiles > kMaxBudgetTiles)
         f.Fail("budget-tiles " + f.value() + ": expected 0.." + std::to_string(kMaxBudgetTiles));
     }},
    {"value-form", [](const LineField& f,
                      Reading& r) { r.f.config.value_form = OnLine(f, ParseTeachingValueForm); }},
    {"tilings", [](const LineField& f, Reading& r) { r.f.config.tilings = WholeNumber(f, 1); }},
    {"episode-bins",
     [](const LineField& f, Reading& r) { r.f.config.episode_bins = WholeNumber(f, 1); }},
    {"advice-bins",
     [](const LineField& f, Reading& r) { r.f.config.advice_bins = WholeNumber(f, 1); }},
    {"tiling-seed", [](const LineField& f, Reading& r) { r.f.config.tiling_seed = f.Seed(); }},
    {"acting-sparse", [](const LineField& f, Reading& r) { r.f.config.acting_sparse = f.YesNo(); }},
    {"epsilon", [](const LineField& f, Reading& r) { r.f.config.params.epsilon = f.Number(); }},
    {"keep-best", [](const LineField& f, Reading& r) { r.f.config.keep_best = f.YesNo(); }},
    {"sessions", [](const LineField& f, Reading& r) { r.f.sessions = WholeNumber(f, 0); }},
    {"seed", [](const LineField& f, Reading& r) { r.f.seed = f.Seed(); }},
    {"command", [](const LineField& f, Reading& r) { r.f.command = f.value(); }},
    {"session-episodes",
     [](const LineField& f, Reading& r) { r.f.mean_session_episodes = f.Number(); }},
    {"budget-finish", [](const LineField& f, Reading& r) { r.f.mean_budget_finish = f.Number(); }},
    {"validation",
     [](const LineField& f, Reading& r) {
       std::istringstream scores(f.value());
       for (std::string part; scores >> part;)
         r.f.validation_scores.push_back(ParseFiniteNumber(f.source(), f.line(), f.key(), part));
       if (r.f.validation_scores.empty() || r.f.validation_scores.size() > 1000)
         f.Fail("validation: expected 1 to 1000 scores");
     }},
    {"chosen", [](const LineField& f, Reading& r) { r.f.chosen = WholeNumber(f, 0); }},
    {"bias",
     [](const LineField& f, Reading& r) {
       r.f.bias = f.Weight();
       r.have_bias = true;
     }},
    {"weights",
     [](const LineField& f, Reading& r) {
       r.f.weights = f.Weights(WholeNumber(f, 0));
       r.have_weights = true;
     }},
    {"end", nullptr},  // the reader's own
}};

}  // namespace

std::unique_ptr<LearnedTeacher> TeacherFile::MakeTeacher() const {
  std::unique_ptr<LearnedTeacher> teacher = MakeLearnedTeacher(config);
  teacher->SetWeights(bias, weights);
  teacher->SetTraining(false, 0.0);
  return teacher;
}

TeacherFile TeacherFile::FromTeacher(const LearnedTeacher& teacher,
                                     const std::string& acting_features) {
  TeacherFile f;
  f.config = teacher.config();
  f.acting_features = acting_features;
  f.bias = teacher.bias();
  const auto weights = teacher.weights();
  f.weights.assign(weights.begin(), weights.end());
  return f;
}

TeacherFile ParseTeacherFile(const std::string& text, const std::string& source) {
  LineFileReader file(text, source);
  if (file.last_line() == 0 || file.TrimmedLine(1) != "ltt-teacher 1")
    file.Fail(
        1,
        "expected 'ltt-teacher 1' on the first line (not a teacher file, or a newer ltt wrote it)");
  Reading r;
  const bool ended = file.ReadKeys(1, [&](const LineField& f) {
    const auto key = std::find_if(kTeacherKeys.begin(), kTeacherKeys.end(),
                                  [&](const TeacherKey& k) { return k.name == f.key(); });
    if (key == kTeacherKeys.end() || !key->read) f.Fail("unknown key '" + f.key() + "'");
    key->read(f, r);
  });
  TeacherFile& f = r.f;
  const int last = file.last_line();
  if (!r.have_kind) file.Fail(last, "no 'kind' line");
  if (!r.have_bias || !r.have_weights) file.Fail(last, "no 'bias' or 'weights' line");
  if (!ended) file.Fail(last, "no 'end' line (truncated file?)");
  try {
    f.config.Validate();
  } catch (const Error& e) {
    file.Fail(last, e.what());
  }
  if (!f.validation_scores.empty() && f.chosen >= static_cast<int>(f.validation_scores.size()))
    file.Fail(last, "chosen " + std::to_string(f.chosen) + ": expected below the " +
                        std::to_string(f.validation_scores.size()) + " validation scores");
  if (static_cast<int>(f.weights.size()) != f.config.num_weights())
    file.Fail(last, std::to_string(f.weights.size()) + " weights, expected " +
                        std::to_string(f.config.num_weights()) +
                        " for this kind, intention and acting size");
  // the acting size against the acting view is the domain's to check, where the file is used
  // (CheckTeacherFileFits)
  return f;
}

TeacherFile ReadTeacherFile(const std::string& path) {
  return ParseTeacherFile(ReadTextFile(path, "teacher file"), path);
}

std::string FormatTeacherFile(const TeacherFile& f) {
  LineFileWriter out("ltt-teacher", 1);
  if (f.domain != kDomainOfUnnamedFiles) out.Text("domain", f.domain);
  out.Text("kind", TeacherKindName(f.config.kind))
      .Text("intention", f.config.intention_known ? "known" : "unknown")
      .Whole("budget", f.config.budget)
      .Whole("horizon", f.config.horizon)
      .Text("acting-features", f.acting_features)
      .Whole("acting-size", f.config.acting_features)
      .Number("alpha", f.config.params.alpha)
      .Number("lambda", f.config.params.lambda)
      .Number("gamma", f.config.params.gamma);
  // written only when they differ from the paper's teaching state, so such files stay as
  // they were and older ltt versions still read them
  if (f.config.gap_scale > 0) out.Number("gap-feature", f.config.gap_scale);
  if (!f.config.acting_state) out.YesNo("acting-state", false);
  if (f.config.value_form != TeachingValueForm::kSeparate)
    out.Text("value-form", TeachingValueFormName(f.config.value_form));
  if (!f.config.budget_feature) out.YesNo("budget-feature", false);
  if (f.config.budget_tiles > 0) out.Whole("budget-tiles", f.config.budget_tiles);
  if (f.config.intention_one_hot) out.Text("intention-feature", "one-hot");
  if (f.config.tiled())
    out.Whole("tilings", f.config.tilings)
        .Whole("episode-bins", f.config.episode_bins)
        .Whole("advice-bins", f.config.advice_bins)
        .Seed("tiling-seed", f.config.tiling_seed)
        .YesNo("acting-sparse", f.config.acting_sparse);
  if (f.config.params.epsilon != 0) out.Number("epsilon", f.config.params.epsilon);
  if (f.config.keep_best) out.YesNo("keep-best", true);
  out.Whole("sessions", f.sessions)
      .Number("session-episodes", f.mean_session_episodes)
      .Number("budget-finish", f.mean_budget_finish)
      .Seed("seed", f.seed);
  if (!f.command.empty()) out.Text("command", f.command);
  if (!f.validation_scores.empty()) {
    std::string scores;
    for (const double v : f.validation_scores)
      scores += (scores.empty() ? "" : " ") + ExactNumber(v);
    out.Text("validation", scores).Whole("chosen", f.chosen);
  }
  return out.Number("bias", f.bias).Weights(f.weights).End();
}

void WriteTeacherFile(const std::string& path, const TeacherFile& file) {
  WriteTextFileAtomically(path, FormatTeacherFile(file), "teacher file");
}

}  // namespace ltt
