#include "engine/cases/spine_case.h"

#include "engine/anatomy/spec_json.h"
#include "engine/anatomy/spine_builder.h"
#include "engine/anatomy/template_data.h"
#include "engine/cases/case_rules.h"
#include "engine/document/document_reader.h"
#include "engine/document/exact_decimal.h"
#include "engine/fe/fe_explicit_integrator.h"
#include "engine/fe/fe_implicit_integrator.h"
#include "engine/fe/fe_model.h"
#include "engine/fe/fe_static_solver.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <optional>
#include <sstream>

namespace spine::engine {
namespace {

using Json = nlohmann::json;
using Eigen::Vector3d;

const char* const kDofKeys[6] = {"x", "y", "z", "rx", "ry", "rz"};
const char* const kDofValueKeys[6] = {"x_mm", "y_mm", "z_mm", "rx_deg", "ry_deg", "rz_deg"};

[[noreturn]] void raiseCaseError(const std::string& message) {
    throw CaseFileError(message);
}

/// The case reader: a document reader that also knows whether the semantic checks apply.
class Reader : public DocumentReader {
public:
    explicit Reader(std::string origin, std::string prefix = {}, bool lenient = false)
        : DocumentReader(std::move(origin), std::move(prefix), raiseCaseError), m_lenient(lenient) {
    }

    /// A project case object: semantic checks left to validateCase.
    bool lenient() const { return m_lenient; }

private:
    bool m_lenient = false;
};

std::string item(const std::string& field, std::size_t i) {
    return field + "[" + std::to_string(i) + "]";
}

void parseSpine(const Reader& r, const Json& j, const std::filesystem::path& baseDir,
                SpineCase& c) {
    c.spine = defaultSpineSpec();
    if (j.is_null()) {
        return;
    }
    r.allowKeys(j, "spine", {"file", "overrides"});
    if (j.contains("file")) {
        std::filesystem::path p = r.string(j["file"], "spine.file");
        if (p.is_relative()) {
            p = baseDir / p;
        }
        try {
            c.spine = loadSpecJson(p, c.spine);
        } catch (const std::exception& e) {
            r.fail("spine.file", e.what());
        }
    }
    if (j.contains("overrides")) {
        Json o = j["overrides"];
        if (!o.is_object()) {
            r.fail("spine.overrides", "expected an object (a spine JSON document)");
        }
        if (!o.contains("format")) {
            o["format"] = "spinelab-spine";
        }
        try {
            c.spine = specFromDocument(o, c.spine, r.origin() + ": spine.overrides");
        } catch (const std::exception& e) {
            throw CaseFileError(e.what());
        }
    }
}

void parseModel(const Reader& r, const Json& j, SpineCase& c) {
    if (j.is_null()) {
        return;
    }
    r.allowKeys(j, "model", {"top_level", "elements_per_disc", "ligaments"});
    if (j.contains("top_level")) {
        c.model.topLevel = r.string(j["top_level"], "model.top_level");
    }
    if (j.contains("elements_per_disc")) {
        c.model.elementsPerDisc =
            r.integer(j["elements_per_disc"], "model.elements_per_disc", 0, 64);
    }
    if (j.contains("ligaments")) {
        c.model.ligaments = r.boolean(j["ligaments"], "model.ligaments");
    }
}

void parseAnalysis(const Reader& r, const Json& j, SpineCase& c) {
    if (j.is_null()) {
        return;
    }
    r.allowKeys(j, "analysis",
                {"type", "integrator", "load_steps", "max_iterations", "tolerance", "dt_s",
                 "duration_s", "ramp_s", "hht_alpha", "rayleigh_alpha_per_s", "rayleigh_beta_s",
                 "output_frames"});
    const std::string type = j.contains("type") ? r.string(j["type"], "analysis.type") : "static";
    if (type == "static") {
        c.analysis = CaseAnalysis::Static;
        for (const char* k : {"integrator", "dt_s", "duration_s", "ramp_s", "hht_alpha",
                              "rayleigh_alpha_per_s", "rayleigh_beta_s", "output_frames"}) {
            if (j.contains(k) && !r.lenient()) {
                r.fail(std::string("analysis.") + k, "only for \"type\": \"dynamic\"");
            }
        }
        if (r.lenient() && j.contains("integrator")) {
            // A project keeps the dynamic settings of a static case (switching back loses
            // nothing); the integrator decides which dt default applies.
            const std::string integ = r.string(j["integrator"], "analysis.integrator");
            if (integ != "implicit" && integ != "explicit") {
                r.fail("analysis.integrator",
                       "expected \"implicit\" or \"explicit\", got \"" + integ + "\"");
            }
        }
    } else if (type == "dynamic") {
        const std::string integ = j.contains("integrator")
                                      ? r.string(j["integrator"], "analysis.integrator")
                                      : "implicit";
        if (integ == "implicit") {
            c.analysis = CaseAnalysis::Implicit;
        } else if (integ == "explicit") {
            c.analysis = CaseAnalysis::Explicit;
            c.dt = 0;
        } else {
            r.fail("analysis.integrator",
                   "expected \"implicit\" or \"explicit\", got \"" + integ + "\"");
        }
        if (j.contains("load_steps") && !r.lenient()) {
            r.fail("analysis.load_steps", "only for \"type\": \"static\" (use ramp_s)");
        }
    } else {
        r.fail("analysis.type", "expected \"static\" or \"dynamic\", got \"" + type + "\"");
    }
    if (j.contains("load_steps")) {
        c.loadSteps = r.integer(j["load_steps"], "analysis.load_steps", 1, 10000);
    }
    if (j.contains("max_iterations")) {
        c.maxIterations = r.integer(j["max_iterations"], "analysis.max_iterations", 1, 1000);
    }
    if (j.contains("tolerance")) {
        c.tolerance = r.positive(j["tolerance"], "analysis.tolerance");
    }
    if (j.contains("dt_s")) {
        if (r.lenient()) {
            c.dt = r.number(j["dt_s"], "analysis.dt_s"); // 0: explicit stable-step default
            if (c.dt < 0) {
                r.fail("analysis.dt_s", "must be >= 0");
            }
        } else {
            c.dt = r.positive(j["dt_s"], "analysis.dt_s");
        }
    }
    if (j.contains("duration_s")) {
        c.duration = r.positive(j["duration_s"], "analysis.duration_s");
    }
    if (j.contains("ramp_s")) {
        c.rampTime = r.number(j["ramp_s"], "analysis.ramp_s");
        if (c.rampTime < 0) {
            r.fail("analysis.ramp_s", "must be >= 0");
        }
    }
    if (j.contains("hht_alpha")) {
        c.hhtAlpha = r.number(j["hht_alpha"], "analysis.hht_alpha");
        if (c.hhtAlpha < -1.0 / 3.0 || c.hhtAlpha > 0) {
            r.fail("analysis.hht_alpha", "must be in [-1/3, 0]");
        }
        if (c.analysis == CaseAnalysis::Explicit && !r.lenient()) {
            r.fail("analysis.hht_alpha", "only for the implicit integrator");
        }
    }
    if (j.contains("rayleigh_alpha_per_s")) {
        c.rayleighAlpha = r.number(j["rayleigh_alpha_per_s"], "analysis.rayleigh_alpha_per_s");
        if (c.rayleighAlpha < 0) {
            r.fail("analysis.rayleigh_alpha_per_s", "must be >= 0");
        }
    }
    if (j.contains("rayleigh_beta_s")) {
        c.rayleighBeta = r.number(j["rayleigh_beta_s"], "analysis.rayleigh_beta_s");
        if (c.rayleighBeta < 0) {
            r.fail("analysis.rayleigh_beta_s", "must be >= 0");
        }
    }
    if (j.contains("output_frames")) {
        c.outputFrames = r.integer(j["output_frames"], "analysis.output_frames", 1, 100000);
    }
    if (c.analysis != CaseAnalysis::Static && c.dt > c.duration && !r.lenient()) {
        r.fail("analysis.dt_s", "larger than analysis.duration_s");
    }
}

void parseConstraints(const Reader& r, const Json& j, SpineCase& c) {
    if (j.is_null()) {
        return;
    }
    if (!j.is_array()) {
        r.fail("boundary_conditions", "expected an array");
    }
    for (std::size_t i = 0; i < j.size(); ++i) {
        const std::string f = item("boundary_conditions", i);
        const Json& b = j[i];
        CaseConstraint k;
        k.field = f;
        if (b.is_object() && b.contains("preset")) {
            r.allowKeys(b, f, {"preset", "level"});
            const std::string preset = r.string(b["preset"], f + ".preset");
            if (preset == "pelvis_fixed") {
                if (b.contains("level")) {
                    r.fail(f + ".level", "not used by the preset \"pelvis_fixed\"");
                }
                k.level = "Pelvis";
                k.fixed.fill(true);
            } else if (preset == "horizontal") {
                k.level = b.contains("level") ? r.string(b["level"], f + ".level") : "T1";
                k.fixed[0] = true;
                k.fixed[2] = true;
            } else {
                r.fail(f + ".preset",
                       "expected \"pelvis_fixed\" or \"horizontal\", got \"" + preset + "\"");
            }
            c.constraints.push_back(k);
            continue;
        }
        r.allowKeys(b, f, {"level", "fixed", "values"});
        if (!b.contains("level")) {
            r.fail(f + ".level", "missing (or give a \"preset\")");
        }
        k.level = r.string(b["level"], f + ".level");
        if (!b.contains("fixed")) {
            r.fail(f + ".fixed", "missing: \"all\" or an array of \"x\", \"y\", \"z\", \"rx\", "
                                 "\"ry\", \"rz\"");
        }
        const Json& fx = b["fixed"];
        if (fx.is_string() && fx.get<std::string>() == "all") {
            k.fixed.fill(true);
        } else if (fx.is_array() && (!fx.empty() || r.lenient())) {
            for (std::size_t q = 0; q < fx.size(); ++q) {
                const std::string fq = item(f + ".fixed", q);
                const std::string name = r.string(fx[q], fq);
                const auto it = std::find_if(std::begin(kDofKeys), std::end(kDofKeys),
                                             [&](const char* d) { return name == d; });
                if (it == std::end(kDofKeys)) {
                    r.fail(fq, "unknown DOF \"" + name + "\" (x, y, z, rx, ry, rz)");
                }
                k.fixed[static_cast<std::size_t>(it - std::begin(kDofKeys))] = true;
            }
        } else {
            r.fail(f + ".fixed", "expected \"all\" or a non-empty array of DOF names");
        }
        if (b.contains("values")) {
            const Json& v = b["values"];
            r.allowKeys(v, f + ".values",
                        {"x_mm", "y_mm", "z_mm", "rx_deg", "ry_deg", "rz_deg", "x_mm_si", "y_mm_si",
                         "z_mm_si", "rx_deg_si", "ry_deg_si", "rz_deg_si"});
            for (int q = 0; q < 6; ++q) {
                r.requireShownBesideSi(v, kDofValueKeys[q], f + ".values");
            }
            for (int q = 0; q < 6; ++q) {
                if (!v.contains(kDofValueKeys[q])) {
                    continue;
                }
                const std::string fq = f + ".values." + kDofValueKeys[q];
                if (!k.fixed[static_cast<std::size_t>(q)]) {
                    r.fail(fq, std::string("the DOF \"") + kDofKeys[q] + "\" is not in \"fixed\"");
                }
                k.value[static_cast<std::size_t>(q)] = r.shown(
                    v, kDofValueKeys[q], q < 3 ? ShownUnit::Mm : ShownUnit::Deg, f + ".values");
            }
            const bool rotValue = k.value[3] != 0 || k.value[4] != 0 || k.value[5] != 0;
            if (rotValue && !(k.fixed[3] && k.fixed[4] && k.fixed[5]) && !r.lenient()) {
                r.fail(f + ".values",
                       "a prescribed rotation needs all three rotations rx, ry, rz fixed");
            }
        }
        c.constraints.push_back(k);
    }
}

char parsePoint(const Reader& r, const Json& j, const std::string& field) {
    const std::string p = r.string(j, field);
    if (p == "centre" || p == "center") {
        return 0;
    }
    if (p.size() == 1 && p[0] >= 'A' && p[0] <= 'E') {
        return p[0];
    }
    r.fail(field, "expected \"centre\" or a landmark \"A\".. \"E\", got \"" + p + "\"");
}

void parseLoads(const Reader& r, const Json& j, SpineCase& c) {
    if (j.is_null()) {
        return;
    }
    if (!j.is_array()) {
        r.fail("loads", "expected an array");
    }
    bool gravity = false;
    for (std::size_t i = 0; i < j.size(); ++i) {
        const std::string f = item("loads", i);
        const Json& l = j[i];
        if (!l.is_object()) {
            r.fail(f, "expected an object");
        }
        if (!l.contains("type")) {
            r.fail(f + ".type", "missing: \"force\", \"moment\", \"follower_load\" or \"gravity\"");
        }
        const std::string type = r.string(l["type"], f + ".type");
        CaseLoad d;
        d.field = f;
        if (type == "force") {
            r.allowKeys(
                l, f,
                {"type", "level", "point", "offset_mm", "offset_mm_si", "force_N", "follower"});
            d.kind = CaseLoad::Kind::Force;
            if (!l.contains("force_N")) {
                r.fail(f + ".force_N", "missing");
            }
            d.vector = r.vector3(l["force_N"], f + ".force_N");
            if (l.contains("point")) {
                d.point = parsePoint(r, l["point"], f + ".point");
            }
            r.requireShownBesideSi(l, "offset_mm", f);
            if (l.contains("offset_mm")) {
                d.offset = r.shownVector3(l, "offset_mm", ShownUnit::Mm, f);
            }
        } else if (type == "moment") {
            r.allowKeys(l, f, {"type", "level", "moment_Nm", "follower"});
            d.kind = CaseLoad::Kind::Moment;
            if (!l.contains("moment_Nm")) {
                r.fail(f + ".moment_Nm", "missing");
            }
            d.vector = r.vector3(l["moment_Nm"], f + ".moment_Nm");
        } else if (type == "follower_load") {
            r.allowKeys(l, f, {"type", "from", "to", "force_N"});
            d.kind = CaseLoad::Kind::FollowerLoad;
            for (const char* k : {"from", "to", "force_N"}) {
                if (!l.contains(k)) {
                    r.fail(f + "." + k, "missing");
                }
            }
            d.from = r.string(l["from"], f + ".from");
            d.to = r.string(l["to"], f + ".to");
            d.magnitude = r.number(l["force_N"], f + ".force_N");
            // A project keeps an unfinished case (validateCase reports it); a case file must be
            // solvable.
            if (!r.lenient()) {
                if (const auto bad = checkFollowerForce(d.magnitude)) {
                    r.fail(f + ".force_N", bad->message());
                }
            }
            c.loads.push_back(d);
            continue;
        } else if (type == "gravity") {
            r.allowKeys(l, f, {"type", "acceleration_m_s2"});
            if (gravity) {
                r.fail(f, "gravity is given twice");
            }
            gravity = true;
            c.gravity = l.contains("acceleration_m_s2")
                            ? r.vector3(l["acceleration_m_s2"], f + ".acceleration_m_s2")
                            : Vector3d(0, -9.81, 0);
            continue;
        } else {
            r.fail(f + ".type", "expected \"force\", \"moment\", \"follower_load\" or "
                                "\"gravity\", got \"" +
                                    type + "\"");
        }
        if (!l.contains("level")) {
            r.fail(f + ".level", "missing");
        }
        d.level = r.string(l["level"], f + ".level");
        if (l.contains("follower")) {
            d.follower = r.boolean(l["follower"], f + ".follower");
        }
        c.loads.push_back(d);
    }
}

} // namespace

namespace {

/// The keys shared by case files and project case objects.
void parseCaseBody(const Reader& r, const Json& j, SpineCase& c) {
    if (j.contains("name")) {
        c.name = r.string(j["name"], "name");
    }
    if (j.contains("description")) {
        c.description = r.string(j["description"], "description");
    }
    parseModel(r, j.contains("model") ? j["model"] : Json(), c);
    parseAnalysis(r, j.contains("analysis") ? j["analysis"] : Json(), c);
    if (!j.contains("boundary_conditions")) {
        r.fail("boundary_conditions", "missing (e.g. [{\"preset\": \"pelvis_fixed\"}])");
    }
    parseConstraints(r, j["boundary_conditions"], c);
    parseLoads(r, j.contains("loads") ? j["loads"] : Json(), c);
    if (j.contains("output")) {
        r.allowKeys(j["output"], "output", {"basename"});
        if (j["output"].contains("basename")) {
            c.outputBasename = r.string(j["output"]["basename"], "output.basename");
            if (c.outputBasename.empty() ||
                c.outputBasename.find_first_of("/\\") != std::string::npos) {
                r.fail("output.basename", "must be a non-empty file name without directories");
            }
        }
    }
}

} // namespace

SpineCase parseSpineCase(const std::string& text, const std::string& origin,
                         const std::filesystem::path& baseDir) {
    const Reader r(origin);
    Json j;
    try {
        j = parseJson(text);
    } catch (const JsonSyntaxError& e) {
        throw CaseFileError(origin + ": not valid JSON: " + e.what());
    }
    r.allowKeys(j, "",
                {"format", "version", "name", "description", "spine", "model", "analysis",
                 "boundary_conditions", "loads", "output"});
    if (!j.contains("format") || j["format"] != "spinelab-case") {
        r.fail("format", "missing or not \"spinelab-case\"; this is not a SpineLab case file");
    }
    if (j.contains("version")) {
        const int v = r.integer(j["version"], "version", 1, 1000);
        if (v > kCaseJsonVersion) {
            r.fail("version", "file version " + std::to_string(v) +
                                  " is newer than this program reads (" +
                                  std::to_string(kCaseJsonVersion) + ")");
        }
    }
    SpineCase c;
    c.origin = origin;
    parseSpine(r, j.contains("spine") ? j["spine"] : Json(), baseDir, c);
    parseCaseBody(r, j, c);
    return c;
}

SpineCase parseProjectCase(const std::string& objectText, const std::string& origin,
                           const std::string& fieldPrefix, const SpineSpec& spine) {
    Json j;
    try {
        j = parseJson(objectText);
    } catch (const JsonSyntaxError& e) {
        throw CaseFileError(origin + ": " + fieldPrefix + ": not valid JSON: " + e.what());
    }
    return parseProjectCaseDocument(j, origin, fieldPrefix, spine);
}

SpineCase parseProjectCaseDocument(const nlohmann::json& j, const std::string& origin,
                                   const std::string& fieldPrefix, const SpineSpec& spine) {
    std::string prefix = fieldPrefix;
    if (!prefix.empty() && prefix.back() != '.') {
        prefix += '.';
    }
    const Reader r(origin, prefix, true);
    if (!j.is_object()) {
        throw CaseFileError(origin + ": " + fieldPrefix + ": expected an object (a load case)");
    }
    r.allowKeys(
        j, "",
        {"name", "description", "model", "analysis", "boundary_conditions", "loads", "output"});
    SpineCase c;
    c.origin = origin;
    c.spine = spine;
    parseCaseBody(r, j, c);
    return c;
}

SpineCase loadSpineCase(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        throw CaseFileError(file.string() + ": cannot open the case file");
    }
    std::ostringstream s;
    s << in.rdbuf();
    SpineCase c = parseSpineCase(s.str(), file.filename().string(), file.parent_path());
    c.file = file;
    if (c.outputBasename.empty()) {
        c.outputBasename = file.stem().string();
    }
    return c;
}

SpineFeParameters caseParameters(const SpineCase& c) {
    return c.parameters ? *c.parameters : SpineFeParameters::loadDefault();
}

SpineFeModel buildCaseModel(const SpineCase& c, const SpineAnatomy* anatomy) {
    const std::string origin = c.origin.empty() ? std::string("case") : c.origin;
    auto fail = [&](const std::string& field, const std::string& what) -> void {
        throw CaseFileError(origin + ": " + field + ": " + what);
    };
    SpineFeModel m;
    try {
        const SpineFeParameters parameters = caseParameters(c);
        if (anatomy != nullptr) {
            m = buildSpineFeModel(*anatomy, parameters, c.model);
        } else {
            m = buildSpineFeModel(buildSpine(c.spine), parameters, c.model);
        }
    } catch (const FeModelError& e) {
        fail("model", e.what());
    } catch (const std::exception& e) {
        fail("spine", e.what());
    }
    auto nodeOf = [&](const std::string& level, const std::string& field) {
        const int b = m.bodyIndex(level);
        if (b < 0) {
            std::string known;
            for (const SpineFeBody& body : m.bodies) {
                known += (known.empty() ? "" : " ") + body.name;
            }
            fail(field, "level \"" + level + "\" is not in the model (levels: " + known + ")");
        }
        return m.bodies[static_cast<std::size_t>(b)].node;
    };
    for (const CaseConstraint& k : c.constraints) {
        FeConstraintSpec s;
        s.node = nodeOf(k.level, k.field + ".level");
        s.fixed = k.fixed;
        s.value = k.value;
        m.spec.constraints.push_back(s);
    }
    for (const CaseLoad& l : c.loads) {
        if (l.kind == CaseLoad::Kind::FollowerLoad) {
            const int a = m.bodyIndex(l.from);
            const int b = m.bodyIndex(l.to);
            nodeOf(l.from, l.field + ".from");
            nodeOf(l.to, l.field + ".to");
            if (!(a < b)) {
                fail(l.field + ".to", "must be caudal to \"from\"");
            }
            // A cable of constant tension through the vertebral body centres (Patwardhan's
            // follower load): each segment compresses its motion segment along the current
            // line of centres.
            for (int q = a; q < b; ++q) {
                const SpineFeBody& up = m.bodies[static_cast<std::size_t>(q)];
                const SpineFeBody& lo = m.bodies[static_cast<std::size_t>(q + 1)];
                FeTrussSpec t;
                t.name = "follower load " + up.name + "-" + lo.name;
                t.a.node = up.node;
                t.b.node = lo.node;
                t.EA = 0;
                t.tensionOnly = false;
                t.pretension = l.magnitude;
                m.spec.trusses.push_back(t);
            }
            continue;
        }
        const int node = nodeOf(l.level, l.field + ".level");
        if (l.kind == CaseLoad::Kind::Moment) {
            FeMomentSpec s;
            s.node = node;
            s.moment = l.vector;
            s.follower = l.follower;
            m.spec.moments.push_back(s);
            continue;
        }
        if (l.kind == CaseLoad::Kind::Force && l.point != 0 &&
            !(l.point >= 'A' && l.point <= 'E')) {
            fail(l.field + ".point",
                 std::string("'") + l.point + "' is not a landmark (A to E, or the centre)");
        }
        FeForceSpec s;
        s.at.node = node;
        s.at.point = m.landmark(l.level, l.point == 0 ? 'O' : l.point) + l.offset;
        if (l.point != 0) {
            const Vector3d p = m.landmark(l.level, l.point);
            if (!p.allFinite() || p.squaredNorm() == 0) {
                fail(l.field + ".point",
                     std::string("landmark ") + l.point + " of " + l.level + " is not defined");
            }
        }
        s.force = l.vector;
        s.follower = l.follower;
        m.spec.forces.push_back(s);
    }
    m.spec.gravity = c.gravity;
    m.spec.rayleighAlpha = c.rayleighAlpha;
    m.spec.rayleighBeta = c.rayleighBeta;
    return m;
}

namespace {

CaseFrame frameOf(const SpineFeModel& spine, const FeModel& model, const FeState& st,
                  FeWorkspace& ws, int step) {
    CaseFrame f;
    f.step = step;
    f.time = st.time;
    f.loadScale = st.loadScale;
    SpineFeResults::compute(spine, model, st, ws, f.results);
    return f;
}

} // namespace

CaseOutcome solveSpineCase(const SpineCase& c) {
    return solveSpineCase(c, SolveControl{});
}

CaseOutcome solveSpineCase(const SpineCase& c, const SolveControl& control) {
    CaseOutcome out;
    // Dynamic: the number of time steps; 0 while unknown (explicit with the stable-step default).
    int plannedTotal = c.loadSteps;
    if (c.analysis != CaseAnalysis::Static) {
        plannedTotal =
            c.dt > 0 ? static_cast<int>(std::min<long>(std::max(1L, std::lround(c.duration / c.dt)),
                                                       std::numeric_limits<int>::max()))
                     : 0;
    }
    auto report = [&](int done, int total, const std::string& stage) {
        if (control.progress) {
            control.progress(done, total, stage);
        }
    };
    auto cancelled = [&]() {
        return control.cancel != nullptr && control.cancel->load(std::memory_order_relaxed);
    };
    report(0, plannedTotal, "building the model");
    out.spine = buildCaseModel(c, control.anatomy.get());
    std::shared_ptr<const FeModel> model;
    try {
        model = FeModel::compile(out.spine.spec);
    } catch (const FeModelError& e) {
        const std::string origin = c.origin.empty() ? std::string("case") : c.origin;
        throw CaseFileError(origin + ": boundary_conditions: " + e.what());
    }
    FeWorkspace ws(*model);
    FeState st = FeState::initial(*model, 0.0);
    out.frames.push_back(frameOf(out.spine, *model, st, ws, 0));
    FeSolveReport& total = out.report;
    auto stop = [&](long done, long of) {
        total.status = FeStatus::Cancelled;
        total.message =
            "cancelled after step " + std::to_string(done) + " of " + std::to_string(of);
    };
    if (c.analysis == CaseAnalysis::Static) {
        FeStaticOptions o;
        o.increments = 1;
        o.maxIterations = c.maxIterations;
        o.tolerance = c.tolerance;
        report(0, c.loadSteps, "solving");
        for (int k = 1; k <= c.loadSteps; ++k) {
            if (cancelled()) {
                stop(k - 1, c.loadSteps);
                return out;
            }
            const FeSolveReport r =
                FeStaticSolver::solve(*model, st, ws, static_cast<double>(k) / c.loadSteps, o);
            total.iterations += r.iterations;
            total.increments += r.increments;
            total.residual = r.residual;
            if (!r.ok()) {
                total.status = r.status;
                total.message = "load step " + std::to_string(k) + ": " + r.message;
                return out;
            }
            out.frames.push_back(frameOf(out.spine, *model, st, ws, k));
            report(k, c.loadSteps,
                   "load step " + std::to_string(k) + " of " + std::to_string(c.loadSteps));
        }
        return out;
    }
    auto scaleAt = [&](double t) { return c.rampTime > 0 ? std::min(1.0, t / c.rampTime) : 1.0; };
    double dt = c.dt;
    if (c.analysis == CaseAnalysis::Explicit) {
        st.loadScale = 1.0;
        const double stable = FeExplicitIntegrator::stableTimeStep(*model, st, ws);
        st.loadScale = 0.0;
        if (dt <= 0) {
            dt = 0.9 * stable;
        } else if (dt > stable) {
            const std::string origin = c.origin.empty() ? std::string("case") : c.origin;
            throw CaseFileError(origin + ": analysis.dt_s: " + std::to_string(dt) +
                                " s is above the stable step estimate " + std::to_string(stable) +
                                " s of the explicit integrator");
        }
    }
    out.dtUsed = dt;
    const long steps = std::max(1L, std::lround(c.duration / dt));
    const long every = std::max(1L, steps / c.outputFrames);
    st.loadScale = scaleAt(0.0);
    FeImplicitOptions io;
    io.dt = dt;
    io.alpha = c.hhtAlpha;
    io.maxIterations = c.maxIterations;
    io.tolerance = std::max(c.tolerance, 1e-10);
    const FeImplicitIntegrator implicitStep(*model, io);
    const FeExplicitIntegrator explicitStep(*model, dt);
    if (c.analysis == CaseAnalysis::Implicit) {
        implicitStep.initialize(st, ws);
    } else {
        explicitStep.initialize(st, ws);
    }
    const int totalSteps = static_cast<int>(std::min<long>(steps, std::numeric_limits<int>::max()));
    const long reportEvery = std::max(1L, steps / 200);
    report(0, totalSteps, "solving");
    for (long s = 1; s <= steps; ++s) {
        if (cancelled()) {
            stop(s - 1, steps);
            return out;
        }
        st.loadScale = scaleAt(static_cast<double>(s) * dt);
        const FeSolveReport r = c.analysis == CaseAnalysis::Implicit ? implicitStep.step(st, ws)
                                                                     : explicitStep.step(st, ws);
        total.iterations += r.iterations;
        ++total.increments;
        total.residual = r.residual;
        if (!r.ok()) {
            total.status = r.status;
            total.message = "time step " + std::to_string(s) +
                            " (t = " + std::to_string(static_cast<double>(s) * dt) +
                            " s): " + r.message;
            return out;
        }
        if (s % every == 0 || s == steps) {
            out.frames.push_back(frameOf(out.spine, *model, st, ws, static_cast<int>(s)));
        }
        if (s % reportEvery == 0 || s == steps) {
            report(static_cast<int>(s), totalSteps,
                   "time step " + std::to_string(s) + " of " + std::to_string(steps));
        }
    }
    return out;
}

const char* caseDofName(int dof) {
    return dof >= 0 && dof < 6 ? kDofKeys[dof] : "";
}

namespace {

using OJson = nlohmann::ordered_json;

OJson vec3(const Vector3d& v) {
    return OJson::array({v.x(), v.y(), v.z()});
}

} // namespace

nlohmann::ordered_json caseJson(const SpineCase& c, CaseJsonForm form) {
    const bool file = form == CaseJsonForm::File;
    OJson j;
    if (file) {
        j["format"] = "spinelab-case";
        j["version"] = kCaseJsonVersion;
    }
    j["name"] = c.name;
    j["description"] = c.description;
    if (file) {
        j["spine"] = {{"overrides", specJson(c.spine)}};
    }
    j["model"] = {{"top_level", c.model.topLevel},
                  {"elements_per_disc", c.model.elementsPerDisc},
                  {"ligaments", c.model.ligaments}};
    OJson a;
    const bool dynamic = c.analysis != CaseAnalysis::Static;
    a["type"] = dynamic ? "dynamic" : "static";
    if (dynamic) {
        a["integrator"] = c.analysis == CaseAnalysis::Explicit ? "explicit" : "implicit";
    }
    if (!file || !dynamic) {
        a["load_steps"] = c.loadSteps;
    }
    a["max_iterations"] = c.maxIterations;
    a["tolerance"] = c.tolerance;
    if (!file || dynamic) {
        if (!file || c.analysis != CaseAnalysis::Explicit || c.dt > 0) {
            a["dt_s"] = c.dt;
        }
        a["duration_s"] = c.duration;
        a["ramp_s"] = c.rampTime;
        if (!file || c.analysis == CaseAnalysis::Implicit) {
            a["hht_alpha"] = c.hhtAlpha;
        }
        a["rayleigh_alpha_per_s"] = c.rayleighAlpha;
        a["rayleigh_beta_s"] = c.rayleighBeta;
        a["output_frames"] = c.outputFrames;
    }
    j["analysis"] = a;
    OJson bcs = OJson::array();
    for (const CaseConstraint& k : c.constraints) {
        OJson b;
        b["level"] = k.level;
        if (std::all_of(k.fixed.begin(), k.fixed.end(), [](bool f) { return f; })) {
            b["fixed"] = "all";
        } else {
            OJson names = OJson::array();
            for (int q = 0; q < 6; ++q) {
                if (k.fixed[static_cast<std::size_t>(q)]) {
                    names.push_back(kDofKeys[q]);
                }
            }
            b["fixed"] = names;
        }
        OJson values = OJson::object();
        for (int q = 0; q < 6; ++q) {
            const auto i = static_cast<std::size_t>(q);
            if (k.fixed[i] && k.value[i] != 0) {
                putShown(values, kDofValueKeys[q], q < 3 ? ShownUnit::Mm : ShownUnit::Deg,
                         k.value[i]);
            }
        }
        if (!values.empty()) {
            b["values"] = values;
        }
        bcs.push_back(b);
    }
    j["boundary_conditions"] = bcs;
    OJson loads = OJson::array();
    for (const CaseLoad& l : c.loads) {
        OJson o;
        switch (l.kind) {
        case CaseLoad::Kind::Force:
            o["type"] = "force";
            o["level"] = l.level;
            o["point"] = l.point == 0 ? std::string("centre") : std::string(1, l.point);
            if (l.offset != Vector3d::Zero()) {
                putShown(o, "offset_mm", ShownUnit::Mm, l.offset);
            }
            o["force_N"] = vec3(l.vector);
            o["follower"] = l.follower;
            break;
        case CaseLoad::Kind::Moment:
            o["type"] = "moment";
            o["level"] = l.level;
            o["moment_Nm"] = vec3(l.vector);
            o["follower"] = l.follower;
            break;
        case CaseLoad::Kind::FollowerLoad:
            o["type"] = "follower_load";
            o["from"] = l.from;
            o["to"] = l.to;
            o["force_N"] = l.magnitude;
            break;
        }
        loads.push_back(o);
    }
    if (c.gravity != Vector3d::Zero()) {
        loads.push_back({{"type", "gravity"}, {"acceleration_m_s2", vec3(c.gravity)}});
    }
    j["loads"] = loads;
    if (!c.outputBasename.empty()) {
        j["output"] = {{"basename", c.outputBasename}};
    }
    return j;
}

std::string caseToJson(const SpineCase& c, CaseJsonForm form) {
    return caseJson(c, form).dump(2);
}

std::vector<std::string> caseDifferences(const SpineCase& a, const SpineCase& b,
                                         bool compareSpine) {
    std::vector<std::string> d;
    auto check = [&](bool same, const std::string& field) {
        if (!same) {
            d.push_back(field);
        }
    };
    check(a.name == b.name, "name");
    check(a.description == b.description, "description");
    check(a.parameters == b.parameters, "parameters");
    if (compareSpine) {
        check(a.spine == b.spine, "spine");
    }
    check(a.model.topLevel == b.model.topLevel, "model.top_level");
    check(a.model.elementsPerDisc == b.model.elementsPerDisc, "model.elements_per_disc");
    check(a.model.ligaments == b.model.ligaments, "model.ligaments");
    check(a.analysis == b.analysis, "analysis.type");
    check(a.loadSteps == b.loadSteps, "analysis.load_steps");
    check(a.maxIterations == b.maxIterations, "analysis.max_iterations");
    check(a.tolerance == b.tolerance, "analysis.tolerance");
    check(a.dt == b.dt, "analysis.dt_s");
    check(a.duration == b.duration, "analysis.duration_s");
    check(a.rampTime == b.rampTime, "analysis.ramp_s");
    check(a.hhtAlpha == b.hhtAlpha, "analysis.hht_alpha");
    check(a.rayleighAlpha == b.rayleighAlpha, "analysis.rayleigh_alpha_per_s");
    check(a.rayleighBeta == b.rayleighBeta, "analysis.rayleigh_beta_s");
    check(a.outputFrames == b.outputFrames, "analysis.output_frames");
    check(a.constraints.size() == b.constraints.size(), "boundary_conditions (count)");
    for (std::size_t i = 0; i < std::min(a.constraints.size(), b.constraints.size()); ++i) {
        const CaseConstraint& x = a.constraints[i];
        const CaseConstraint& y = b.constraints[i];
        const std::string f = item("boundary_conditions", i);
        check(x.level == y.level, f + ".level");
        check(x.fixed == y.fixed, f + ".fixed");
        for (int q = 0; q < 6; ++q) {
            const auto k = static_cast<std::size_t>(q);
            check(!x.fixed[k] || x.value[k] == y.value[k], f + ".values." + kDofValueKeys[q]);
        }
    }
    check(a.loads.size() == b.loads.size(), "loads (count)");
    for (std::size_t i = 0; i < std::min(a.loads.size(), b.loads.size()); ++i) {
        const CaseLoad& x = a.loads[i];
        const CaseLoad& y = b.loads[i];
        const std::string f = item("loads", i);
        check(x.kind == y.kind, f + ".type");
        if (x.kind != y.kind) {
            continue;
        }
        if (x.kind == CaseLoad::Kind::FollowerLoad) {
            check(x.from == y.from, f + ".from");
            check(x.to == y.to, f + ".to");
            check(x.magnitude == y.magnitude, f + ".force_N");
            continue;
        }
        check(x.level == y.level, f + ".level");
        check(x.vector == y.vector, f + ".vector");
        check(x.follower == y.follower, f + ".follower");
        if (x.kind == CaseLoad::Kind::Force) {
            check(x.point == y.point, f + ".point");
            check(x.offset == y.offset, f + ".offset");
        }
    }
    check(a.gravity == b.gravity, "gravity");
    check(a.outputBasename == b.outputBasename, "output.basename");
    return d;
}

bool operator==(const SpineCase& a, const SpineCase& b) {
    return caseDifferences(a, b, true).empty();
}

void renumberCaseFields(SpineCase& c) {
    for (std::size_t i = 0; i < c.constraints.size(); ++i) {
        c.constraints[i].field = item("boundary_conditions", i);
    }
    for (std::size_t i = 0; i < c.loads.size(); ++i) {
        c.loads[i].field = item("loads", i);
    }
}

Vector3d caseForceResultant(const SpineCase& c) {
    Vector3d f = Vector3d::Zero();
    for (const CaseLoad& l : c.loads) {
        if (l.kind == CaseLoad::Kind::Force) {
            f += l.vector;
        }
    }
    return f;
}

} // namespace spine::engine
