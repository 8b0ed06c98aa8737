#pragma once
// Command lines of the shoal executables: a bad one prints the error, a usage
// line ("Usage: NAME [OPTIONS]...", NAME without its directory) and the
// required options, and the program exits with kExitUsage. Every program has
// --help and --version ("NAME VERSION").

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "shoal/cli/version.hpp"

namespace shoal::cli {

/// Exit code of a bad command line or bad input file.
inline constexpr int kExitUsage = 2;

/// The program's name without its directory: "/opt/x/bin/shoal-sim" and
/// "./shoal-sim" are both "shoal-sim"; a subcommand's "/x/shoal-study run"
/// is "shoal-study run".
inline std::string program_name(const std::string& invoked_as) {
  return std::filesystem::path(invoked_as).filename().string();
}

/// The help text's "Usage:" line names the program, not the path it was run by.
class ProgramNameFormatter : public CLI::Formatter {
 public:
  std::string make_usage(const CLI::App* app, std::string name) const override {
    return CLI::Formatter::make_usage(app, program_name(name));
  }
};

/// --version prints "NAME VERSION" and exits 0 (CLI11 raises CallForVersion,
/// which app.exit() prints).
inline void add_version_flag(CLI::App& app) {
  CLI::App* top = &app;
  app.set_version_flag(
      "--version", [top] { return program_name(top->get_name()) + " " + version_text(); },
      "print the program's name and version, then exit");
}

/// Help texts that name the program, for `app` and its subcommands so far
/// (subcommands added later inherit it).
inline void use_program_name_formatter(CLI::App& app) {
  app.formatter(std::make_shared<ProgramNameFormatter>());
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) use_program_name_formatter(*sub);
}

/// What every shoal command line has besides its own options: --version and
/// help texts that name the program.
inline void add_standard_flags(CLI::App& app) {
  add_version_flag(app);
  use_program_name_formatter(app);
}

/// The usage line, the required options (plus `also_required`, checked by the
/// program itself) and a pointer to --help; of the subcommand given on the
/// command line, if any ("Usage: shoal-study run [OPTIONS]").
inline std::string usage_text(const CLI::App& app, const std::string& also_required = "") {
  const CLI::App* at = &app;
  std::string name = program_name(app.get_name());
  while (!at->get_subcommands().empty()) {
    at = at->get_subcommands().back();
    name += " " + at->get_name();
  }
  std::string out = CLI::Formatter().make_usage(at, name);
  std::string required = also_required.empty() ? "" : " " + also_required;
  for (const CLI::Option* o : at->get_options([](const CLI::Option* o) { return o->get_required(); })) {
    required += " " + o->get_name();
  }
  if (!required.empty()) out += "Required:" + required + "\n";
  return out + "Run with --help for more information.\n";
}

/// A parse error prints the error, then usage_text (subcommands added later
/// inherit it).
/// Also gives the program --version and help texts naming the program.
inline void usage_on_error(CLI::App& app) {
  app.failure_message([](const CLI::App* a, const CLI::Error& e) { return std::string(e.what()) + "\n" + usage_text(*a); });
  if (app.get_parent() == nullptr) add_standard_flags(app);
}

/// Parses the command line.
/// @return the exit code when the program must stop now (0 after --help,
///         kExitUsage after a bad command line); nothing when it goes on
inline std::optional<int> parse(CLI::App& app, int argc, char** argv) {
  usage_on_error(app);  // again: subcommands added since get the help formatter too
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    // CLI11 checks required options and subcommands before unknown arguments,
    // so "--no-such-flag" alone would read "A subcommand is required": name it.
    const auto extras = app.remaining(true);
    if (dynamic_cast<const CLI::ExtrasError*>(&e) == nullptr && !extras.empty()) {
      app.exit(CLI::ExtrasError(extras));
    } else {
      app.exit(e);
    }
    return kExitUsage;
  }
  return std::nullopt;
}

}  // namespace shoal::cli
