// factstudio help [COMMAND]: the commands, or one command's options, examples and exit
// codes. `--format man|bash|zsh` writes the man page and the shell completions from the
// same command table, so they never drift from the program (the build installs them).

#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <sstream>

#include "app/commands/build_info.h"
#include "app/commands/command.h"
#include "app/commands/table.h"

namespace app::commands {

namespace {

const char* const kExitCodes =
    "  0  success\n"
    "  1  a result asked about does not hold (see the command)\n"
    "  2  bad input: usage, a scene, points, image or mesh file (the error names the file, line and field)\n"
    "  3  an internal failure of FACT Studio (please report it)\n";

std::vector<std::string> optionNames(const CLI::App& sub) {
  std::vector<std::string> names;
  for (const CLI::Option* opt : sub.get_options()) {
    for (const std::string& l : opt->get_lnames()) names.push_back("--" + l);
    for (const std::string& s : opt->get_snames()) names.push_back("-" + s);
  }
  return names;
}

std::string commandList() {
  std::string s = "FACT Studio: analysis and synthesis of soft parallel robots made of active constraints\n\n"
                  "Usage: factstudio COMMAND [OPTIONS]\n\nCommands:\n";
  for (const Command& c : table()) s += fmt::format("  {:<13} {}\n", c.name, c.summary);
  s += "\n`factstudio help COMMAND` (or `factstudio COMMAND --help`) shows a command's options and examples.\n\nExit codes:\n";
  return s + kExitCodes;
}

// roff needs backslashes and leading dots and quotes escaped.
std::string roff(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (ch == '\\') out += "\\e";
    else if (ch == '-') out += "\\-";
    else out += ch;
  }
  if (!out.empty() && (out[0] == '.' || out[0] == '\'')) out = "\\&" + out;
  return out;
}

std::string manPage(const CLI::App& root) {
  std::ostringstream m;
  m << ".TH FACTSTUDIO 1 \"\" \"factstudio " << build::kVersion << "\" \"User Commands\"\n"
    << ".SH NAME\nfactstudio \\- analysis, synthesis and figures of soft parallel robots made of active constraints\n"
    << ".SH SYNOPSIS\n.B factstudio\n.I COMMAND\n[\\fIOPTIONS\\fR]\n"
    << ".SH DESCRIPTION\nFACT Studio implements the freedom and constraint topology (FACT) analysis of parallel robots whose legs are "
       "active constraints: wire flexures or trichamber actuators (TCAs) that both guide the stage and drive it. Scene files (YAML) "
       "describe a robot in their own units; every report speaks those units.\n"
    << ".SH COMMANDS\n";
  for (const Command& c : table()) {
    const CLI::App* sub = root.get_subcommand(c.name);
    m << ".SS " << roff(c.name) << "\n" << roff(c.summary) << ".\n";
    for (const CLI::Option* opt : sub->get_options()) {
      if (opt->get_name() == "--help" || opt->get_name() == "-h,--help") continue;
      m << ".TP\n.B " << roff(opt->get_name(false, true)) << "\n" << roff(opt->get_description()) << "\n";
    }
    if (!c.exitOne.empty()) m << ".PP\nExit code 1: " << roff(c.exitOne) << ".\n";
  }
  m << ".SH EXAMPLES\n";
  for (const Command& c : table())
    for (const Example& e : c.examples) m << ".TP\n.B " << roff(e.line) << "\n" << roff(e.what) << "\n";
  m << ".SH EXIT STATUS\n";
  std::istringstream codes(kExitCodes);
  for (std::string line; std::getline(codes, line);) m << ".TP\n.B " << line.substr(2, 1) << "\n" << roff(line.substr(5)) << "\n";
  m << ".SH ENVIRONMENT\n.TP\n.B FACTSTUDIO_MODULE_DIR\nThe folder of the ray-tracing and mesh-import modules (default: lib/factstudio beside the program's bin/).\n"
    << ".TP\n.B FACTSTUDIO_SHARE_DIR\nThe folder that holds viewer.js, the gallery's 3D viewer (default: share/factstudio beside bin/).\n"
    << ".SH FILES\n.TP\n.I share/factstudio/examples/\nThe paper's scenes and the meshes they import: copy the folder and run the examples from it.\n"
    << ".SH SEE ALSO\nThe README and docs/ (scene-files.md, large-deflection.md, rendering.md, synthesis.md, export.md), installed under share/doc/factstudio.\n";
  return m.str();
}

std::string bashCompletion(const CLI::App& root) {
  std::ostringstream b;
  b << "# bash completion for factstudio, written by `factstudio help --format bash`\n"
    << "_factstudio() {\n"
    << "  local cur=\"${COMP_WORDS[COMP_CWORD]}\" cmd=\"${COMP_WORDS[1]}\"\n"
    << "  if [ \"$COMP_CWORD\" -eq 1 ]; then\n    COMPREPLY=($(compgen -W \"";
  for (const Command& c : table()) b << c.name << " ";
  b << "--help --version\" -- \"$cur\"))\n    return\n  fi\n  local opts=\"\"\n  case \"$cmd\" in\n";
  for (const Command& c : table()) {
    b << "    " << c.name << ") opts=\"";
    for (const std::string& o : optionNames(*root.get_subcommand(c.name))) b << o << " ";
    b << "\" ;;\n";
  }
  b << "  esac\n  if [[ \"$cur\" == -* ]]; then\n    COMPREPLY=($(compgen -W \"$opts\" -- \"$cur\"))\n  else\n"
    << "    COMPREPLY=($(compgen -f -- \"$cur\"))\n  fi\n}\ncomplete -o filenames -F _factstudio factstudio\n";
  return b.str();
}

std::string zshCompletion(const CLI::App& root) {
  std::ostringstream z;
  z << "#compdef factstudio\n# zsh completion for factstudio, written by `factstudio help --format zsh`\n"
    << "_factstudio() {\n  local -a commands\n  commands=(\n";
  for (const Command& c : table()) {
    std::string summary = c.summary;
    for (char& ch : summary)
      if (ch == '\'' || ch == ':') ch = ' ';
    z << "    '" << c.name << ":" << summary << "'\n";
  }
  z << "  )\n  if (( CURRENT == 2 )); then\n    _describe 'command' commands\n    return\n  fi\n  case \"$words[2]\" in\n";
  for (const Command& c : table()) {
    z << "    " << c.name << ") _arguments";
    for (const std::string& o : optionNames(*root.get_subcommand(c.name))) z << " '" << o << "[]'";
    z << " '*:file:_files' ;;\n";
  }
  z << "  esac\n}\n_factstudio \"$@\"\n";
  return z.str();
}

}  // namespace

std::string helpFooter(const Command& c) {
  std::string s = "\nExamples:\n";
  for (const Example& e : c.examples) s += "  " + e.line + "\n      " + e.what + "\n";
  s += "\nExit codes:\n";
  s += kExitCodes;
  if (!c.exitOne.empty()) s += "  Here, 1 means: " + c.exitOne + ".\n";
  return s;
}

Command helpCommand() {
  return {"help",
          "list the commands, or show one command's options, examples and exit codes",
          {{"factstudio help", "the commands"}, {"factstudio help analyze", "analyze's options, examples and exit codes"}},
          "",
          [](CLI::App& cli) {
            struct Options {
              std::string command, format = "text";
            };
            auto o = std::make_shared<Options>();
            cli.add_option("command", o->command, "the command to explain");
            cli.add_option("--format", o->format, "text (default), or man, bash, zsh: the man page or a shell completion script")
                ->check(CLI::IsMember({"text", "man", "bash", "zsh"}));
            return [o, &cli]() {
              const CLI::App& root = *cli.get_parent();
              if (o->format == "man") std::cout << manPage(root);
              else if (o->format == "bash") std::cout << bashCompletion(root);
              else if (o->format == "zsh") std::cout << zshCompletion(root);
              else if (o->command.empty()) std::cout << commandList();
              else {
                std::vector<std::string> names;
                for (const Command& c : table()) {
                  if (c.name == o->command) {
                    // Unparsed, a subcommand's usage line lacks the program's name.
                    std::string text = root.get_subcommand(c.name)->help();
                    const std::string usage = "Usage: " + c.name + " ";
                    if (const std::size_t at = text.find(usage); at != std::string::npos) text.replace(at, usage.size(), "Usage: factstudio " + c.name + " ");
                    std::cout << text;
                    return 0;
                  }
                  names.push_back(c.name);
                }
                const std::string guess = closest(o->command, names);
                throw std::invalid_argument("help: '" + o->command + "' is not a command" + (guess.empty() ? "" : "; did you mean '" + guess + "'?") +
                                            " (`factstudio help` lists them)");
              }
              return 0;
            };
          }};
}

}  // namespace app::commands
