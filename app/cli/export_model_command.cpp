#include "app/cli/export_model_command.h"

#include "app/cli/case_commands.h"

#include <ostream>

namespace spine::app::cli {

int runExportModel(std::span<const std::string> args, CliIo io) {
    std::string casePath;
    std::string output;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--help" || a == "-h") {
            io.out << "Usage: spinelab-cli export-model CASE.json [-o FILE | -o -]\n\n"
                      "Compiles the beam FE model of a case (spine, discretisation, boundary\n"
                      "conditions, loads) and writes it as JSON (format: docs/fe.md): nodes,\n"
                      "beams with A, Iy, Iz, J, E, G and orientation, trusses, rigid groups,\n"
                      "BCs, loads, units. Default FILE: BASENAME_model.json; '-': stdout.\n"
                      "Exit status: 0 written, 1 I/O failure, 2 bad case file or arguments.\n";
            return kExitOk;
        }
        if (a == "-o" || a == "--output") {
            if (i + 1 >= args.size()) {
                io.err << "spinelab-cli export-model: " << a << " needs a path.\n";
                return kExitUsage;
            }
            output = args[++i];
            continue;
        }
        if (!a.empty() && a[0] == '-') {
            io.err << "spinelab-cli export-model: unknown option '" << a
                   << "'. Try 'spinelab-cli export-model --help'.\n";
            return kExitUsage;
        }
        if (!casePath.empty()) {
            io.err << "spinelab-cli export-model: only one CASE can be given.\n";
            return kExitUsage;
        }
        casePath = a;
    }
    if (casePath.empty()) {
        io.err << "spinelab-cli export-model: missing CASE.json. Try 'spinelab-cli export-model "
                  "--help'.\n";
        return kExitUsage;
    }
    return runExportModelCommand(casePath, io.out, io.err, output);
}

} // namespace spine::app::cli
