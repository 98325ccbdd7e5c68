#include "ltt/core/param_schema.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <sstream>

#include "ltt/core/error.h"
#include "ltt/core/nearest_name.h"
#include "ltt/core/number.h"

namespace ltt {
namespace {

std::string Range(const ParamSpec& s) {
  std::ostringstream out;
  out << s.lo << ".." << s.hi;
  return out.str();
}

std::string Choices(const ParamSpec& s) {
  std::string out;
  for (std::size_t i = 0; i < s.choices.size(); ++i)
    out += (i == 0 ? "" : i + 1 == s.choices.size() ? " or " : ", ") + s.choices[i];
  return out;
}

double ParseNumber(const std::string& text, bool* ok) {
  const std::optional<double> v = ParseStrictNumber(text);
  *ok = v.has_value();
  return v.value_or(0.0);
}

}  // namespace

ParamSpec ParamSpec::Number(std::string key, double fallback, double lo, double hi,
                            std::string meaning) {
  ParamSpec s;
  s.key = std::move(key);
  s.kind = Kind::kNumber;
  s.fallback = fallback;
  s.lo = lo;
  s.hi = hi;
  s.meaning = std::move(meaning);
  return s;
}

ParamSpec ParamSpec::Whole(std::string key, double fallback, double lo, double hi,
                           std::string meaning) {
  ParamSpec s = Number(std::move(key), fallback, lo, hi, std::move(meaning));
  s.kind = Kind::kWhole;
  return s;
}

ParamSpec ParamSpec::Text(std::string key, std::string fallback, std::vector<std::string> choices,
                          std::string meaning) {
  ParamSpec s;
  s.key = std::move(key);
  s.kind = Kind::kText;
  s.text_fallback = std::move(fallback);
  s.choices = std::move(choices);
  s.meaning = std::move(meaning);
  return s;
}

void CheckParam(const std::string& owner, const ParamSpec& s, const std::string& value) {
  const std::string head = owner + ": " + s.key + "=" + Shorten(value) + ": expected ";
  if (s.kind == ParamSpec::Kind::kText) {
    if (value.empty()) throw Error(head + "a value");
    if (!s.choices.empty()) {
      for (const auto& c : s.choices)
        if (c == value) return;
      throw Error(head + Choices(s));
    }
    return;
  }
  bool ok = false;
  const double v = ParseNumber(value, &ok);
  const bool whole = s.kind == ParamSpec::Kind::kWhole;
  if (!ok || v < s.lo || v > s.hi || (whole && v != std::floor(v)))
    throw Error(head + (whole ? "a whole number in " : "a number in ") + Range(s) +
                (ok ? "" : ", written as " + StrictNumberExpected()));
}

const ParamSpec& ParamValues::Find(const std::string& key) const {
  if (schema_)
    for (const auto& s : *schema_)
      if (s.key == key) return s;
  throw Error("internal: parameter '" + key + "' is not in the schema");
}

double ParamValues::Number(const std::string& key) const {
  const ParamSpec& s = Find(key);
  const auto it = given_.find(key);
  if (it == given_.end()) return s.fallback;
  bool ok = false;
  return ParseNumber(it->second, &ok);  // checked when parsed
}

int ParamValues::Whole(const std::string& key) const { return static_cast<int>(Number(key)); }

std::string ParamValues::Text(const std::string& key) const {
  const ParamSpec& s = Find(key);
  const auto it = given_.find(key);
  return it == given_.end() ? s.text_fallback : it->second;
}

ParamValues ParseParams(const std::string& owner, const std::string& text,
                        const ParamSchema& schema) {
  std::map<std::string, std::string> given;
  if (!text.empty()) {
    // every part between commas, the empty ones too: "t=1," has a stray comma
    std::vector<std::string> parts(1);
    for (const char c : text) {
      if (c == ',')
        parts.emplace_back();
      else
        parts.back().push_back(c);
    }
    for (const std::string& kv : parts) {
      if (kv.empty())
        throw Error(owner +
                    ": an empty parameter (a stray ','): expected key=value[,key=value...]");
      const auto eq = kv.find('=');
      if (eq == std::string::npos || eq == 0)
        throw Error(owner + ": '" + Shorten(kv) + "': expected key=value");
      const std::string key = kv.substr(0, eq);
      const ParamSpec* spec = nullptr;
      std::vector<std::string> keys;
      for (const auto& s : schema) {
        keys.push_back(s.key);
        if (s.key == key) spec = &s;
      }
      if (!spec) {
        const auto near = NearestName(key, keys);
        throw Error(owner + ": unknown parameter '" + Shorten(key) + "' (expected " +
                    ParamKeys(schema) + ")" + (near ? "; did you mean '" + *near + "'?" : ""));
      }
      if (given.count(key)) throw Error(owner + ": parameter '" + key + "' given twice");
      const std::string value = kv.substr(eq + 1);
      CheckParam(owner, *spec, value);
      given[key] = value;
    }
  }
  return ParamValues(&schema, std::move(given));
}

std::pair<std::string, std::string> SplitNameAndParams(const std::string& owner,
                                                       const std::string& text) {
  const auto colon = text.find(':');
  if (colon == std::string::npos) return {text, ""};
  if (colon + 1 == text.size())
    throw Error(owner +
                ": nothing after ':': expected NAME:key=value[,key=value...], or NAME "
                "alone for the defaults");
  return {text.substr(0, colon), text.substr(colon + 1)};
}

std::string DescribeParams(const ParamSchema& schema, const std::string& indent) {
  std::ostringstream out;
  for (const auto& s : schema) {
    out << indent << s.key << "=";
    if (s.kind == ParamSpec::Kind::kText) {
      out << (s.text_fallback.empty() ? "VALUE" : s.text_fallback);
      if (!s.choices.empty()) out << " (" << Choices(s) << ")";
    } else {
      out << s.fallback << " (" << (s.kind == ParamSpec::Kind::kWhole ? "whole, " : "") << Range(s)
          << ")";
    }
    out << ": " << s.meaning << "\n";
  }
  return out.str();
}

std::string ParamKeys(const ParamSchema& schema) {
  std::string out;
  for (const auto& s : schema) out += (out.empty() ? "" : ", ") + s.key;
  return out.empty() ? "none" : out;
}

}  // namespace ltt
