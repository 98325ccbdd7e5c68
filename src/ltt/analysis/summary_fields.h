// Reading the fields of a record's summary JSON with one clear error per broken field, so a
// store written by a runner that drifted from the contract is reported, not misread.
// Internal to ltt_run_stats; not a public interface.
#pragma once

#include <optional>
#include <string>

#include "ltt/store/records.h"

namespace ltt::analysis_detail {

// "arm/trial", how messages name a record.
std::string RecordName(const TrialRecord& record);

// A finite number under `key`; throws when it is missing, null, not a number or not finite.
double RequireNumber(const TrialRecord& record, const char* key);
// An integer under `key` (an index); throws like RequireNumber, and for a fraction.
int RequireInt(const TrialRecord& record, const char* key);
// The number under `key`, or nothing when it is null (a NaN the store could not keep);
// throws when the key is missing or holds something else.
std::optional<double> NumberOrNull(const TrialRecord& record, const char* key);
// The string under `key`, or `fallback` when the key is missing; throws for a non-string.
std::string StringOr(const TrialRecord& record, const char* key, const std::string& fallback);

}  // namespace ltt::analysis_detail
