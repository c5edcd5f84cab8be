#pragma once
// The commands, one function each, defined in their own files; table.cpp lists them.

#include "app/commands/command.h"

namespace app::commands {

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
Command helpCommand();
Command versionCommand();

}  // namespace app::commands
