// The results of a solved spine case and its compiled model as files: results CSV + JSON, disc
// forces, reactions, force sweep, the compiled model as JSON. Formats: docs/fe.md.
#pragma once

#include "engine/cases/spine_case.h"
#include "engine/fe/fe_model.h"

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace spine::engine {

/// The compiled model as JSON text (format "spinelab-fe-model", docs/fe.md).
std::string modelToJson(const SpineFeModel& spine, const FeModel& model, const SpineCase* c);

/// The results as JSON text (format "spinelab-results") and as CSV text.
std::string resultsToJson(const SpineCase& c, const CaseOutcome& outcome);
std::string resultsToCsv(const CaseOutcome& outcome);

/// Disc section forces per frame and disc (mid-height, disc frame):
/// step,time_s,load_scale,disc,axial_N,shear_anterior_N,shear_lateral_N,torsion_Nm,
/// lateral_moment_Nm,flexion_moment_Nm
std::string discsToCsv(const CaseOutcome& outcome);

/// Reactions per frame and constrained node (on the model from the support, world axes):
/// step,time_s,load_scale,node,fx_N,fy_N,fz_N,mx_Nm,my_Nm,mz_Nm
std::string reactionsToCsv(const CaseOutcome& outcome);

/// Translation of chosen vertebrae against the applied force, one row per frame (a force sweep,
/// the chapter's Figs. 22 and 26). force = loadScale x |caseForceResultant(c)|.
struct CaseSweep {
    std::vector<std::string> levels;
    std::vector<int> step;
    std::vector<double> time;                              ///< s
    std::vector<double> loadScale;                         ///< 0..1
    std::vector<double> force;                             ///< N
    std::vector<std::vector<Eigen::Vector3d>> translation; ///< [frame][level], m (world)
};

/// The sweep of `levels` (empty: every vertebra of the results, cranial to caudal). Throws
/// std::invalid_argument naming a level that is not in the results.
CaseSweep caseSweep(const SpineCase& c, const CaseOutcome& outcome,
                    const std::vector<std::string>& levels = {});

/// caseSweep as CSV: step,time_s,load_scale,force_N,<L>_ux_mm,<L>_uy_mm,<L>_uz_mm,... for each
/// level L.
std::string sweepToCsv(const SpineCase& c, const CaseOutcome& outcome,
                       const std::vector<std::string>& levels = {});

/// "static", "dynamic implicit (HHT-alpha / Newmark)", "dynamic explicit (...)".
const char* caseAnalysisName(CaseAnalysis analysis);

/// "converged", "not converged", "diverged", "singular tangent", "cancelled".
const char* feStatusName(FeStatus status);

/// The file paths runSolveCommand writes for `output` (see above): BASENAME.csv, BASENAME.json,
/// BASENAME_discs.csv, BASENAME_reactions.csv, BASENAME_sweep.csv.
struct CaseOutputPaths {
    std::filesystem::path csv, json, discs, reactions, sweep;
    std::vector<std::filesystem::path> all() const { return {csv, json, discs, reactions, sweep}; }
};
CaseOutputPaths caseOutputPaths(const SpineCase& c, const std::filesystem::path& output);

/// Writes every results file of `paths` (each atomically, engine/document/atomic_write.h; the
/// directory is created). Returns false after printing "cannot write FILE..." to `err`.
bool writeCaseResults(const SpineCase& c, const CaseOutcome& outcome, const CaseOutputPaths& paths,
                      std::ostream& err);

/// Writes `text` to `path` atomically (engine/document/atomic_write.h; the directory is created).
/// Returns false after printing "cannot write FILE..." to `err`.
bool writeCaseFile(const std::filesystem::path& path, const std::string& text, std::ostream& err);

} // namespace spine::engine
