// The one grammar of the numbers users write, in files (policies, teacher files), specs
// ("importance:t=200", "sarsa:custom:alpha=0.01") and flags: an optional sign, decimal digits,
// an optional fraction and an optional exponent, and nothing else: no spaces, no hex
// ("0x1p3"), no "inf" or "nan", and the value finite (1e309 overflows and is refused).
//
//   number   = [ "+" | "-" ] ( digits [ "." [ digits ] ] | "." digits ) [ exponent ]
//   exponent = ( "e" | "E" ) [ "+" | "-" ] digits
//
// The value is read with std::from_chars, the same double whatever the locale; a value
// too small to be represented (1e-400) is refused like one too large.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace ltt {

// The value of `text` when the whole of it is a number of the grammar above and finite.
std::optional<double> ParseStrictNumber(std::string_view text);

// What the grammar takes, for error messages: "a decimal number (such as 5, -0.25 or 1e-4)".
std::string StrictNumberExpected();

// Why `text` is refused, to follow the quoted text in an error ("'0x1p3' is not a number
// (expected ...)"): "is not a number (expected ...)", "is not finite" (inf, nan) or "is out
// of range ..."; empty when ParseStrictNumber takes it.
std::string StrictNumberProblem(std::string_view text);

// Whole numbers: an optional sign and decimal digits only (what a count or seed is).
bool IsStrictInteger(std::string_view text, bool allow_sign = true);

}  // namespace ltt
