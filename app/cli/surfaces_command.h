// `spinelab-cli export-surfaces PROJECT --output DIR [...]`: the patient's bone and disc surfaces
// (scanned vertebrae where the project has them) as STL or OBJ files in the world frame, mm.
#pragma once

#include "app/cli/cli_command.h"

namespace spine::app::cli {

int runExportSurfaces(std::span<const std::string> args, CliIo io);

} // namespace spine::app::cli
