#include "app/cli/project_command.h"

#include "app/cli/case_commands.h"

#include "engine/anatomy/spec_json.h"
#include "engine/cases/case_results_io.h"
#include "engine/cases/case_validation.h"
#include "engine/project/project.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace spine::app::cli {
namespace {

namespace fs = std::filesystem;
using namespace spine::engine;

const char* analysisWord(CaseAnalysis a) {
    switch (a) {
    case CaseAnalysis::Static:
        return "static";
    case CaseAnalysis::Implicit:
        return "implicit";
    case CaseAnalysis::Explicit:
        return "explicit";
    }
    return "";
}

/// Parsed options: positional arguments and the flags that take a value.
struct Args {
    std::vector<std::string> positional;
    std::optional<std::string> caseName, output, spine;
    bool force = false, all = false, json = false, help = false;
};

/// Returns false after printing a usage error.
bool parseArgs(const char* command, std::span<const std::string> args, CliIo io,
               std::initializer_list<const char*> valued, std::initializer_list<const char*> flags,
               Args& a) {
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& s = args[i];
        if (s == "--help" || s == "-h") {
            a.help = true;
            return true;
        }
        const bool takesValue =
            std::any_of(valued.begin(), valued.end(), [&](const char* v) { return s == v; }) ||
            (s == "-o" && std::any_of(valued.begin(), valued.end(),
                                      [](const char* v) { return std::string(v) == "--output"; }));
        if (takesValue) {
            if (i + 1 >= args.size()) {
                io.err << "spinelab-cli " << command << ": " << s << " needs a value.\n";
                return false;
            }
            const std::string& v = args[++i];
            if (s == "--case") {
                a.caseName = v;
            } else if (s == "--output" || s == "-o") {
                a.output = v;
            } else if (s == "--spine") {
                a.spine = v;
            }
            continue;
        }
        if (std::any_of(flags.begin(), flags.end(), [&](const char* f) { return s == f; })) {
            a.force = a.force || s == "--force";
            a.all = a.all || s == "--all";
            a.json = a.json || s == "--json";
            continue;
        }
        if (!s.empty() && s[0] == '-') {
            io.err << "spinelab-cli " << command << ": unknown option '" << s
                   << "'. Try 'spinelab-cli " << command << " --help'.\n";
            return false;
        }
        a.positional.push_back(s);
    }
    return true;
}

bool loadOrReport(const std::string& file, Project& p, CliIo io) {
    try {
        ProjectLoadInfo info;
        p = loadProject(file, &info);
        if (info.migrated) {
            io.err << file << ": read from " << info.migratedFrom
                   << " (a spine file: the shipped load cases are used)\n";
        }
        return true;
    } catch (const std::exception& e) {
        io.err << e.what() << '\n';
        return false;
    }
}

} // namespace

int runNewProject(std::span<const std::string> args, CliIo io) {
    Args a;
    if (!parseArgs("new-project", args, io, {"--spine"}, {"--force"}, a)) {
        return kExitUsage;
    }
    if (a.help) {
        io.out << "Usage: spinelab-cli new-project FILE [--spine SPINE.json] [--force]\n\n"
                  "Writes a new SpineLab project (docs/project.md) on the default spine template,\n"
                  "or on the spine of SPINE.json (a spine file, e.g. from 'customise'), with the\n"
                  "shipped load cases. An existing FILE is replaced only with --force.\n"
                  "Exit status: 0 written, 1 FILE exists or cannot be written, 2 bad arguments\n"
                  "or an unreadable spine file.\n";
        return kExitOk;
    }
    if (a.positional.size() != 1) {
        io.err << "spinelab-cli new-project: give one FILE. Try 'spinelab-cli new-project "
                  "--help'.\n";
        return kExitUsage;
    }
    const fs::path file = a.positional[0];
    std::error_code ec;
    if (fs::exists(file, ec) && !a.force) {
        io.err << "spinelab-cli new-project: " << file.string()
               << " exists; not overwritten (use --force to replace it).\n";
        return kExitFailure;
    }
    Project p;
    try {
        p = defaultProject();
        if (a.spine) {
            p.spine = loadSpecJson(*a.spine);
            for (SpineCase& c : p.cases) {
                c.spine = p.spine;
            }
        }
    } catch (const SpecFileError& e) {
        io.err << e.what() << '\n';
        return kExitUsage;
    } catch (const std::exception& e) {
        io.err << "spinelab-cli new-project: " << e.what() << '\n';
        return kExitFailure;
    }
    try {
        saveProject(file, p);
    } catch (const std::exception& e) {
        io.err << e.what() << '\n';
        return kExitFailure;
    }
    io.out << "Wrote " << file.string() << ": " << p.cases.size() << " load cases";
    for (std::size_t i = 0; i < p.cases.size(); ++i) {
        io.out << (i ? ", " : " (") << '"' << p.cases[i].name << '"';
    }
    io.out << (p.cases.empty() ? "" : ")") << '\n';
    return kExitOk;
}

int runCases(std::span<const std::string> args, CliIo io) {
    Args a;
    if (!parseArgs("cases", args, io, {}, {"--json"}, a)) {
        return kExitUsage;
    }
    if (a.help) {
        io.out << "Usage: spinelab-cli cases PROJECT [--json]\n\n"
                  "Lists the load cases of a project (number, name, analysis, number of boundary\n"
                  "conditions and loads; * marks the active case) and the problems validation\n"
                  "finds in each (errors stop 'run'; warnings do not). --json writes the same as\n"
                  "JSON (problems with severity, level, dof, field, message).\n"
                  "Exit status: 0 listed, 2 bad arguments or an unreadable project.\n";
        return kExitOk;
    }
    if (a.positional.size() != 1) {
        io.err << "spinelab-cli cases: give one PROJECT. Try 'spinelab-cli cases --help'.\n";
        return kExitUsage;
    }
    Project p;
    if (!loadOrReport(a.positional[0], p, io)) {
        return kExitUsage;
    }
    const std::string projectName = fs::path(a.positional[0]).filename().string();
    if (a.json) {
        nlohmann::ordered_json list = nlohmann::ordered_json::array();
        for (std::size_t i = 0; i < p.cases.size(); ++i) {
            const int index = static_cast<int>(i);
            const SpineCase c = caseForSolve(p, index, projectName);
            nlohmann::ordered_json problems = nlohmann::ordered_json::array();
            for (const CaseProblem& q : validateCase(c)) {
                problems.push_back(
                    {{"severity", q.severity == CaseProblem::Severity::Error ? "error" : "warning"},
                     {"level", q.level},
                     {"dof", q.dof >= 0 ? nlohmann::ordered_json(caseDofName(q.dof))
                                        : nlohmann::ordered_json()},
                     {"field", q.field},
                     {"message", q.message}});
            }
            list.push_back({{"number", index + 1},
                            {"name", c.name},
                            {"active", index == p.activeCase},
                            {"analysis", analysisWord(c.analysis)},
                            {"boundary_conditions", c.constraints.size()},
                            {"loads", c.loads.size() + (c.gravity.isZero() ? 0u : 1u)},
                            {"output_basename", c.outputBasename},
                            {"problems", problems}});
        }
        io.out << nlohmann::ordered_json{{"project", projectName}, {"cases", list}}.dump(1) << '\n';
        return kExitOk;
    }
    io.out << "Load cases of " << projectName << ":\n";
    char buf[256];
    std::snprintf(buf, sizeof buf, "  %3s  %-44s %-9s %5s %5s  %s\n", "#", "name", "analysis",
                  "bcs", "loads", "validation");
    io.out << buf;
    for (std::size_t i = 0; i < p.cases.size(); ++i) {
        const int index = static_cast<int>(i);
        const SpineCase c = caseForSolve(p, index, projectName);
        const std::vector<CaseProblem> problems = validateCase(c);
        int errors = 0;
        for (const CaseProblem& q : problems) {
            errors += q.severity == CaseProblem::Severity::Error ? 1 : 0;
        }
        const int warnings = static_cast<int>(problems.size()) - errors;
        std::string status = "ok";
        if (!problems.empty()) {
            status =
                std::to_string(errors) + " error(s), " + std::to_string(warnings) + " warning(s)";
        }
        const std::string mark = index == p.activeCase ? "*" : " ";
        std::snprintf(buf, sizeof buf, "%s %3d  %-44s %-9s %5zu %5zu  %s\n", mark.c_str(),
                      index + 1, c.name.c_str(), analysisWord(c.analysis), c.constraints.size(),
                      c.loads.size() + (c.gravity.isZero() ? 0u : 1u), status.c_str());
        io.out << buf;
        for (const CaseProblem& q : problems) {
            io.out << "        " << formatProblems({q});
        }
    }
    if (p.cases.empty()) {
        io.out << "  (none)\n";
    }
    return kExitOk;
}

int runRun(std::span<const std::string> args, CliIo io) {
    Args a;
    if (!parseArgs("run", args, io, {"--case", "--output"}, {"--force", "--all"}, a)) {
        return kExitUsage;
    }
    if (a.help) {
        io.out << "Usage: spinelab-cli run PROJECT [--case NAME|NUMBER | --all] [--output DIR]\n"
                  "                        [--force]\n\n"
                  "Validates and solves a load case of PROJECT (default: the active case; --case\n"
                  "by name or 1-based number as listed by 'cases'; --all: every case) and writes\n"
                  "its results to DIR (default: the current directory): BASENAME.csv (vertebrae),\n"
                  "BASENAME.json, BASENAME_discs.csv, BASENAME_reactions.csv, BASENAME_sweep.csv\n"
                  "(translation of every vertebra versus the applied force), BASENAME = the\n"
                  "case's output basename or its name. Existing files are not overwritten\n"
                  "unless --force. Validation problems are printed; errors stop the case.\n"
                  "Exit status: 0 solved, 1 solver failure or a file that exists or cannot be\n"
                  "written, 2 bad arguments, an unreadable project or a case with errors.\n";
        return kExitOk;
    }
    if (a.positional.size() != 1) {
        io.err << "spinelab-cli run: give one PROJECT. Try 'spinelab-cli run --help'.\n";
        return kExitUsage;
    }
    if (a.all && a.caseName) {
        io.err << "spinelab-cli run: give --case or --all, not both.\n";
        return kExitUsage;
    }
    Project p;
    if (!loadOrReport(a.positional[0], p, io)) {
        return kExitUsage;
    }
    const std::string projectName = fs::path(a.positional[0]).filename().string();
    std::vector<int> selected;
    if (a.all) {
        for (int i = 0; i < static_cast<int>(p.cases.size()); ++i) {
            selected.push_back(i);
        }
    } else if (a.caseName) {
        const std::optional<int> i = findCase(p, *a.caseName);
        if (!i) {
            io.err << "spinelab-cli run: " << projectName << " has no load case \"" << *a.caseName
                   << "\" (see 'spinelab-cli cases " << a.positional[0] << "').\n";
            return kExitUsage;
        }
        selected.push_back(*i);
    } else {
        selected.push_back(p.activeCase);
    }
    if (p.cases.empty()) {
        io.err << "spinelab-cli run: " << projectName << " has no load cases.\n";
        return kExitUsage;
    }
    const fs::path dir = a.output ? fs::path(*a.output) : fs::path();
    int rc = kExitOk;
    for (const int index : selected) {
        SpineCase c;
        try {
            c = caseForSolve(p, index, projectName);
        } catch (const std::exception& e) {
            io.err << e.what() << '\n';
            rc = std::max(rc, kExitUsage);
            continue;
        }
        const std::vector<CaseProblem> problems = validateCase(c);
        if (!problems.empty()) {
            io.err << c.origin << " (\"" << c.name << "\"):\n" << formatProblems(problems);
        }
        if (hasErrors(problems)) {
            io.err << c.origin << ": not solved: the load case has errors (above).\n";
            rc = std::max(rc, kExitUsage);
            continue;
        }
        const CaseOutputPaths paths = caseOutputPaths(c, dir);
        if (!a.force) {
            bool exists = false;
            for (const fs::path& f : paths.all()) {
                std::error_code ec;
                if (fs::exists(f, ec)) {
                    io.err << "spinelab-cli run: " << f.string()
                           << " exists; not overwritten (use --force).\n";
                    exists = true;
                }
            }
            if (exists) {
                rc = std::max(rc, kExitFailure);
                continue;
            }
        }
        CaseOutcome o;
        try {
            o = solveSpineCase(c);
        } catch (const CaseFileError& e) {
            io.err << e.what() << '\n';
            rc = std::max(rc, kExitUsage);
            continue;
        } catch (const std::exception& e) {
            io.err << c.origin << ": " << e.what() << '\n';
            rc = std::max(rc, kExitFailure);
            continue;
        }
        const bool written = writeCaseResults(c, o, paths, io.err);
        printCaseSummary(c, o, io.out);
        if (written) {
            io.out << "Wrote " << paths.csv.string() << ", " << paths.json.string() << ", "
                   << paths.discs.string() << ", " << paths.reactions.string() << ", "
                   << paths.sweep.string() << '\n';
        } else {
            rc = std::max(rc, kExitFailure);
        }
        if (!o.report.ok()) {
            io.err << c.origin << ": solve failed: " << o.report.message << '\n';
            rc = std::max(rc, kExitFailure);
        }
    }
    return rc;
}

} // namespace spine::app::cli
