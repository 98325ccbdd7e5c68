#include "ltt/analysis/summary_fields.h"

#include <cmath>
#include <limits>

#include "ltt/core/error.h"

namespace ltt::analysis_detail {
namespace {

[[noreturn]] void Broken(const TrialRecord& record, const char* key, const std::string& what,
                         const char* expected) {
  throw Error("record " + RecordName(record) + ": summary field '" + key + "' " + what +
              ", expected " + expected);
}

}  // namespace

std::string RecordName(const TrialRecord& record) {
  return record.arm + "/" + std::to_string(record.trial);
}

double RequireNumber(const TrialRecord& record, const char* key) {
  const std::optional<double> value = NumberOrNull(record, key);
  if (!value) Broken(record, key, "is null", "a finite number");
  return *value;
}

int RequireInt(const TrialRecord& record, const char* key) {
  const double value = RequireNumber(record, key);
  const auto it = record.summary.find(key);
  // the range check also keeps the cast below defined
  if (!it->is_number_integer() || value < std::numeric_limits<int>::min() ||
      value > std::numeric_limits<int>::max()) {
    Broken(record, key, "is " + it->dump(), "an integer");
  }
  return static_cast<int>(value);
}

std::optional<double> NumberOrNull(const TrialRecord& record, const char* key) {
  const auto it = record.summary.find(key);
  if (it == record.summary.end()) Broken(record, key, "is missing", "a number");
  if (it->is_null()) return std::nullopt;
  if (!it->is_number()) Broken(record, key, "is " + it->dump(), "a number");
  const double value = it->get<double>();
  if (!std::isfinite(value)) Broken(record, key, "is not finite", "a finite number");
  return value;
}

std::string StringOr(const TrialRecord& record, const char* key, const std::string& fallback) {
  const auto it = record.summary.find(key);
  if (it == record.summary.end()) return fallback;
  if (!it->is_string()) Broken(record, key, "is " + it->dump(), "a string");
  return it->get<std::string>();
}

}  // namespace ltt::analysis_detail
