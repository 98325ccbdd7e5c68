#include "ltt/learn/policy_file.h"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <sstream>
#include <string_view>

#include "ltt/core/error.h"
#include "ltt/core/line_file.h"
#include "ltt/core/named_entries.h"
#include "ltt/core/text_file.h"

namespace ltt {
namespace {

constexpr long kMaxSparseWeights = 10'000'000;

// Domain and view names: lower-case letters, digits and '-', as the registry spells them.
bool IsName(const std::string& s) {
  if (s.empty() || s.size() > 64) return false;
  for (char ch : s)
    if (!((ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '-' || ch == '_'))
      return false;
  return true;
}

std::vector<std::string> ViewNames(const Domain& domain) {
  std::vector<std::string> names;
  for (const ViewInfo& v : domain.views()) names.push_back(v.name);
  return names;
}

void CheckFeatures(const std::string& source, int line, const Policy& p,
                   const std::optional<std::string>& expected) {
  if (expected && p.features != *expected)
    FailAt(source, line,
           "policy is for feature set '" + p.features + "', expected '" + *expected + "'");
}

// ---- the reference's plain format: the bias, then one weight per line ----------------------

Policy ParsePlain(const LineFileReader& file, const std::optional<std::string>& expected,
                  const FileDomainLookup& domains) {
  const std::string& source = file.source();
  Policy p;  // its domain is Pac-Man's: the format's rule for files that name none
  p.plain_format = true;
  std::vector<double> values;
  int last_line = 0;
  const std::vector<std::string>& lines = file.lines();
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string t = Trim(lines[i]);
    if (t.empty()) continue;
    last_line = static_cast<int>(i) + 1;
    char* end = nullptr;
    if (values.empty() && (std::strtod(t.c_str(), &end), end == t.c_str()))  // not even a number
      FailAt(source, last_line,
             "not a policy file (expected 'ltt-policy 1', or the plain format: the bias, then "
             "one weight per line)");
    values.push_back(ParseWeight(source, last_line, "weight", t));
  }
  if (values.empty()) FailAt(source, 1, "empty policy file");
  p.bias = values.front();
  p.weights.assign(values.begin() + 1, values.end());
  const std::shared_ptr<const Domain> domain = domains ? domains(p.domain) : nullptr;
  if (!domain)
    FailAt(source, last_line,
           "a plain policy file names no view, and the " + p.domain +
               " domain that would name it from the weight count is not known here");
  p.features = domain->PlainFileView(p.weights.size());
  if (p.features.empty()) {
    // the sizes the domain reads plain files of, smallest first
    std::vector<const ViewInfo*> plain;
    for (const ViewInfo& v : domain->views())
      if (domain->PlainFileView(static_cast<std::size_t>(v.features)) == v.name)
        plain.push_back(&v);
    std::sort(plain.begin(), plain.end(),
              [](const ViewInfo* a, const ViewInfo* b) { return a->features < b->features; });
    std::vector<std::string> sizes;
    for (const ViewInfo* v : plain)
      sizes.push_back(std::to_string(v->features) + " (" + v->name + ")");
    if (sizes.empty())
      FailAt(source, last_line, "a plain policy file, and " + p.domain + " reads none");
    FailAt(
        source, last_line,
        std::to_string(p.weights.size()) + " weights after the bias: expected " + NameList(sizes));
  }
  CheckFeatures(source, last_line, p, expected);
  return p;
}

// ---- the project's format: a table of keys over core/line_file.h ---------------------------

struct Reading {
  Policy p;
  std::shared_ptr<const Domain> domain;  // when the lookup finds the file's domain
  const FileDomainLookup* domains = nullptr;
  bool have_features = false, have_bias = false, have_eval_mean = false, have_weights = false;
};

struct PolicyKey {
  std::string_view name;
  void (*read)(const LineField& f, Reading& r);
};

void ReadDomain(const LineField& f, Reading& r) {
  if (!IsName(f.value())) f.Fail("domain '" + Shorten(f.value()) + "': expected a domain name");
  if (r.have_features) f.Fail("the domain line comes before the features line");
  r.p.domain = f.value();
}

void ReadFeatures(const LineField& f, Reading& r) {
  // the domain is known from here on: its line, if there is one, came first
  if (*r.domains) r.domain = (*r.domains)(r.p.domain);
  if (r.domain && !r.domain->FindView(f.value()))
    f.Fail("features '" + Shorten(f.value()) + "': expected " + NameList(ViewNames(*r.domain)));
  if (!IsName(f.value()))
    f.Fail("features '" + Shorten(f.value()) + "': expected a feature view name");
  r.p.features = f.value();
  r.have_features = true;
}

void ReadWeights(const LineField& f, Reading& r) {
  long most = kMaxSparseWeights;  // a tile coding or a table may have millions
  if (r.domain) {
    most = 0;
    for (const ViewInfo& v : r.domain->views()) most = std::max<long>(most, v.features);
  }
  r.p.weights =
      f.Weights(f.Whole(0, static_cast<double>(most), "a count in 0.." + std::to_string(most)));
  r.have_weights = true;
}

constexpr std::array<PolicyKey, 17> kPolicyKeys{{
    {"domain", ReadDomain},
    {"features", ReadFeatures},
    {"algorithm",
     [](const LineField& f, Reading& r) {
       // sarsa, q, r, unknown (a plain reference file), or a learner registered since
       if (!IsName(f.value()))
         f.Fail("algorithm '" + Shorten(f.value()) + "': expected sarsa, q, r or unknown");
       r.p.algorithm = f.value();
     }},
    {"alpha", [](const LineField& f, Reading& r) { r.p.params.alpha = f.Number(); }},
    {"epsilon", [](const LineField& f, Reading& r) { r.p.params.epsilon = f.Number(); }},
    {"gamma", [](const LineField& f, Reading& r) { r.p.params.gamma = f.Number(); }},
    {"lambda", [](const LineField& f, Reading& r) { r.p.params.lambda = f.Number(); }},
    {"beta", [](const LineField& f, Reading& r) { r.p.params.beta = f.Number(); }},
    {"rho", [](const LineField& f, Reading& r) { r.p.rho = f.Weight(); }},
    {"episodes", [](const LineField& f,
                    Reading& r) { r.p.episodes = f.Whole(0, 1e15, "a whole number in 0..10^15"); }},
    {"seed", [](const LineField& f, Reading& r) { r.p.seed = f.Seed(); }},
    {"command", [](const LineField& f, Reading& r) { r.p.command = f.value(); }},
    {"eval_games",
     [](const LineField& f, Reading& r) {
       r.p.eval_games = f.Whole(1, 1e15, "a whole number in 1..10^15");
     }},
    {"eval_mean",
     [](const LineField& f, Reading& r) {
       r.p.eval_mean = f.Number();
       r.have_eval_mean = true;
     }},
    {"bias",
     [](const LineField& f, Reading& r) {
       r.p.bias = f.Weight();
       r.have_bias = true;
     }},
    {"weights", ReadWeights},
    {"end", nullptr},  // the reader's own: named here for the list of keys
}};

std::string KeyList() {
  std::vector<std::string> names;
  for (const PolicyKey& k : kPolicyKeys) names.emplace_back(k.name);
  return NameList(names);
}

}  // namespace

void Policy::ApplyTo(Learner& learner) const {
  if (static_cast<int>(weights.size()) != learner.q().size())
    throw Error("policy has " + std::to_string(weights.size()) + " weights, the learner " +
                std::to_string(learner.q().size()));
  learner.q().SetWeights(bias, weights);
  learner.set_rho(rho);
}

Policy Policy::FromLearner(const Learner& learner, const std::string& features) {
  Policy p;
  p.features = features;
  p.algorithm = std::string(learner.algorithm());
  p.params = learner.params();
  p.rho = learner.rho();
  p.bias = learner.q().bias();
  const auto weights = learner.q().weights();
  p.weights.assign(weights.begin(), weights.end());
  return p;
}

Policy ParsePolicy(const std::string& text, const std::string& source,
                   const std::optional<std::string>& expected, const FileDomainLookup& domains) {
  LineFileReader file(text, source);
  const int header_line = file.first_nonblank_line();
  if (header_line == 0) FailAt(source, 1, "empty policy file");
  const std::string header = file.TrimmedLine(header_line);
  if (header.rfind("ltt-policy", 0) != 0) return ParsePlain(file, expected, domains);
  {
    std::istringstream h(header);
    std::string magic, version;
    h >> magic >> version;
    if (magic != "ltt-policy" || version != "1")
      FailAt(source, header_line,
             "'" + header + "': expected 'ltt-policy 1' (a newer ltt wrote this file?)");
  }
  Reading r;
  r.domains = &domains;
  const bool ended = file.ReadKeys(header_line, [&](const LineField& f) {
    const auto key = std::find_if(kPolicyKeys.begin(), kPolicyKeys.end(),
                                  [&](const PolicyKey& k) { return k.name == f.key(); });
    if (key == kPolicyKeys.end() || !key->read)
      f.Fail("unknown key '" + f.key() + "' (expected " + KeyList() + ")");
    key->read(f, r);
  });
  const int last = file.last_line();
  Policy& p = r.p;
  if (!r.have_features) FailAt(source, last, "no 'features' line");
  if (!r.have_bias) FailAt(source, last, "no 'bias' line");
  if (!r.have_weights) FailAt(source, last, "no 'weights' line");
  if (!ended) FailAt(source, last, "no 'end' line (truncated file?)");
  if ((p.eval_games > 0) != r.have_eval_mean)
    FailAt(source, last, "eval_games and eval_mean come together: one of them is missing");
  // a domain not found here has its sizes checked when the policy is used on it
  const ViewInfo* view = r.domain ? r.domain->FindView(p.features) : nullptr;
  const int needed = view ? view->features : static_cast<int>(p.weights.size());
  if (static_cast<int>(p.weights.size()) != needed)
    FailAt(source, last,
           std::to_string(p.weights.size()) + " weights for feature set '" + p.features +
               "', expected " + std::to_string(needed));
  try {
    p.params.Validate();
  } catch (const Error& e) {
    FailAt(source, last, e.what());
  }
  CheckFeatures(source, header_line, p, expected);
  return p;
}

Policy ReadPolicy(const std::string& path, const std::optional<std::string>& expected,
                  const FileDomainLookup& domains) {
  return ParsePolicy(ReadTextFile(path, "policy file"), path, expected, domains);
}

std::string FormatPolicy(const Policy& p) {
  LineFileWriter out("ltt-policy", 1);
  if (p.domain != kDomainOfUnnamedFiles) out.Text("domain", p.domain);
  out.Text("features", p.features)
      .Text("algorithm", p.algorithm)
      .Number("alpha", p.params.alpha)
      .Number("epsilon", p.params.epsilon)
      .Number("gamma", p.params.gamma)
      .Number("lambda", p.params.lambda)
      .Number("beta", p.params.beta)
      .Number("rho", p.rho)
      .Whole("episodes", p.episodes)
      .Seed("seed", p.seed);
  if (!p.command.empty()) out.Text("command", p.command);
  if (p.eval_games > 0) out.Whole("eval_games", p.eval_games).Number("eval_mean", p.eval_mean);
  return out.Number("bias", p.bias).Weights(p.weights).End();
}

void WritePolicy(const std::string& path, const Policy& policy) {
  WriteTextFileAtomically(path, FormatPolicy(policy), "policy file");
}

}  // namespace ltt
