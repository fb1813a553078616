// The case commands of spinelab-cli (solve, export-model) and the solve summary that `solve` and
// `run` print. Exit codes: kExitOk, kExitFailure (the solve failed, or a file could not be
// written), kExitUsage (the case file is invalid; the message names the field).
#pragma once

#include <filesystem>
#include <iosfwd>

namespace spine::engine {
struct SpineCase;
struct CaseOutcome;
} // namespace spine::engine

namespace spine::app::cli {

/// Solves the case and writes <basename>.csv (one row per vertebra and output frame) and
/// <basename>.json (frames with vertebrae, discs, ligaments, reactions, energies), with the discs,
/// reactions and sweep CSV files. `output` is a directory, or a file path whose stem becomes the
/// basename; empty: the current directory and the case's output.basename (default: the case file
/// stem). Prints a per-vertebra table of the final frame to `out`, diagnostics to `err`.
int runSolveCommand(const std::filesystem::path& casePath, std::ostream& out, std::ostream& err,
                    const std::filesystem::path& output = {});

/// Compiles the case's model and writes it as JSON to `output` (a file; empty:
/// <basename>_model.json in the current directory; "-": to `out`).
int runExportModelCommand(const std::filesystem::path& casePath, std::ostream& out,
                          std::ostream& err, const std::filesystem::path& output = {});

/// Prints the solve summary and the per-vertebra table of the final frame with the reactions
/// (what `spinelab-cli solve` and `run` print).
void printCaseSummary(const engine::SpineCase& c, const engine::CaseOutcome& outcome,
                      std::ostream& out);

} // namespace spine::app::cli
