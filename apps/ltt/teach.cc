// ltt teach: one student's training run with advice under the paper's protocol;
// ltt train-teacher: train a learned teacher (Q-Teaching or Zimmer) and save it.
#include <fmt/core.h>

#include <charconv>
#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "domain_option.h"
#include "ltt/core/error.h"
#include "ltt/core/text_file.h"
#include "ltt/registry/registry.h"
#include "ltt/registry/teacher_spec.h"
#include "ltt/run/trial.h"
#include "progress.h"
#include "seed_option.h"
#include "teach_cohort.h"
#include "teaching_flags.h"

namespace ltt::cli {
namespace {

// The domain of a teaching command: --domain when given (it must agree with the acting
// policy's), else the acting policy's, else Pac-Man.
std::shared_ptr<const Domain> TeachingDomain(const std::string& flag, const Policy* acting,
                                             const std::string& acting_path) {
  const std::string name = !flag.empty() ? flag : acting ? acting->domain : "pacman";
  std::shared_ptr<const Domain> domain = MakeDomain(name);
  if (acting && acting->domain != domain->name())
    throw Error("--acting-policy " + acting_path + ": a policy for " + acting->domain +
                ", not for --domain " + domain->name());
  return domain;
}

// Without --student: the domain's default student (on Pac-Man the paper's low-asymptote one).
std::string DefaultStudent(const Domain& domain, const std::string& given) {
  if (!given.empty()) return given;
  return domain.default_student();
}

// The flags read straight into the trial (its teacher, budget, protocol, update_acting), and
// the texts that need the domain or a file first.
struct TeachOptions {
  TrialSpec trial;
  std::string domain;
  std::string student, acting_policy, intention = IntentionName(Intention::kUnknown);
  std::string curve;
  int students = 1;  // more than one: a cohort taught side by side
  std::string budget_sharing = "each";
  std::uint64_t seed = 1;
  bool json = false;
};

void RunTeach(TeachOptions o) {
  TrialSpec& c = o.trial;
  const std::string& teacher = c.teacher;
  const TeacherSpec spec = ParseTeacherSpec(teacher);  // fail early on a bad name
  Policy acting;
  if (spec.name != "none") {
    if (o.acting_policy.empty())
      throw Error("--teacher " + teacher + " needs --acting-policy FILE");
    acting = ReadPolicy(o.acting_policy, {}, FileDomains());
    c.acting = &acting;
  }
  c.domain = TeachingDomain(o.domain, c.acting, o.acting_policy);
  o.student = DefaultStudent(*c.domain, o.student);
  c.student = StudentSpec::Parse(o.student, *c.domain);
  c.intention = ParseIntention(o.intention);
  if (o.students > 1) {
    if (!o.curve.empty())
      throw Error("--curve writes one student's curve: with --students " +
                  std::to_string(o.students) + " use --json for every student's scores");
    RunTeachCohort(c, o.students, o.seed,
                   {o.student, teacher, o.intention, o.budget_sharing, o.json});
    return;
  }
  if (!o.curve.empty()) {
    CheckWritable(o.curve, "curve file");
    std::vector<NamedFile> inputs;
    if (!o.acting_policy.empty()) inputs.push_back({o.acting_policy, "acting policy"});
    if (const std::string file = spec.Get("policy", ""); !file.empty())
      inputs.push_back({file, "teacher file"});
    CheckNotSameFile(o.curve, "curve file", inputs);
  }
  Progress progress("teach", c.protocol.episodes);
  const auto start = std::chrono::steady_clock::now();
  const TeachingTrialResult r = RunTrial(c, o.seed, [&](int done) { progress.Update(done); });
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (r.diverged)
    throw Error(fmt::format("training diverged (NaN or infinite weight) in episode {} (seed {})",
                            r.diverged_episode, o.seed));
  if (!o.curve.empty()) WriteTextFileAtomically(o.curve, CurveCsv(r.curve), "curve file");
  if (o.json) {
    nlohmann::json j = {{"student", o.student},
                        {"teacher", teacher},
                        {"intention", o.intention},
                        {"budget", c.budget},
                        {"episodes", c.protocol.episodes},
                        {"seed", o.seed},
                        {"average_score", r.average_score},
                        {"mean_training_score", r.mean_training_score},
                        {"advice_used", r.advice_used},
                        {"seconds", seconds}};
    j["budget_finish_episode"] = r.budget_finish_episode ? nlohmann::json(*r.budget_finish_episode)
                                                         : nlohmann::json(nullptr);
    std::cout << j.dump(2) << "\n";
    return;
  }
  fmt::print("student {} taught by {} (intention {}), budget {}, {} episodes, seed {}\n", o.student,
             teacher, o.intention, c.budget, c.protocol.episodes, o.seed);
  fmt::print("average score   {:.2f}  (mean of the evaluation points after training blocks)\n",
             r.average_score);
  fmt::print("training score  {:.2f}  (mean over training episodes)\n", r.mean_training_score);
  fmt::print("advice used     {} of {}", r.advice_used, c.budget);
  if (r.budget_finish_episode)
    fmt::print(", budget spent in episode {}\n", *r.budget_finish_episode);
  else
    fmt::print(", budget lasted\n");
  fmt::print("time            {:.1f} s\n", seconds);
}

// The flags read straight into the training (its kind, schedule, budget, epsilon) and the
// selection; the texts that need the domain or a file first; the teaching-state flags, which
// override the kind's defaults only when given.
struct TrainTeacherOptions {
  TeacherTrainingSpec training;
  TeacherSelection selection;  // 5 candidates, 3 validation students each
  std::string domain;
  std::string student, acting_policy, intention = IntentionName(Intention::kUnknown), out;
  // learner parameters and teaching-state options: each the teacher kind's default
  // (DefaultTeachingConfig) unless its flag is given
  LearnedTeacherConfig options;
  std::string value_form = "afterstate";
  std::string gap_feature = "auto";
  std::string intention_feature = "indicator";
  bool shared_value = false;
  const CLI::App* command = nullptr;
  std::uint64_t seed = 1;
  bool json = false;
};

void RunTrainTeacher(TrainTeacherOptions o) {
  TeacherTrainingSpec& c = o.training;
  const Policy acting = ReadPolicy(o.acting_policy, {}, FileDomains());
  c.acting = &acting;
  c.domain = TeachingDomain(o.domain, c.acting, o.acting_policy);
  o.student = DefaultStudent(*c.domain, o.student);
  c.student = StudentSpec::Parse(o.student, *c.domain);
  c.intention = ParseIntention(o.intention);
  c.options = FindTeacherEntry(c.kind, "teacher").training_defaults();
  ApplyGivenTeachingFlags(*o.command, o.options, o.value_form, c.options);
  const auto given = [&](const char* flag) { return o.command->count(flag) > 0; };
  if (given("--no-acting-state")) c.options.acting_state = o.options.acting_state;
  if (given("--no-budget-feature")) c.options.budget_feature = o.options.budget_feature;
  if (given("--intention-feature")) c.options.intention_one_hot = o.intention_feature == "one-hot";
  if (o.shared_value) c.options.value_form = TeachingValueForm::kShared;
  if (given("--tilings")) c.options.tilings = o.options.tilings;
  if (given("--episode-bins")) c.options.episode_bins = o.options.episode_bins;
  if (given("--advice-bins")) c.options.advice_bins = o.options.advice_bins;
  if (given("--keep-best")) c.options.keep_best = o.options.keep_best;
  // the tiled form explores at a constant rate (its own default unless --epsilon is given);
  // the others from --epsilon down to 0
  if (c.options.tiled() && given("--epsilon")) c.options.params.epsilon = c.epsilon_start;
  if (!c.options.tiled()) c.options.params.epsilon = 0.0;
  if (given("--gap-feature"))
    c.options.gap_scale = o.gap_feature == "auto" ? kAutoGapScale : std::stod(o.gap_feature);
  CheckWritable(o.out, "teacher file");
  CheckNotSameFile(o.out, "teacher file", {{o.acting_policy, "acting policy"}});
  Progress progress("train-teacher", c.sessions * o.selection.candidates);
  const auto start = std::chrono::steady_clock::now();
  TeacherFile file =
      TrainSelectedTeacher(c, o.selection, o.seed, [&](int done) { progress.Update(done); });
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const LearnedTeacherConfig& used = file.config;
  file.command = fmt::format(
      "ltt train-teacher{} --teacher {} --intention {} --student {} --acting-policy {} "
      "--sessions {} --budget {} --horizon {} --span {} --seed {} --value-form {} "
      "--budget-tiles {} --gap-feature {} --teacher-alpha {} --teacher-gamma {} "
      "--teacher-lambda {} --teachers {} --validation-trials {} --validation-episodes {}{}{}",
      o.domain.empty() ? "" : " --domain " + o.domain, c.kind, o.intention, o.student,
      o.acting_policy, c.sessions, c.budget, c.horizon, c.zimmer_span, o.seed,
      TeachingValueFormName(used.value_form), used.budget_tiles, ExactNumber(used.gap_scale),
      ExactNumber(used.params.alpha), ExactNumber(used.params.gamma),
      ExactNumber(used.params.lambda), o.selection.candidates, o.selection.validation_trials,
      o.selection.protocol.episodes, used.acting_state ? "" : " --no-acting-state",
      used.budget_feature ? "" : " --no-budget-feature");
  WriteTeacherFile(o.out, file);
  if (o.json) {
    std::cout << nlohmann::json({{"teacher", c.kind},
                                 {"sessions", c.sessions},
                                 {"mean_session_episodes", file.mean_session_episodes},
                                 {"mean_budget_finish", file.mean_budget_finish},
                                 {"validation_scores", file.validation_scores},
                                 {"chosen", file.chosen},
                                 {"seconds", seconds},
                                 {"out", o.out}})
                     .dump(2)
              << "\n";
    return;
  }
  fmt::print("trained {} (intention {}) for {} sessions with {} students in {:.1f} s\n", c.kind,
             o.intention, c.sessions, o.student, seconds);
  fmt::print("session time    {:.1f} student episodes per session\n", file.mean_session_episodes);
  fmt::print("budget finish   episode {:.1f} on average (training sessions)\n",
             file.mean_budget_finish);
  if (!file.validation_scores.empty()) {
    std::string scores;
    for (const double v : file.validation_scores) scores += fmt::format(" {:.1f}", v);
    fmt::print(
        "validation      {} candidates:{} (mean training score of {} students each); "
        "kept candidate {}\n",
        file.validation_scores.size(), scores, o.selection.validation_trials, file.chosen);
  }
  fmt::print("teacher written to {}\n", o.out);
}

}  // namespace

void AddTeach(CLI::App& app) {
  auto o = std::make_shared<TeachOptions>();
  CLI::App* cmd =
      app.add_subcommand("teach", "Train one student with advice (the paper's protocol)");
  AddDomainOption(cmd, o->domain)
      ->description("Domain NAME[:key=value,...] (default: the acting policy's, else pacman)");
  cmd->add_option("--student", o->student,
                  "ALGORITHM:FEATURES[:k=v,...] (default: sarsa:depth on Pac-Man, else sarsa on "
                  "the domain's default view)");
  cmd->add_option(
         "--teacher", o->trial.teacher,
         "NAME[:key=value,...]: " + NameList(TeacherNames()) + " (ltt list shows their parameters)")
      ->capture_default_str();
  cmd->add_option("--acting-policy", o->acting_policy, "The teacher's acting policy (policy file)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--budget", o->trial.budget, "Pieces of advice")
      ->check(CLI::Range(0, 100000000))
      ->capture_default_str();
  cmd->add_option("--episodes", o->trial.protocol.episodes, "Training episodes")
      ->check(CLI::Range(1, 100000000))
      ->capture_default_str();
  cmd->add_option("--eval-every", o->trial.protocol.eval_every,
                  "Evaluate every k training episodes (0: never)")
      ->check(CLI::Range(0, 100000000))
      ->capture_default_str();
  cmd->add_option("--eval-games", o->trial.protocol.eval_games, "Greedy games per evaluation")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "Root seed")->check(SeedNumber())->capture_default_str();
  cmd->add_option("--intention", o->intention, "Does the student announce its intended move?")
      ->check(CLI::IsMember({"known", "unknown"}))
      ->capture_default_str();
  cmd->add_flag("--update-acting", o->trial.update_acting,
                "Q-learning updates of the acting policy while teaching (default: frozen)");
  cmd->add_option("--students", o->students,
                  "Students taught side by side by the same teaching policy (a cohort)")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  cmd->add_option("--budget-sharing", o->budget_sharing,
                  "With --students N: a budget per student (each) or one for the cohort (shared)")
      ->check(CLI::IsMember({"each", "shared"}))
      ->capture_default_str();
  cmd->add_option("--curve", o->curve, "Write the learning curve (CSV) here");
  cmd->add_flag("--json", o->json, "Print one JSON object");
  cmd->callback([o] { RunTeach(*o); });
}

// --gap-feature: "auto" or a plain decimal number in 0..1e9
static CLI::Validator GapFeatureValue() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        if (text == "auto") return "";
        double v = 0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, v);
        if (text.empty() || ec != std::errc() || ptr != end || !(v >= 0 && v <= 1e9))
          return "expected auto or a number in 0..1e9, got '" + text + "'";
        return "";
      },
      "auto|SCALE");
}

void AddTrainTeacher(CLI::App& app) {
  auto o = std::make_shared<TrainTeacherOptions>();
  o->options = DefaultTeachingConfig(TeacherKind::kQTeachOff);
  o->options.gap_scale = 0;  // shown as --gap-feature's own default, "auto"
  CLI::App* cmd = app.add_subcommand("train-teacher",
                                     "Train a learned teacher (Q-Teaching or Zimmer) and save it");
  o->command = cmd;
  std::vector<std::string> learned;
  for (const TeacherEntry& t : TeacherEntries())
    if (t.learned) learned.push_back(t.name);
  AddDomainOption(cmd, o->domain)
      ->description("Domain NAME[:key=value,...] (default: the acting policy's)");
  cmd->add_option("--teacher", o->training.kind, NameList(learned))
      ->check(CLI::IsMember(learned))
      ->capture_default_str();
  cmd->add_option("--student", o->student,
                  "ALGORITHM:FEATURES of the students taught (default: sarsa:depth on Pac-Man)");
  cmd->add_option("--acting-policy", o->acting_policy, "The acting policy (policy file)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--intention", o->intention, "known or unknown")
      ->check(CLI::IsMember({"known", "unknown"}))
      ->capture_default_str();
  cmd->add_option("--sessions", o->training.sessions, "Teaching sessions (one fresh student each)")
      ->check(CLI::Range(1, 10000000))
      ->capture_default_str();
  cmd->add_option("--budget", o->training.budget, "Advice budget per session")
      ->check(CLI::Range(1, 100000000))
      ->capture_default_str();
  cmd->add_option("--horizon", o->training.horizon,
                  "Q-Teaching: a session ends at this student episode")
      ->check(CLI::Range(1, 100000000))
      ->capture_default_str();
  cmd->add_option("--span", o->training.zimmer_span, "Zimmer: student episodes per session")
      ->check(CLI::Range(1, 100000000))
      ->capture_default_str();
  cmd->add_option("--teachers", o->selection.candidates,
                  "Teachers trained, each from its own seed; the best by validation is kept "
                  "and every candidate's validation score is written to the file")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--validation-trials", o->selection.validation_trials,
                  "Students each candidate teacher teaches for validation (seeds no evaluation "
                  "uses; score: their mean training-episode score)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--validation-episodes", o->selection.protocol.episodes,
                  "Training episodes of each validation student")
      ->check(CLI::Range(1, 100000000))
      ->capture_default_str();
  cmd->add_option("--epsilon", o->training.epsilon_start,
                  "Teaching exploration: Q-Teaching's at the first session, decaying linearly to "
                  "0; the tiled form's constant rate (its default 0.0001)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--teacher-alpha", o->options.params.alpha,
                  "Teacher's learning rate (default: Q-Teaching 0.01, Zimmer 0.02, shared by its "
                  "tilings)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--teacher-gamma", o->options.params.gamma,
                  "Teacher's discount per student decision (default: Q-Teaching 0.9999, "
                  "Zimmer 0.999)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--teacher-lambda", o->options.params.lambda,
                  "Teacher's trace decay (default: Q-Teaching 0.9, Zimmer 0.999)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--gap-feature", o->gap_feature,
                  "Add the acting policy's importance gap / SCALE to the teaching state: "
                  "auto (SCALE = the mean gap over an unadvised student's first episodes), "
                  "a number, or 0 (no gap feature) (default: Q-Teaching auto, Zimmer 0)")
      ->check(GapFeatureValue());
  cmd->add_flag("!--no-acting-state", o->options.acting_state,
                "Leave the acting policy's features out of the teaching state");
  cmd->add_flag("!--no-budget-feature", o->options.budget_feature,
                "Leave the budget left (f2) out of the teaching state");
  cmd->add_option("--budget-tiles", o->options.budget_tiles,
                  "Tiles over b / B: the afterstate value's, or f2 as K + 1 hat functions "
                  "(0: one linear f2, the paper's) (default: Q-Teaching 16, Zimmer 0)")
      ->check(CLI::Range(0, kMaxBudgetTiles));
  cmd->add_option("--value-form", o->value_form,
                  "Q_T's form: afterstate (Q_T = r_T + gamma W(b', x), W tiled over the "
                  "budget; Q-Teaching only), separate (a linear block per teaching action, "
                  "the paper's reading) or shared (Q_T(advise) = V + A, Q_T(no-advise) = V) "
                  "or tiled (Zimmer's own: its tile-coded state and Sarsa(lambda); Zimmer only) "
                  "(default: Q-Teaching afterstate, Zimmer tiled)")
      ->check(CLI::IsMember({"afterstate", "separate", "shared", "tiled"}));
  cmd->add_option("--tilings", o->options.tilings, "The tiled form's tilings (default 8)")
      ->check(CLI::Range(1, 64));
  cmd->add_option("--episode-bins", o->options.episode_bins,
                  "The tiled form's bins over the session's episodes (default 30)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--advice-bins", o->options.advice_bins,
                  "The tiled form's bins over the advice given in an episode (default 16)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--keep-best", o->options.keep_best,
                  "After each learning session run a greedy one and keep the teacher whose "
                  "greedy session earned the most (true/false; default: Zimmer true, "
                  "Q-Teaching false)");
  cmd->add_flag("--shared-value", o->shared_value, "The same as --value-form shared");
  cmd->add_option("--intention-feature", o->intention_feature,
                  "f4 with the intention known: indicator (the announced move is not the "
                  "acting policy's) or one-hot (the announced move, one-hot)")
      ->check(CLI::IsMember({"indicator", "one-hot"}))
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "Root seed")->check(SeedNumber())->capture_default_str();
  cmd->add_option("--out", o->out, "Teacher file to write")->required();
  cmd->add_flag("--json", o->json, "Print one JSON object");
  cmd->callback([o] { RunTrainTeacher(*o); });
}

}  // namespace ltt::cli
