#include "app/cli/case_commands.h"

#include "app/cli/cli_command.h"
#include "engine/cases/case_results_io.h"
#include "engine/cases/case_validation.h"
#include "engine/document/units.h"

#include <cstdio>
#include <ostream>
#include <sstream>

namespace spine::app::cli {

using Eigen::Vector3d;
using namespace spine::engine;

void printCaseSummary(const SpineCase& c, const CaseOutcome& o, std::ostream& out) {
    out << "Case " << (c.name.empty() ? c.origin : c.name) << ": " << caseAnalysisName(c.analysis)
        << ", " << o.spine.spec.nodes.size() << " nodes, "
        << o.spine.spec.beams.size() + o.spine.spec.trusses.size() << " elements; "
        << engine::feStatusName(o.report.status) << " (" << o.report.iterations
        << " Newton iterations)\n";
    if (o.frames.empty()) {
        return;
    }
    const CaseFrame& f = o.frames.back();
    char buf[160];
    std::snprintf(buf, sizeof buf, "Final frame: step %d, t = %.4g s, load scale %.4g\n", f.step,
                  f.time, f.loadScale);
    out << buf;
    std::snprintf(buf, sizeof buf, "%-8s %9s %9s %9s %9s %9s %9s\n", "level", "ux(mm)", "uy(mm)",
                  "uz(mm)", "rx(deg)", "ry(deg)", "rz(deg)");
    out << buf;
    for (const VertebraResult& v : f.results.vertebrae) {
        const Vector3d t = engine::kMmPerM * v.translation;
        const Vector3d r = engine::kDegPerRad * v.rotation;
        std::snprintf(buf, sizeof buf, "%-8s %9.3f %9.3f %9.3f %9.3f %9.3f %9.3f\n", v.name.c_str(),
                      t.x(), t.y(), t.z(), r.x(), r.y(), r.z());
        out << buf;
    }
    for (const ReactionResult& r : f.results.reactions) {
        std::snprintf(buf, sizeof buf,
                      "Reaction at %s: F = (%.3f, %.3f, %.3f) N, M = (%.4f, %.4f, %.4f) N m\n",
                      r.node.c_str(), r.force.x(), r.force.y(), r.force.z(), r.moment.x(),
                      r.moment.y(), r.moment.z());
        out << buf;
    }
}

int runSolveCommand(const std::filesystem::path& casePath, std::ostream& out, std::ostream& err,
                    const std::filesystem::path& output) {
    SpineCase c;
    CaseOutcome o;
    try {
        c = loadSpineCase(casePath);
        // Problems are shown as what is wrong (vertebra, DOF), not as a solver failure.
        const std::vector<CaseProblem> problems = validateCase(c);
        std::istringstream lines(formatProblems(problems));
        for (std::string line; std::getline(lines, line);) {
            err << c.origin << ": " << line << '\n';
        }
        if (hasErrors(problems)) {
            err << c.origin << ": not solved: the case has errors (above)\n";
            return kExitUsage;
        }
        o = solveSpineCase(c);
    } catch (const CaseFileError& e) {
        err << e.what() << '\n';
        return kExitUsage;
    } catch (const std::exception& e) {
        err << casePath.string() << ": " << e.what() << '\n';
        return kExitFailure;
    }
    const CaseOutputPaths paths = caseOutputPaths(c, output);
    const bool written = writeCaseResults(c, o, paths, err);
    printCaseSummary(c, o, out);
    if (written) {
        out << "Wrote " << paths.csv.string() << " and " << paths.json.string() << " (and "
            << paths.discs.filename().string() << ", " << paths.reactions.filename().string()
            << ", " << paths.sweep.filename().string() << ")\n";
    }
    if (!o.report.ok()) {
        err << casePath.string() << ": solve failed: " << o.report.message << '\n';
        return kExitFailure;
    }
    return written ? kExitOk : kExitFailure;
}

int runExportModelCommand(const std::filesystem::path& casePath, std::ostream& out,
                          std::ostream& err, const std::filesystem::path& output) {
    SpineCase c;
    SpineFeModel spine;
    std::shared_ptr<const FeModel> model;
    try {
        c = loadSpineCase(casePath);
        spine = buildCaseModel(c);
        try {
            model = FeModel::compile(spine.spec);
        } catch (const FeModelError& e) {
            throw CaseFileError(casePath.filename().string() +
                                ": boundary_conditions: " + e.what());
        }
    } catch (const CaseFileError& e) {
        err << e.what() << '\n';
        return kExitUsage;
    } catch (const std::exception& e) {
        err << casePath.string() << ": " << e.what() << '\n';
        return kExitFailure;
    }
    const std::string text = modelToJson(spine, *model, &c);
    if (output == "-") {
        out << text << '\n';
        return kExitOk;
    }
    const std::filesystem::path p =
        output.empty() ? std::filesystem::path(c.outputBasename + "_model.json") : output;
    if (!engine::writeCaseFile(p, text, err)) {
        return kExitFailure;
    }
    out << "Wrote " << p.string() << ": " << model->nodeCount() << " nodes, " << model->beams.size()
        << " beams, " << model->trusses.size() << " trusses, " << model->freeDofCount()
        << " free DOFs\n";
    return kExitOk;
}

} // namespace spine::app::cli
