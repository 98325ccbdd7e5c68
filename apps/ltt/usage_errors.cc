#include "usage_errors.h"

#include <iostream>
#include <string_view>
#include <vector>

#include "ltt/core/error.h"
#include "ltt/core/nearest_name.h"
#include "ltt/core/number.h"

namespace ltt::cli {
namespace {

std::vector<std::string> CommandNames(CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    names.push_back(sub->get_name());
  return names;
}

std::vector<std::string> OptionNames(const CLI::App& command) {
  std::vector<std::string> names;
  for (const CLI::Option* opt : command.get_options()) {
    for (const std::string& l : opt->get_lnames()) names.push_back("--" + l);
    for (const std::string& s : opt->get_snames()) names.push_back("-" + s);
  }
  return names;
}

std::string DidYouMean(std::string_view typed, const std::vector<std::string>& known) {
  const auto nearest = NearestName(typed, known);
  return nearest ? " Did you mean '" + *nearest + "'?" : "";
}

// The command CLI11 was inside when it failed (the deepest one parsed), or null at the root.
CLI::App* ParsedCommand(CLI::App& app) {
  CLI::App* command = nullptr;
  for (CLI::App* sub : app.get_subcommands()) command = sub;
  return command;
}

std::string HelpLine(const CLI::App* command) {
  return command ? "Run 'ltt " + command->get_name() + " --help' for more information."
                 : "Run 'ltt --help' for more information.";
}

// "Unknown option '--gams' for 'simulate'. Did you mean '--games'?" for the first extra that
// looks like an option, else "Unexpected argument 'x' for 'simulate'."
std::string ExtrasMessage(CLI::App& app, CLI::App* command) {
  std::vector<std::string> extras = command ? command->remaining() : std::vector<std::string>{};
  for (const std::string& e : app.remaining()) extras.push_back(e);
  const std::string where = command ? " for '" + command->get_name() + "'" : "";
  for (const std::string& extra : extras) {
    if (extra.size() < 2 || extra[0] != '-') continue;
    const std::string name = extra.substr(0, extra.find('='));
    return "Unknown option '" + name + "'" + where + "." +
           DidYouMean(name, OptionNames(command ? *command : app));
  }
  if (!extras.empty()) return "Unexpected argument '" + extras.front() + "'" + where + ".";
  return "Unexpected arguments" + where + ".";
}

}  // namespace

std::string Readable(const std::string& message) {
  std::string out;
  std::size_t digits = 0;
  for (const char c : message) {
    digits = c >= '0' && c <= '9' ? digits + 1 : 0;
    if (digits == 41) out += "…";
    if (digits > 40) continue;
    if (c == '\n')
      out += "\\n";
    else
      out += c;
  }
  return out;
}

std::optional<std::string> UnknownCommandMessage(CLI::App& app, int argc, char** argv) {
  if (argc < 2) return "No command given.";
  const std::string first = argv[1];
  if (first.starts_with("-")) return std::nullopt;  // --help, --version, or CLI11 says what
  const std::vector<std::string> names = CommandNames(app);
  for (const std::string& n : names)
    if (n == first) return std::nullopt;
  return "Unknown command '" + first + "'." + DidYouMean(first, names);
}

int ReportParseError(CLI::App& app, const CLI::ParseError& e) {
  if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) {
    app.exit(e);  // --help and --version print their text to stdout
    return kExitOk;
  }
  CLI::App* command = ParsedCommand(app);
  const bool extras = dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr;
  std::cerr << Readable(extras ? ExtrasMessage(app, command) : std::string(e.what())) << "\n"
            << HelpLine(command) << "\n";
  return kExitUsage;
}

int ReportUsage(const std::string& message) {
  std::cerr << Readable(message) << "\n" << HelpLine(nullptr) << "\n";
  return kExitUsage;
}

void RequireStrictNumbers(CLI::App& app) {
  for (CLI::Option* opt : app.get_options()) {
    const std::string type = opt->get_type_name();
    const bool whole = type.rfind("INT", 0) == 0, unsigned_whole = type.rfind("UINT", 0) == 0;
    const bool real = type.rfind("FLOAT", 0) == 0;
    if (!whole && !unsigned_whole && !real) continue;
    opt->check(CLI::Validator(
        [whole, unsigned_whole](std::string& text) -> std::string {
          if (whole || unsigned_whole) {
            if (IsStrictInteger(text, !unsigned_whole)) return "";
            return "'" + Shorten(text) + "': expected a whole number written in decimal digits" +
                   (unsigned_whole ? "" : " (with an optional sign)");
          }
          const std::string why = StrictNumberProblem(text);
          return why.empty() ? "" : "'" + Shorten(text) + "' " + why;
        },
        ""));
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    RequireStrictNumbers(*sub);
}

}  // namespace ltt::cli
