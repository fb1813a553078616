// A SpineLab project: the patient's spine (template + customisation), the load cases with their
// boundary conditions and loads, snapshots of the spine, recorded haptic sessions and references to
// imported offline (solid FE) results. One JSON file, format "spinelab-project" (docs/project.md).
//
// Versions: kProjectVersion is what this program writes. Older documents are migrated on load
// (ProjectLoadInfo says from what): a plain spine file ("spinelab-spine", what SpineLab saved
// before projects existed) opens as a project with that spine and the shipped load cases. A file of
// a newer version, a truncated file or a field of the wrong type is refused with a ProjectFileError
// naming the file and the field; the file on disk is never touched by a failed load.
#pragma once

#include "engine/anatomy/measures.h"
#include "engine/anatomy/spine_spec.h"
#include "engine/cases/spine_case.h"
#include "engine/io/radiograph_study.h"
#include "engine/io/scanned_surface.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace spine::engine {

/// A project file that cannot be read or written; what() names the file and the field
/// (e.g. "knee.slproj: cases[1].loads[0].force_N: expected an array of 3 numbers").
class ProjectFileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

inline constexpr int kProjectVersion = 1;

/// A named copy of the spine at one moment (e.g. "before correction").
struct ProjectSnapshot {
    std::string name;
    std::string created; ///< ISO 8601 UTC, e.g. "2026-12-13T21:40:00Z"
    SpineSpec spine;
};

/// A recorded interaction session (haptic or mouse), stored beside the project.
struct RecordedSession {
    std::string name;
    std::string recorded;       ///< ISO 8601 UTC
    std::filesystem::path file; ///< relative to the project file's directory when possible
};

/// An imported offline result (e.g. a CalculiX .frd of the solid model).
struct OfflineResultRef {
    std::string name;
    std::string caseName;       ///< the load case it belongs to (may be empty)
    std::string imported;       ///< ISO 8601 UTC
    std::filesystem::path file; ///< relative to the project file's directory when possible
};

struct Project {
    SpineSpec spine;
    /// Load cases. A case's own `spine`, `file` and `origin` are not stored in the project: the
    /// project's spine is used (see caseForSolve).
    std::vector<SpineCase> cases;
    int activeCase = 0; ///< index into cases (0 when there is none)
    std::vector<ProjectSnapshot> snapshots;
    std::vector<RecordedSession> sessions;
    std::vector<OfflineResultRef> offlineResults;
    /// The patient's AP and lateral radiographs with their calibration and marks (image paths as
    /// the user chose them).
    RadiographStudy radiographs;
    /// Side-bending Cobb angles (rad) for the Lenke classification, when measured.
    BendingCobbs bending;
    /// Levels shown with a scanned surface instead of their template mesh (at most one per level;
    /// the files are referenced, not copied: loadScannedSurface re-reads them).
    std::vector<ScannedSurfaceRef> scannedSurfaces;
    /// The material parameters every solve of this project uses (saved with it, with the names and
    /// fingerprints of the data files they were read from): a result is reproducible from the
    /// project alone. A new project, and a project saved without them, takes the data files'.
    SpineFeParameters feParameters;
};

/// The scanned surface reference of `level`, or nullptr.
const ScannedSurfaceRef* findScannedSurface(const Project& project, const std::string& level);

/// How a document was read.
struct ProjectLoadInfo {
    int fileVersion = kProjectVersion; ///< version found in the file (0: a spine file)
    bool migrated = false;             ///< read from an older schema; saving writes the new one
    std::string migratedFrom;          ///< e.g. "spinelab-spine version 1"; empty if not migrated
    /// The file held no material parameters: the data files' were taken (saving writes them).
    bool parametersFromDataFiles = false;
};

/// A new project on the default template with the shipped load cases (defaultLoadCases()).
/// Throws DataError if the template data cannot be read.
Project defaultProject();

/// The load cases shipped with SpineLab (resources/cases): the chapter's "40 N
/// posterior-anterior on T1, pelvis fixed", "prone: downward press on T12, pelvis fixed, T1
/// constrained horizontally" and the force sweep "increasing forward force on T1" (Fig. 22).
std::vector<SpineCase> defaultLoadCases();

/// The project as a JSON document (every value; SI quantities written so that they read back
/// bit-exact; the spine, cases and radiographs as their own formats write them).
nlohmann::ordered_json projectJson(const Project& project);

/// projectJson as text (indent 2, a final newline): the bytes saveProject writes.
std::string projectToJson(const Project& project);

/// The same document: every value projectToJson writes is equal (cases compared by
/// caseDifferences, without their own spine, which the project's replaces; the radiographs only
/// when either study is not empty).
bool operator==(const Project& a, const Project& b);
bool operator==(const ProjectSnapshot& a, const ProjectSnapshot& b);
bool operator==(const RecordedSession& a, const RecordedSession& b);
bool operator==(const OfflineResultRef& a, const OfflineResultRef& b);

/// Reads a project (or an older document, migrated) from JSON text. `origin` names the file in
/// messages; `baseDir` resolves relative paths. Throws ProjectFileError.
Project projectFromJson(const std::string& text, const std::string& origin,
                        const std::filesystem::path& baseDir, ProjectLoadInfo* info = nullptr);

/// Reads a project file. Throws ProjectFileError (never modifies the file).
Project loadProject(const std::filesystem::path& file, ProjectLoadInfo* info = nullptr);

/// Writes atomically (engine/document/atomic_write.h: a unique temporary in the same directory,
/// then rename): an existing file is replaced only once the new one is complete. Throws
/// ProjectFileError.
void saveProject(const std::filesystem::path& file, const Project& project);

/// The case `index` ready to solve: the project's spine and material parameters, origin
/// "<project name>: cases[i]".
/// Throws ProjectFileError if index is out of range.
SpineCase caseForSolve(const Project& project, int index,
                       const std::string& projectName = "project");

/// Index of the case called `name` (exact match), or of the 1-based number given as text; nullopt
/// if none.
std::optional<int> findCase(const Project& project, const std::string& nameOrNumber);

/// Where the shipped load cases are: $SPINELAB_CASES_DIR if set, else the "cases" directory beside
/// the data directory (resources/cases in the source tree, share/spinelab/cases installed), else
/// the installed or the source tree's cases. Throws DataError if none holds them.
std::filesystem::path defaultCasesDirectory();

/// A file name stem for a case's results: its output basename, else its name reduced to letters,
/// digits, '-' and '_' (e.g. "t1_40_n_posterior-anterior"), else "case<number>".
std::string caseResultsBasename(const SpineCase& c, int index);

/// The current time as ISO 8601 UTC ("2026-12-13T21:40:00Z"), for snapshots and sessions.
std::string utcTimestamp();

/// `file` of a session or offline result resolved against the project file's directory.
std::filesystem::path resolveProjectPath(const std::filesystem::path& projectFile,
                                         const std::filesystem::path& file);

} // namespace spine::engine
