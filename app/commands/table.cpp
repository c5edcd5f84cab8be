// The one list of commands: main dispatches from it, and `help`, the man page and the shell
// completions are written from it.

#include "app/commands/table.h"

namespace app::commands {

const std::vector<Command>& table() {
  static const std::vector<Command> commands = {
      analyzeCommand(), loadsCommand(),  pointsTwistCommand(), renderCommand(),     turntableCommand(), animateCommand(), exportCommand(),
      figuresCommand(), watchCommand(),  synthesizeCommand(),  workspaceCommand(), sweepCommand(), toleranceCommand(), fitCommand(), mergeCommand(), expandCommand(), diffCommand(),       helpCommand(),      versionCommand(),
  };
  return commands;
}

}  // namespace app::commands
