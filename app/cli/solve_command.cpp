#include "app/cli/solve_command.h"

#include "app/cli/case_commands.h"

#include <ostream>

namespace spine::app::cli {

int runSolve(std::span<const std::string> args, CliIo io) {
    std::string casePath;
    std::string output;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--help" || a == "-h") {
            io.out << "Usage: spinelab-cli solve CASE.json [-o DIR | -o FILE.json]\n\n"
                      "Solves a static or dynamic spine case (format: docs/fe.md) with the beam\n"
                      "FE engine and writes per-vertebra results as BASENAME.csv and\n"
                      "BASENAME.json (BASENAME: the case's output.basename, or FILE's stem) in\n"
                      "the current directory or DIR. Prints the final frame per vertebra.\n"
                      "Exit status: 0 solved, 1 solver or I/O failure, 2 bad case file or\n"
                      "arguments (the message names the field).\n";
            return kExitOk;
        }
        if (a == "-o" || a == "--output") {
            if (i + 1 >= args.size()) {
                io.err << "spinelab-cli solve: " << a << " needs a path.\n";
                return kExitUsage;
            }
            output = args[++i];
            continue;
        }
        if (!a.empty() && a[0] == '-') {
            io.err << "spinelab-cli solve: unknown option '" << a
                   << "'. Try 'spinelab-cli solve --help'.\n";
            return kExitUsage;
        }
        if (!casePath.empty()) {
            io.err << "spinelab-cli solve: only one CASE can be given.\n";
            return kExitUsage;
        }
        casePath = a;
    }
    if (casePath.empty()) {
        io.err << "spinelab-cli solve: missing CASE.json. Try 'spinelab-cli solve --help'.\n";
        return kExitUsage;
    }
    return runSolveCommand(casePath, io.out, io.err, output);
}

} // namespace spine::app::cli
