// spinelab-cli subcommands: a dispatch table (info, measure, customise, solve, export-model, ...).
#pragma once

#include <iosfwd>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace spine::app::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1; ///< the command ran and failed (bad data, I/O)
inline constexpr int kExitUsage = 2;   ///< unknown command or bad arguments

/// Where a command writes: results to out, diagnostics to err.
struct CliIo {
    std::ostream& out;
    std::ostream& err;
};

/// One subcommand. `run` gets the arguments after the command name.
struct CliCommand {
    std::string_view name;
    std::string_view synopsis; ///< e.g. "info [--json]"
    std::string_view summary;  ///< one line for `spinelab-cli --help`
    int (*run)(std::span<const std::string> args, CliIo io);
};

/// Every subcommand, in the order `--help` lists them. Add new commands here.
const std::vector<CliCommand>& cliCommands();

/// Runs spinelab-cli with argv[1..] and returns the exit code.
int runCli(std::span<const std::string> args, CliIo io);

} // namespace spine::app::cli
