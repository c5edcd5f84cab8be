#pragma once
// The commands, one function each, defined in their own files; table.cpp lists them.

#include "app/commands/command.h"

namespace app {
struct Part;
}

namespace app::commands {

/// The workspace folder (samples and summary) from the parts of a sharded `workspace` run.
void mergeWorkspace(const std::vector<app::Part>& parts, const std::string& out);


Command analyzeCommand();
Command loadsCommand();
Command pointsTwistCommand();
Command renderCommand();
Command turntableCommand();
Command animateCommand();
Command exportCommand();
Command figuresCommand();
Command watchCommand();
Command synthesizeCommand();
Command diffCommand();
Command sweepCommand();
Command toleranceCommand();
Command fitCommand();
Command mergeCommand();
Command expandCommand();
Command workspaceCommand();
Command helpCommand();
Command versionCommand();

}  // namespace app::commands
