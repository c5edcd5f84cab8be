// factstudio: the command line of FACT Studio. The commands are in app/commands/, one file
// each, listed in one table; this file parses the command line, dispatches, and turns
// errors into exit codes (app/commands/command.h says which).
//
// May include: fact, geometry, render, app/scene, app/model, app/output, app/studies, app/watch, app/commands

#include <CLI/CLI.hpp>

#include <algorithm>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include "app/commands/command.h"
#include "app/output/terminal_stream.h"
#include "geometry/file_access.h"

namespace {

using app::commands::closest;

// The option the user typed that the command does not have, and the nearest it has.
std::string unknownOptionHint(const CLI::App& sub, int argc, char** argv) {
  std::vector<std::string> names;
  for (const CLI::Option* opt : sub.get_options()) {
    for (const std::string& l : opt->get_lnames()) names.push_back("--" + l);
    for (const std::string& s : opt->get_snames()) names.push_back("-" + s);
  }
  for (int i = 2; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg.size() < 2 || arg[0] != '-' || arg == "-") continue;
    arg = arg.substr(0, arg.find('='));
    if (std::find(names.begin(), names.end(), arg) != names.end()) continue;
    const std::string guess = closest(arg, names);
    return "factstudio " + sub.get_name() + ": there is no option " + arg + (guess.empty() ? "" : "; did you mean " + guess + "?") +
           " (factstudio help " + sub.get_name() + " lists them)";
  }
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace app::commands;
  // Never freed: the streams flush through them as the process exits.
  std::cout.rdbuf(new app::TerminalSafeBuffer(std::cout.rdbuf()));
  std::cerr.rdbuf(new app::TerminalSafeBuffer(std::cerr.rdbuf()));
  CLI::App cli{"FACT Studio: analysis and synthesis of soft parallel robots made of active constraints"};
  cli.name("factstudio");  // not argv[0]: usage lines read as a user types them
  cli.require_subcommand(1);
  cli.set_version_flag("-V,--version", versionText());
  cli.footer("\n`factstudio help COMMAND` shows a command's options, examples and exit codes.");
  // Before or after the command: `factstudio --confine . figures` or `factstudio figures --confine .`.
  std::string confine;
  cli.add_option("--confine", confine,
                 "read only files inside DIR, links resolved (scenes, meshes and the files they name, point files): for a service or CI job that "
                 "runs scenes it did not write; FACTSTUDIO_CONFINE=DIR does the same")
      ->type_name("DIR");
  cli.fallthrough();

  std::vector<std::pair<CLI::App*, std::function<int()>>> commands;
  std::vector<std::string> names;
  for (const Command& c : table()) {
    CLI::App* sub = cli.add_subcommand(c.name, c.summary);
    sub->footer(helpFooter(c));
    commands.emplace_back(sub, c.define(*sub));
    names.push_back(c.name);
  }

  // A misspelt command: say which one was meant, before CLI11's generic complaint.
  if (argc >= 2 && argv[1][0] != '-' && std::find(names.begin(), names.end(), argv[1]) == names.end()) {
    const std::string guess = closest(argv[1], names);
    std::cerr << "factstudio: '" << argv[1] << "' is not a command" << (guess.empty() ? "" : "; did you mean '" + guess + "'?")
              << " (factstudio help lists them)\n";
    return kExitBadInput;
  }

  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return cli.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return cli.exit(e);
  } catch (const CLI::ExtrasError& e) {
    for (CLI::App* sub : cli.get_subcommands())
      if (const std::string hint = unknownOptionHint(*sub, argc, argv); !hint.empty()) {
        std::cerr << hint << "\n";
        return kExitBadInput;
      }
    cli.exit(e);
    return kExitBadInput;
  } catch (const CLI::ParseError& e) {
    cli.exit(e);
    return kExitBadInput;
  }

  try {
    if (!confine.empty()) geometry::setReadConfinement(confine);
    else (void)geometry::readConfinement();  // a bad FACTSTUDIO_CONFINE is said before anything runs
    for (auto& [sub, run] : commands)
      if (*sub) return run();
    return kExitBadInput;
  } catch (const std::exception& e) {
    if (const std::optional<std::string> why = userError(e)) {
      std::cerr << "factstudio: " << *why << "\n";
      return kExitBadInput;
    }
    std::cerr << "factstudio: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
}
