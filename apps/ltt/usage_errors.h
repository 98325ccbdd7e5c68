// The exit codes of ltt, and usage errors (an unknown command or option, a bad or missing flag
// value) told in one line, with the nearest known name when the typed one looks like a typo,
// and a second line saying where the help is.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

namespace ltt::cli {

// The one set of exit codes, documented in the README.
inline constexpr int kExitOk = 0;
inline constexpr int kExitUsage = 1;       // the command line itself is wrong
inline constexpr int kExitBadInput = 2;    // a file, value or store given is bad, or a write failed
inline constexpr int kExitInternal = 3;    // a bug in ltt
inline constexpr int kExitDifference = 4;  // `replay` found a trajectory that differs

// The message when argv's first argument is not a command (nor an option of the root), e.g.
// "Unknown command 'simulte'. Did you mean 'simulate'?"; empty when it names a command.
std::optional<std::string> UnknownCommandMessage(CLI::App& app, int argc, char** argv);

// Prints a usage error (two lines on stderr) and returns kExitUsage; --help and --version
// print their text and return kExitOk.
int ReportParseError(CLI::App& app, const CLI::ParseError& e);

// The last safeguard of the one-line error: a run of more than 40 digits (a pasted 300-digit
// number, wherever a message quotes it, CLI11's included) keeps its first 40 and "…", and a
// line end inside the message is shown as \n.
std::string Readable(const std::string& message);

// Makes every numeric option of `app` and its subcommands take only the one number grammar
// (ltt/core/number.h; whole numbers: decimal digits with an optional sign), as files and specs
// do: CLI11 alone would read "0x10", "1e2" for a count, or "nan" for a double. Call it after
// every option is added.
void RequireStrictNumbers(CLI::App& app);

// Prints `message` and the help line of the root command on stderr; returns kExitUsage.
int ReportUsage(const std::string& message);

}  // namespace ltt::cli
