#include "app/cli/cli_command.h"

#include "app/cli/customise_command.h"
#include "app/cli/export_model_command.h"
#include "app/cli/info_command.h"
#include "app/cli/measure_command.h"
#include "app/cli/project_command.h"
#include "app/cli/solve_command.h"
#include "app/cli/surfaces_command.h"

#include <ostream>

#ifndef SPINELAB_VERSION
#define SPINELAB_VERSION "0.0.0"
#endif

namespace spine::app::cli {

const std::vector<CliCommand>& cliCommands() {
    static const std::vector<CliCommand> commands{
        {"info", "info [PROJECT]", "print the spine template: levels, landmarks A-E (mm), discs",
         &runInfo},
        {"measure", "measure [PROJECT] [--json]",
         "clinical measures: Cobb angles, kyphosis, lordosis, apical rotation, Lenke type",
         &runMeasure},
        {"customise", "customise --output F [...]",
         "build a patient spine file from size (height, mass, sex) and curves", &runCustomise},
        {"solve", "solve CASE.json [-o PATH]",
         "solve a static/dynamic spine FE case; per-vertebra results as CSV and JSON", &runSolve},
        {"export-model", "export-model CASE.json [-o F]",
         "write the compiled beam FE model of a case as JSON", &runExportModel},
        {"new-project", "new-project FILE [--spine S]",
         "write a new project: default (or given) spine and the shipped load cases",
         &runNewProject},
        {"cases", "cases PROJECT", "list a project's load cases and their validation problems",
         &runCases},
        {"run", "run PROJECT [--case C]",
         "validate, solve and write the results of a project's load case (--all: every case)",
         &runRun},
        {"export-surfaces", "export-surfaces PROJECT -o DIR",
         "write the patient's bone and disc surfaces (scans included) as STL/OBJ, world frame, mm",
         &runExportSurfaces},
    };
    return commands;
}

namespace {

void printUsage(std::ostream& out) {
    out << "Usage: spinelab-cli <command> [arguments]\n"
           "       spinelab-cli --help | --version\n\n"
           "SpineLab command-line tools (no display needed).\n\nCommands:\n";
    for (const CliCommand& c : cliCommands()) {
        std::string syn(c.synopsis);
        if (syn.size() < 24)
            syn.resize(24, ' ');
        out << "  " << syn << "  " << c.summary << '\n';
    }
    out << "\n'spinelab-cli <command> --help' describes a command.\n"
           "Exit status: 0 success, 1 failure, 2 usage error.\n";
}

} // namespace

int runCli(std::span<const std::string> args, CliIo io) {
    if (args.empty()) {
        printUsage(io.err);
        return kExitUsage;
    }
    const std::string& first = args.front();
    if (first == "--help" || first == "-h" || first == "help") {
        printUsage(io.out);
        return kExitOk;
    }
    if (first == "--version" || first == "-v") {
        io.out << "spinelab-cli " << SPINELAB_VERSION << '\n';
        return kExitOk;
    }
    for (const CliCommand& c : cliCommands())
        if (c.name == first)
            return c.run(args.subspan(1), io);
    io.err << "spinelab-cli: unknown command '" << first << "'. Known commands:";
    for (const CliCommand& c : cliCommands())
        io.err << ' ' << c.name;
    io.err << ". Try 'spinelab-cli --help'.\n";
    return kExitUsage;
}

} // namespace spine::app::cli
