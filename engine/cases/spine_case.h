// A spine load case read from a case JSON file (format "spinelab-case", docs/fe.md): the spine (the
// default template, a spine JSON file and/or inline overrides), the beam model options, the
// analysis (static or dynamic, implicit/explicit), boundary conditions, loads and output options.
// Values in the file carry their unit in the key (mm, deg, N, N m, s); a SpineCase holds SI.
#pragma once

#include "engine/anatomy/spine_spec.h"
#include "engine/cases/spine_fe_model.h"
#include "engine/cases/spine_fe_results.h"
#include "engine/fe/fe_solve_report.h"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <array>
#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace spine::engine {

/// A case file that cannot be used; what() names the file and the offending field
/// (e.g. "t1.json: loads[0].force_N: expected an array of 3 numbers").
class CaseFileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

inline constexpr int kCaseJsonVersion = 1;

enum class CaseAnalysis { Static, Implicit, Explicit };

/// DOF names in the order of CaseConstraint::fixed: "x", "y", "z", "rx", "ry", "rz" (dof 0..5).
const char* caseDofName(int dof);

/// DOFs of a vertebra fixed to prescribed values (SI: m, rad; world axes).
struct CaseConstraint {
    std::string field; ///< "boundary_conditions[i]", for messages
    std::string level;
    std::array<bool, 6> fixed{};
    std::array<double, 6> value{};
};

struct CaseLoad {
    enum class Kind { Force, Moment, FollowerLoad };
    std::string field; ///< "loads[i]", for messages
    Kind kind = Kind::Force;
    std::string level;                                ///< force/moment: the vertebra
    char point = 0;                                   ///< 'A'..'E', or 0 for the body centre
    Eigen::Vector3d offset = Eigen::Vector3d::Zero(); ///< m, world offset from the point
    Eigen::Vector3d vector = Eigen::Vector3d::Zero(); ///< N or N m (world, reference config)
    bool follower = false;                            ///< force/moment fixed in the vertebra frame
    std::string from, to;                             ///< follower load: cranial and caudal level
    double magnitude = 0;                             ///< follower load: compression (N)
};

struct SpineCase {
    std::filesystem::path file; ///< where it was read from (empty: from text)
    std::string origin;         ///< names the case in messages (the file name)
    std::string name;
    std::string description;
    SpineSpec spine;
    SpineFeOptions model;

    CaseAnalysis analysis = CaseAnalysis::Static;
    int loadSteps = 10;      ///< static: equal load increments, one output frame each
    int maxIterations = 30;  ///< Newton iterations per increment / time step
    double tolerance = 1e-8; ///< residual / reference force
    double dt = 1e-3;        ///< s; explicit: 0 = 0.9 x the stable step estimate
    double duration = 0.1;   ///< s
    double rampTime = 0;     ///< s, loads ramp linearly from 0 to 1 (0: applied at once)
    double hhtAlpha = 0;     ///< implicit HHT alpha in [-1/3, 0]
    double rayleighAlpha = 0;
    double rayleighBeta = 0;
    int outputFrames = 10; ///< dynamic: frames written (plus the initial one)

    std::vector<CaseConstraint> constraints;
    std::vector<CaseLoad> loads;
    Eigen::Vector3d gravity = Eigen::Vector3d::Zero(); ///< m/s^2

    std::string outputBasename; ///< results file stem (default: the case file stem)

    /// The material parameters its solve uses: a project's set (caseForSolve), or nullopt for the
    /// defaults read from the data files (SpineFeParameters::loadDefault()), as for a case file.
    std::optional<SpineFeParameters> parameters;
};

/// The parameters a solve of `c` uses (see SpineCase::parameters).
SpineFeParameters caseParameters(const SpineCase& c);

/// Parses case JSON text. `origin` names the file in messages; `baseDir` resolves relative paths
/// (the spine file). Throws CaseFileError naming the field.
SpineCase parseSpineCase(const std::string& text, const std::string& origin,
                         const std::filesystem::path& baseDir);

/// Reads a case file. Throws CaseFileError.
SpineCase loadSpineCase(const std::filesystem::path& file);

/// How caseToJson writes a case.
enum class CaseJsonForm {
    /// A case file: "format", "version" and the spine inline ("spine": {"overrides": <the whole
    /// spine JSON document>}); only the analysis keys of the case's analysis type are written.
    File,
    /// A case object inside a project (engine/project): no "format", "version" or "spine" (the
    /// project's spine is used); the analysis keys of both types are written, so switching the
    /// type loses nothing.
    InProject,
};

/// Every field of the case as a JSON document, so that parsing it gives the same case back: for
/// CaseJsonForm::File parseSpineCase(caseToJson(c), ...) and for CaseJsonForm::InProject
/// parseProjectCase(caseJson(c, InProject), ...) reproduce every value bit for bit (the cases
/// compare equal). Values shown in mm or degrees follow the exact-decimal rule of
/// engine/document/exact_decimal.h (the shortest decimal whose conversion v * 1e-3, v * pi/180
/// gives the SI value back exactly, else the exact SI value beside it under the key with the
/// suffix "_si", e.g. "x_mm": 1.2, "x_mm_si": 0.0012; "offset_mm_si": [...]). Not written:
/// `file`, `origin`, and the `field` labels (positional, recomputed on reading); fields not used
/// by a load's kind; values of DOFs that are not fixed.
nlohmann::ordered_json caseJson(const SpineCase& c, CaseJsonForm form = CaseJsonForm::File);

/// caseJson as text (indent 2, no final newline).
std::string caseToJson(const SpineCase& c, CaseJsonForm form = CaseJsonForm::File);

/// Parses one case object of a project (written by caseToJson(c, CaseJsonForm::InProject)).
/// Messages read "<origin>: <fieldPrefix><field>: ..." (e.g. "knee.slproj: cases[2].loads[0].
/// force_N: expected an array of 3 numbers"). The case gets `spine` and `origin`. Structure and
/// types are checked as in case files; the semantic checks that validateCase reports (a
/// prescribed rotation without all three rotations fixed, dt_s > duration_s, analysis keys of
/// the other analysis type, an empty "fixed" list) are accepted here so that a project with an
/// unfinished case still opens. Throws CaseFileError.
SpineCase parseProjectCase(const std::string& objectText, const std::string& origin,
                           const std::string& fieldPrefix, const SpineSpec& spine);

/// parseProjectCase of a parsed case object.
SpineCase parseProjectCaseDocument(const nlohmann::json& object, const std::string& origin,
                                   const std::string& fieldPrefix, const SpineSpec& spine);

/// The fields in which two cases differ (empty: the same case), e.g. {"loads[0].vector",
/// "analysis.dt"}. Ignores `file`, `origin` and the `field` labels; compares `spine` only if
/// compareSpine.
std::vector<std::string> caseDifferences(const SpineCase& a, const SpineCase& b,
                                         bool compareSpine = false);

/// The same case (caseDifferences(a, b, true) is empty): every value the case file holds.
bool operator==(const SpineCase& a, const SpineCase& b);

/// Gives every constraint and load its positional `field` label ("boundary_conditions[i]",
/// "loads[i]"), as parsing does.
void renumberCaseFields(SpineCase& c);

/// The resultant of the case's force loads (N, world; moments and follower loads excluded): the
/// force of a sweep frame is loadScale x |resultant|.
Eigen::Vector3d caseForceResultant(const SpineCase& c);

/// The spine beam model of a case with its boundary conditions, loads, gravity and damping.
/// `anatomy`: the case's spine already built (buildSpine(c.spine)); nullptr: built here.
/// Throws CaseFileError naming the field (an unknown level, an under-constrained model, ...).
SpineFeModel buildCaseModel(const SpineCase& c, const SpineAnatomy* anatomy = nullptr);

/// One output frame: results at a time / load scale.
struct CaseFrame {
    int step = 0;
    double time = 0;      ///< s (static: 0)
    double loadScale = 0; ///< 0..1
    SpineResults results;
};

struct CaseOutcome {
    SpineFeModel spine;
    FeSolveReport report; ///< totals; failure message if any
    std::vector<CaseFrame> frames;
    double dtUsed = 0; ///< s (dynamic)
};

/// Builds and solves the case (allocates; not for the real-time thread). Throws CaseFileError for
/// a bad case; a solver failure is reported in outcome.report (frames up to the failure kept).
CaseOutcome solveSpineCase(const SpineCase& c);

/// Progress and cancellation of a solve running on a worker thread.
struct SolveControl {
    /// Called on the solving thread: (0, total, "building the model") before the model is built,
    /// (0, total, "solving") once it is compiled, then after load steps / time steps (static: after
    /// every load step; dynamic: at most ~200 times, and after the last step) with
    /// stage "load step k of n" / "time step k of n". total = load steps (static) or time steps
    /// (in the "building the model" report 0 if not yet known: explicit with the default dt).
    std::function<void(int done, int total, const std::string& stage)> progress;
    /// Polled between load steps / time steps; when true the solve stops with
    /// report.status = FeStatus::Cancelled, message "cancelled after step k of n", and the frames
    /// computed so far.
    const std::atomic<bool>* cancel = nullptr;
    /// The case's spine already built (buildSpine(c.spine), e.g. the workstation's document's);
    /// empty: built by the solve.
    std::shared_ptr<const SpineAnatomy> anatomy;
};

/// solveSpineCase with progress reports and cancellation (see SolveControl).
CaseOutcome solveSpineCase(const SpineCase& c, const SolveControl& control);

} // namespace spine::engine
