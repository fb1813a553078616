// Project commands of spinelab-cli (docs/project.md): `new-project FILE [--spine SPINE.json]
// [--force]` writes a default project, `cases PROJECT` lists its load cases with their validation
// problems, `run PROJECT [--case NAME|NUMBER | --all] [--output DIR] [--force]` validates, solves
// and writes the results of a load case.
#pragma once

#include "app/cli/cli_command.h"

namespace spine::app::cli {

int runNewProject(std::span<const std::string> args, CliIo io);
int runCases(std::span<const std::string> args, CliIo io);
int runRun(std::span<const std::string> args, CliIo io);

} // namespace spine::app::cli
