#include "engine/project/project.h"

#include "engine/anatomy/csv_table.h"
#include "engine/anatomy/spec_json.h"
#include "engine/anatomy/template_data.h"
#include "engine/document/atomic_write.h"
#include "engine/document/document_reader.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <initializer_list>
#include <sstream>

namespace spine::engine {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using OJson = nlohmann::ordered_json;

constexpr const char* kFormat = "spinelab-project";

[[noreturn]] void raiseProjectError(const std::string& message) {
    throw ProjectFileError(message);
}

/// The project reader: a document reader with the project's own typed getters.
class ProjectReader : public DocumentReader {
public:
    explicit ProjectReader(std::string origin)
        : DocumentReader(std::move(origin), "", raiseProjectError) {}

    std::string optionalString(const Json& obj, const char* key, const std::string& field) const {
        return obj.contains(key) ? string(obj[key], field + "." + key) : std::string();
    }
    std::string requiredString(const Json& obj, const char* key, const std::string& field) const {
        if (!obj.contains(key)) {
            fail(field + "." + key, "missing");
        }
        return string(obj[key], field + "." + key);
    }
    const Json& array(const Json& obj, const char* key) const {
        const Json& a = obj[key];
        if (!a.is_array()) {
            fail(key, "expected an array");
        }
        return a;
    }
    int integer(const Json& j, const std::string& field) const {
        if (!j.is_number() || !std::isfinite(j.get<double>()) ||
            j.get<double>() != std::floor(j.get<double>()) || std::abs(j.get<double>()) > 1e9) {
            fail(field, "expected an integer");
        }
        return static_cast<int>(j.get<double>());
    }
    SpineSpec spine(const Json& j, const std::string& field, const SpineSpec& base) const {
        if (!j.is_object()) {
            fail(field, "expected an object (a spine JSON document, \"format\": "
                        "\"spinelab-spine\")");
        }
        try {
            return specFromDocument(j, base, origin() + ": " + field);
        } catch (const SpecFileError& e) {
            throw ProjectFileError(e.what());
        }
    }
};

std::string item(const char* field, std::size_t i) {
    return std::string(field) + "[" + std::to_string(i) + "]";
}

SpineSpec templateSpec(const std::string& origin) {
    try {
        return defaultSpineSpec();
    } catch (const std::exception& e) {
        throw ProjectFileError(origin + ": the default spine template cannot be read: " + e.what());
    }
}

OJson spineJson(const SpineSpec& s) {
    return specJson(s);
}

OJson scannedSurfaceJson(const ScannedSurfaceRef& ref) {
    OJson rotation = OJson::array();
    for (int row = 0; row < 3; ++row) {
        for (int col = 0; col < 3; ++col) {
            rotation.push_back(ref.fileToLevel.rotation(row, col));
        }
    }
    const Eigen::Vector3d& t = ref.fileToLevel.translation;
    OJson place = {{"rotation", rotation},
                   {"translation_m", OJson::array({t.x(), t.y(), t.z()})},
                   {"scale", ref.fileToLevel.scale}};
    return {{"level", ref.level},
            {"file", ref.file.generic_string()},
            {"units", unitsName(ref.units)},
            {"repaired", ref.repaired},
            {"file_to_level", place},
            {"file_bytes", ref.fileBytes},
            {"content_fnv1a64", hashToHex(ref.contentHash)},
            {"imported", ref.imported}};
}

std::vector<double> finiteNumbers(const ProjectReader& r, const Json& j, const std::string& field,
                                  std::size_t n) {
    if (!j.is_array() || j.size() != n) {
        r.fail(field, "expected an array of " + std::to_string(n) + " numbers");
    }
    std::vector<double> out;
    for (const Json& x : j) {
        if (!x.is_number() || !std::isfinite(x.get<double>())) {
            r.fail(field, "expected an array of " + std::to_string(n) + " finite numbers");
        }
        out.push_back(x.get<double>());
    }
    return out;
}

ScannedSurfaceRef readScannedSurface(const ProjectReader& r, const Json& j, const std::string& f) {
    r.allowKeys(j, f,
                {"level", "file", "units", "repaired", "file_to_level", "file_bytes",
                 "content_fnv1a64", "imported"});
    ScannedSurfaceRef ref;
    ref.level = r.requiredString(j, "level", f);
    ref.file = r.requiredString(j, "file", f);
    if (ref.file.empty()) {
        r.fail(f + ".file", "empty");
    }
    const std::string units = r.requiredString(j, "units", f);
    const std::optional<MeshUnits> u = meshUnitsFromName(units);
    if (!u) {
        r.fail(f + ".units",
               "expected metres, millimetres, centimetres or inches, got \"" + units + "\"");
    }
    ref.units = *u;
    if (j.contains("repaired")) {
        if (!j["repaired"].is_boolean()) {
            r.fail(f + ".repaired", "expected true or false");
        }
        ref.repaired = j["repaired"].get<bool>();
    }
    if (!j.contains("file_to_level")) {
        r.fail(f + ".file_to_level", "missing");
    }
    const Json& place = j["file_to_level"];
    const std::string pf = f + ".file_to_level";
    r.allowKeys(place, pf, {"rotation", "translation_m", "scale"});
    if (!place.contains("rotation") || !place.contains("translation_m")) {
        r.fail(pf, "expected \"rotation\" (9 numbers, row by row) and \"translation_m\"");
    }
    const std::vector<double> rot = finiteNumbers(r, place["rotation"], pf + ".rotation", 9);
    for (int k = 0; k < 9; ++k) {
        ref.fileToLevel.rotation(k / 3, k % 3) = rot[static_cast<std::size_t>(k)];
    }
    const Eigen::Matrix3d& R = ref.fileToLevel.rotation;
    if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-9 || R.determinant() < 0) {
        r.fail(pf + ".rotation", "not a rotation (orthonormal, determinant +1)");
    }
    const std::vector<double> t =
        finiteNumbers(r, place["translation_m"], pf + ".translation_m", 3);
    ref.fileToLevel.translation = Eigen::Vector3d(t[0], t[1], t[2]);
    if (place.contains("scale")) {
        const Json& sc = place["scale"];
        if (!sc.is_number() || !std::isfinite(sc.get<double>()) || sc.get<double>() <= 0) {
            r.fail(pf + ".scale", "expected a positive number");
        }
        ref.fileToLevel.scale = sc.get<double>();
    }
    if (!j.contains("file_bytes") || !j["file_bytes"].is_number_unsigned()) {
        r.fail(f + ".file_bytes", "expected the file's size in bytes");
    }
    ref.fileBytes = j["file_bytes"].get<std::uint64_t>();
    const auto hash = hashFromHex(r.requiredString(j, "content_fnv1a64", f));
    if (!hash) {
        r.fail(f + ".content_fnv1a64", "expected 16 lower-case hexadecimal digits");
    }
    ref.contentHash = *hash;
    ref.imported = r.optionalString(j, "imported", f);
    return ref;
}

} // namespace

fs::path defaultCasesDirectory() {
    if (const char* env = std::getenv("SPINELAB_CASES_DIR"); env != nullptr && *env != 0) {
        const fs::path p(env);
        if (!fs::is_directory(p)) {
            throw DataError("SPINELAB_CASES_DIR=" + p.string() + " is not a directory");
        }
        return p;
    }
    const fs::path data = defaultDataDirectory();
    // resources/data -> resources/cases; <prefix>/share/spinelab/data -> .../spinelab/cases
    // (packaging/CMakeLists.txt installs both side by side); then the installed and source trees.
    const fs::path beside = data.lexically_normal().parent_path() / "cases";
    std::error_code ec;
    for (const fs::path& p :
         {beside, fs::path(SPINELAB_INSTALLED_CASES_DIR), fs::path(SPINELAB_SOURCE_CASES_DIR)}) {
        if (fs::is_regular_file(p / "t1_40N_pa.json", ec)) {
            return p;
        }
    }
    throw DataError("the shipped load cases were not found (looked in " + beside.string() + ", " +
                    SPINELAB_INSTALLED_CASES_DIR + " and " + SPINELAB_SOURCE_CASES_DIR +
                    "); set SPINELAB_CASES_DIR");
}

std::vector<SpineCase> defaultLoadCases() {
    const fs::path dir = defaultCasesDirectory();
    std::vector<SpineCase> cases;
    for (const char* name : {"t1_40N_pa.json", "prone_t12_press.json", "t1_forward_sweep.json"}) {
        const fs::path file = dir / name;
        std::error_code ec;
        if (!fs::is_regular_file(file, ec)) {
            throw DataError("the shipped load case " + file.string() + " is missing");
        }
        SpineCase c;
        try {
            c = loadSpineCase(file);
        } catch (const CaseFileError& e) {
            throw DataError(std::string("the shipped load case cannot be read: ") + e.what());
        }
        c.file.clear();
        c.origin.clear();
        renumberCaseFields(c);
        cases.push_back(std::move(c));
    }
    return cases;
}

Project defaultProject() {
    Project p;
    p.spine = defaultSpineSpec();
    p.cases = defaultLoadCases();
    for (SpineCase& c : p.cases) {
        c.spine = p.spine;
    }
    p.feParameters = SpineFeParameters::loadDefault();
    return p;
}

nlohmann::ordered_json projectJson(const Project& project) {
    OJson j;
    j["format"] = kFormat;
    j["version"] = kProjectVersion;
    j["spine"] = spineJson(project.spine);
    OJson cases = OJson::array();
    for (const SpineCase& c : project.cases) {
        cases.push_back(caseJson(c, CaseJsonForm::InProject));
    }
    j["cases"] = cases;
    j["active_case"] = project.activeCase;
    OJson snaps = OJson::array();
    for (const ProjectSnapshot& s : project.snapshots) {
        snaps.push_back({{"name", s.name}, {"created", s.created}, {"spine", spineJson(s.spine)}});
    }
    j["snapshots"] = snaps;
    OJson sessions = OJson::array();
    for (const RecordedSession& s : project.sessions) {
        sessions.push_back(
            {{"name", s.name}, {"recorded", s.recorded}, {"file", s.file.generic_string()}});
    }
    j["sessions"] = sessions;
    OJson results = OJson::array();
    for (const OfflineResultRef& r : project.offlineResults) {
        results.push_back({{"name", r.name},
                           {"case", r.caseName},
                           {"imported", r.imported},
                           {"file", r.file.generic_string()}});
    }
    j["offline_results"] = results;
    if (!project.radiographs.empty()) {
        j["radiographs"] = radiographStudyJson(project.radiographs);
    }
    OJson bending = OJson::object();
    const auto putBending = [&](const char* key, const std::optional<double>& v) {
        if (v) {
            bending[key] = *v;
        }
    };
    putBending("proximal_thoracic", project.bending.proximalThoracic);
    putBending("main_thoracic", project.bending.mainThoracic);
    putBending("thoracolumbar_lumbar", project.bending.thoracolumbarLumbar);
    if (!bending.empty()) {
        j["side_bending_cobb_rad"] = bending;
    }
    if (!project.scannedSurfaces.empty()) {
        OJson scans = OJson::array();
        for (const ScannedSurfaceRef& ref : project.scannedSurfaces) {
            scans.push_back(scannedSurfaceJson(ref));
        }
        j["scanned_surfaces"] = scans;
    }
    j["fe_parameters"] = feParametersJson(project.feParameters);
    return j;
}

std::string projectToJson(const Project& project) {
    return projectJson(project).dump(2) + "\n";
}

Project projectFromJson(const std::string& text, const std::string& origin, const fs::path& baseDir,
                        ProjectLoadInfo* info) {
    (void)baseDir; // paths are kept as written (relative to the project file); see
                   // resolveProjectPath
    const ProjectReader r(origin);
    Json j;
    try {
        j = parseJson(text);
    } catch (const JsonSyntaxError& e) {
        throw ProjectFileError(origin +
                               ": not valid JSON (the file is truncated or corrupt): " + e.what());
    }
    if (!j.is_object()) {
        throw ProjectFileError(origin + ": expected a JSON object (a SpineLab project)");
    }
    const std::string format =
        j.contains("format") && j["format"].is_string() ? j["format"].get<std::string>() : "";
    ProjectLoadInfo local;
    ProjectLoadInfo& in = info != nullptr ? *info : local;
    in = ProjectLoadInfo{};
    if (format == "spinelab-spine") {
        // A spine file (what SpineLab saved before projects): the spine with the shipped cases.
        int v = 1;
        if (j.contains("version") && j["version"].is_number()) {
            v = static_cast<int>(j["version"].get<double>());
        }
        Project p;
        try {
            p.spine = specFromDocument(j, templateSpec(origin), origin);
        } catch (const SpecFileError& e) {
            throw ProjectFileError(e.what());
        }
        try {
            p.cases = defaultLoadCases();
        } catch (const std::exception& e) {
            throw ProjectFileError(origin + ": opening a spine file as a project: " + e.what());
        }
        for (SpineCase& c : p.cases) {
            c.spine = p.spine;
        }
        in.fileVersion = 0;
        in.migrated = true;
        in.migratedFrom = "spinelab-spine version " + std::to_string(v);
        return p;
    }
    if (format != kFormat) {
        r.fail("format", "missing or not \"spinelab-project\" (nor \"spinelab-spine\"); this is "
                         "not a SpineLab project");
    }
    if (!j.contains("version")) {
        r.fail("version", "missing");
    }
    const int version = r.integer(j["version"], "version");
    if (version < 1) {
        r.fail("version", "expected 1 or more, got " + std::to_string(version));
    }
    if (version > kProjectVersion) {
        r.fail("version", "this file was written by a newer SpineLab (project version " +
                              std::to_string(version) + ", this program reads up to " +
                              std::to_string(kProjectVersion) + ")");
    }
    r.allowKeys(j, "",
                {"format", "version", "spine", "cases", "active_case", "snapshots", "sessions",
                 "offline_results", "radiographs", "side_bending_cobb_rad", "scanned_surfaces",
                 "fe_parameters"});
    const SpineSpec base = templateSpec(origin);
    Project p;
    if (!j.contains("spine")) {
        r.fail("spine", "missing");
    }
    p.spine = r.spine(j["spine"], "spine", base);
    if (j.contains("cases")) {
        const Json& cases = r.array(j, "cases");
        for (std::size_t i = 0; i < cases.size(); ++i) {
            const std::string f = item("cases", i);
            if (!cases[i].is_object()) {
                r.fail(f, "expected an object (a load case)");
            }
            try {
                p.cases.push_back(parseProjectCaseDocument(cases[i], origin, f, p.spine));
            } catch (const CaseFileError& e) {
                throw ProjectFileError(e.what());
            }
            p.cases.back().origin.clear();
        }
    }
    if (j.contains("active_case")) {
        p.activeCase = r.integer(j["active_case"], "active_case");
        const int hi = std::max(0, static_cast<int>(p.cases.size()) - 1);
        if (p.activeCase < 0 || p.activeCase > hi) {
            r.fail("active_case", "expected an index in [0, " + std::to_string(hi) + "], got " +
                                      std::to_string(p.activeCase));
        }
    }
    if (j.contains("snapshots")) {
        const Json& a = r.array(j, "snapshots");
        for (std::size_t i = 0; i < a.size(); ++i) {
            const std::string f = item("snapshots", i);
            r.allowKeys(a[i], f, {"name", "created", "spine"});
            ProjectSnapshot s;
            s.name = r.requiredString(a[i], "name", f);
            s.created = r.optionalString(a[i], "created", f);
            if (!a[i].contains("spine")) {
                r.fail(f + ".spine", "missing");
            }
            s.spine = r.spine(a[i]["spine"], f + ".spine", base);
            p.snapshots.push_back(std::move(s));
        }
    }
    if (j.contains("sessions")) {
        const Json& a = r.array(j, "sessions");
        for (std::size_t i = 0; i < a.size(); ++i) {
            const std::string f = item("sessions", i);
            r.allowKeys(a[i], f, {"name", "recorded", "file"});
            RecordedSession s;
            s.name = r.requiredString(a[i], "name", f);
            s.recorded = r.optionalString(a[i], "recorded", f);
            s.file = r.requiredString(a[i], "file", f);
            p.sessions.push_back(std::move(s));
        }
    }
    if (j.contains("offline_results")) {
        const Json& a = r.array(j, "offline_results");
        for (std::size_t i = 0; i < a.size(); ++i) {
            const std::string f = item("offline_results", i);
            r.allowKeys(a[i], f, {"name", "case", "imported", "file"});
            OfflineResultRef o;
            o.name = r.requiredString(a[i], "name", f);
            o.caseName = r.optionalString(a[i], "case", f);
            o.imported = r.optionalString(a[i], "imported", f);
            o.file = r.requiredString(a[i], "file", f);
            p.offlineResults.push_back(std::move(o));
        }
    }
    if (j.contains("radiographs")) {
        try {
            p.radiographs = radiographStudyFromDocument(j["radiographs"], origin + ": radiographs");
        } catch (const StudyFileError& e) {
            throw ProjectFileError(e.what());
        }
    }
    if (j.contains("side_bending_cobb_rad")) {
        const Json& b = j["side_bending_cobb_rad"];
        r.allowKeys(b, "side_bending_cobb_rad",
                    {"proximal_thoracic", "main_thoracic", "thoracolumbar_lumbar"});
        const auto getBending = [&](const char* key, std::optional<double>& v) {
            if (!b.contains(key)) {
                return;
            }
            const std::string f = std::string("side_bending_cobb_rad.") + key;
            if (!b[key].is_number()) {
                r.fail(f, "expected a number (radians)");
            }
            const double x = b[key].get<double>();
            if (!std::isfinite(x) || x < 0 || x > 3.2) {
                r.fail(f, "expected an angle between 0 and pi radians");
            }
            v = x;
        };
        getBending("proximal_thoracic", p.bending.proximalThoracic);
        getBending("main_thoracic", p.bending.mainThoracic);
        getBending("thoracolumbar_lumbar", p.bending.thoracolumbarLumbar);
    }
    if (j.contains("scanned_surfaces")) {
        const Json& a = r.array(j, "scanned_surfaces");
        for (std::size_t i = 0; i < a.size(); ++i) {
            ScannedSurfaceRef ref = readScannedSurface(r, a[i], item("scanned_surfaces", i));
            if (p.spine.indexOf(ref.level) < 0) {
                r.fail(item("scanned_surfaces", i) + ".level",
                       "\"" + ref.level + "\" is not a level of this spine");
            }
            if (findScannedSurface(p, ref.level) != nullptr) {
                r.fail(item("scanned_surfaces", i) + ".level",
                       ref.level + " has two scanned surfaces (at most one per level)");
            }
            p.scannedSurfaces.push_back(std::move(ref));
        }
    }
    if (j.contains("fe_parameters")) {
        try {
            p.feParameters = feParametersFromDocument(j["fe_parameters"], origin, "fe_parameters.");
        } catch (const FeParametersError& e) {
            throw ProjectFileError(e.what());
        }
    } else {
        try {
            p.feParameters = SpineFeParameters::loadDefault();
        } catch (const std::exception& e) {
            throw ProjectFileError(origin +
                                   ": the project holds no material parameters and the "
                                   "data files' cannot be read: " +
                                   e.what());
        }
        in.parametersFromDataFiles = true;
    }
    in.fileVersion = version;
    return p;
}

const ScannedSurfaceRef* findScannedSurface(const Project& project, const std::string& level) {
    for (const ScannedSurfaceRef& ref : project.scannedSurfaces) {
        if (ref.level == level) {
            return &ref;
        }
    }
    return nullptr;
}

Project loadProject(const fs::path& file, ProjectLoadInfo* info) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        throw ProjectFileError(file.string() + ": cannot open the project file");
    }
    std::ostringstream s;
    s << in.rdbuf();
    if (in.bad()) {
        throw ProjectFileError(file.string() + ": cannot read the project file");
    }
    return projectFromJson(s.str(), file.filename().string(), file.parent_path(), info);
}

void saveProject(const fs::path& file, const Project& project) {
    const std::string text = projectToJson(project);
    // Never write a document that would not open again.
    try {
        projectFromJson(text, file.filename().string(), file.parent_path());
    } catch (const ProjectFileError& e) {
        throw ProjectFileError("cannot save " + file.string() +
                               ": the project would not read back: " + e.what());
    }
    try {
        writeFileAtomically(file, text);
    } catch (const AtomicWriteError& e) {
        const std::string tmp = e.temporary().string();
        switch (e.stage()) {
        case AtomicWriteError::Stage::Create:
            throw ProjectFileError("cannot save " + file.string() + ": cannot create " + tmp);
        case AtomicWriteError::Stage::Write:
            throw ProjectFileError("cannot save " + file.string() + ": writing " + tmp +
                                   " failed (disk full?)");
        case AtomicWriteError::Stage::Replace:
            break;
        }
        throw ProjectFileError("cannot save " + file.string() + ": " + e.reason());
    }
}

bool operator==(const ProjectSnapshot& a, const ProjectSnapshot& b) {
    return a.name == b.name && a.created == b.created && a.spine == b.spine;
}

bool operator==(const RecordedSession& a, const RecordedSession& b) {
    return a.name == b.name && a.recorded == b.recorded &&
           a.file.generic_string() == b.file.generic_string();
}

bool operator==(const OfflineResultRef& a, const OfflineResultRef& b) {
    return a.name == b.name && a.caseName == b.caseName && a.imported == b.imported &&
           a.file.generic_string() == b.file.generic_string();
}

bool operator==(const Project& a, const Project& b) {
    if (a.cases.size() != b.cases.size()) {
        return false;
    }
    for (std::size_t i = 0; i < a.cases.size(); ++i) {
        if (!caseDifferences(a.cases[i], b.cases[i]).empty()) {
            return false;
        }
    }
    const bool sameStudy =
        a.radiographs.empty() && b.radiographs.empty() ? true : a.radiographs == b.radiographs;
    return a.spine == b.spine && a.activeCase == b.activeCase && a.snapshots == b.snapshots &&
           a.sessions == b.sessions && a.offlineResults == b.offlineResults && sameStudy &&
           a.bending.proximalThoracic == b.bending.proximalThoracic &&
           a.bending.mainThoracic == b.bending.mainThoracic &&
           a.bending.thoracolumbarLumbar == b.bending.thoracolumbarLumbar &&
           a.scannedSurfaces == b.scannedSurfaces && a.feParameters == b.feParameters;
}

std::string caseResultsBasename(const SpineCase& c, int index) {
    if (!c.outputBasename.empty()) {
        return c.outputBasename;
    }
    std::string s;
    for (const char ch : c.name) {
        const auto u = static_cast<unsigned char>(ch);
        if (std::isalnum(u) != 0 || ch == '-' || ch == '_') {
            s += static_cast<char>(std::tolower(u));
        } else if (!s.empty() && s.back() != '_') {
            s += '_';
        }
    }
    while (!s.empty() && s.back() == '_') {
        s.pop_back();
    }
    return s.empty() ? "case" + std::to_string(index + 1) : s;
}

SpineCase caseForSolve(const Project& project, int index, const std::string& projectName) {
    if (index < 0 || index >= static_cast<int>(project.cases.size())) {
        throw ProjectFileError(projectName + ": cases[" + std::to_string(index) +
                               "]: no such load case (the project has " +
                               std::to_string(project.cases.size()) + ")");
    }
    SpineCase c = project.cases[static_cast<std::size_t>(index)];
    c.spine = project.spine;
    if (!project.feParameters.discs.empty()) {
        c.parameters = project.feParameters;
    }
    c.origin = projectName + ": cases[" + std::to_string(index) + "]";
    c.file.clear();
    renumberCaseFields(c);
    c.outputBasename = caseResultsBasename(c, index);
    return c;
}

std::optional<int> findCase(const Project& project, const std::string& nameOrNumber) {
    for (std::size_t i = 0; i < project.cases.size(); ++i) {
        if (project.cases[i].name == nameOrNumber) {
            return static_cast<int>(i);
        }
    }
    if (nameOrNumber.empty() || nameOrNumber.size() > 9 ||
        nameOrNumber.find_first_not_of("0123456789") != std::string::npos) {
        return std::nullopt;
    }
    const int n = std::stoi(nameOrNumber);
    if (n >= 1 && n <= static_cast<int>(project.cases.size())) {
        return n - 1;
    }
    return std::nullopt;
}

std::string utcTimestamp() {
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm tm{};
    gmtime_r(&now, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buf;
}

fs::path resolveProjectPath(const fs::path& projectFile, const fs::path& file) {
    return file.is_absolute() ? file : projectFile.parent_path() / file;
}

} // namespace spine::engine
