// The parameters a registered component (a teacher, a domain) accepts: each key with its
// kind, default, range and meaning. One schema serves parsing "key=value,..." texts, the
// help texts and the docs, so a parameter is declared once, beside the code that uses it.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace ltt {

struct ParamSpec {
  enum class Kind { kNumber, kWhole, kText };
  std::string key;
  Kind kind = Kind::kNumber;
  double fallback = 0.0;  // numbers: the default, and the range lo..hi
  double lo = 0.0, hi = 0.0;
  std::string text_fallback;         // text: the default ("" means required when used)
  std::vector<std::string> choices;  // text: the allowed values (empty: any)
  std::string meaning;

  static ParamSpec Number(std::string key, double fallback, double lo, double hi,
                          std::string meaning);
  static ParamSpec Whole(std::string key, double fallback, double lo, double hi,
                         std::string meaning);
  static ParamSpec Text(std::string key, std::string fallback, std::vector<std::string> choices,
                        std::string meaning);
};

using ParamSchema = std::vector<ParamSpec>;

// Values given for a schema, every one already checked; the getters fall back to defaults.
class ParamValues {
 public:
  ParamValues() = default;
  ParamValues(const ParamSchema* schema, std::map<std::string, std::string> given)
      : schema_(schema), given_(std::move(given)) {}
  double Number(const std::string& key) const;
  int Whole(const std::string& key) const;
  std::string Text(const std::string& key) const;
  bool Given(const std::string& key) const { return given_.count(key) > 0; }
  const std::map<std::string, std::string>& given() const { return given_; }

 private:
  const ParamSpec& Find(const std::string& key) const;
  const ParamSchema* schema_ = nullptr;
  std::map<std::string, std::string> given_;
};

// Parses "key=value,key=value" (empty: all defaults) against `schema`. Errors read
// "OWNER: key=value: expected ..." naming the key and what it takes; keys are checked
// against the schema (with a did-you-mean hint), each given at most once; an empty part
// (a stray ',') is an error, and numbers follow the one grammar of number.h.
// ParseNameAndParams splits "NAME:key=value,..." first: a ':' with nothing after it is
// refused.
ParamValues ParseParams(const std::string& owner, const std::string& text,
                        const ParamSchema& schema);

// "NAME[:PARAMS]" -> {NAME, PARAMS}; throws "OWNER: nothing after ':' ..." for "NAME:".
std::pair<std::string, std::string> SplitNameAndParams(const std::string& owner,
                                                       const std::string& text);

// Checks one value against its spec; throws "OWNER: key=value: expected ...".
void CheckParam(const std::string& owner, const ParamSpec& spec, const std::string& value);

// "t=200 (0..1e+12): threshold on the gap; spacing=0 ..." for help texts, one line a key.
std::string DescribeParams(const ParamSchema& schema, const std::string& indent = "  ");
// The keys, comma-separated ("none" when there are none).
std::string ParamKeys(const ParamSchema& schema);

}  // namespace ltt
