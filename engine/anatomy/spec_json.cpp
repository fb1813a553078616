#include "engine/anatomy/spec_json.h"

#include "engine/anatomy/anatomy_rules.h"
#include "engine/anatomy/template_data.h"
#include "engine/document/atomic_write.h"
#include "engine/document/document_reader.h"
#include "engine/document/exact_decimal.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <string_view>

namespace spine::engine {

namespace {

using nlohmann::json;

ShownUnit shownOf(const DimensionParameter& p) {
    return p.unit == DimensionUnit::Length ? ShownUnit::Mm : ShownUnit::Deg;
}

/// Dimensions of single special levels (sacrum, pelvis, C2's dens), all lengths, keyed as in
/// pelvis_sacrum.csv.
struct SpecialDimension {
    const char* key;
    double VertebraDimensions::*member;
};
constexpr SpecialDimension kSpecialDimensions[] = {
    {"dens_height", &VertebraDimensions::densHeight},
    {"sacrum_length", &VertebraDimensions::sacrumLength},
    {"sacrum_width", &VertebraDimensions::sacrumWidth},
    {"sacrum_thickness", &VertebraDimensions::sacrumThickness},
    {"pelvic_radius", &VertebraDimensions::pelvicRadius},
    {"hip_width", &VertebraDimensions::hipWidth},
    {"iliac_crest_width", &VertebraDimensions::iliacCrestWidth},
    {"pelvis_height", &VertebraDimensions::pelvisHeight},
    {"pelvis_depth", &VertebraDimensions::pelvisDepth},
};

/// The member and display unit of a dimension key (per-level or special); false if unknown.
bool findDimension(const std::string& key, double VertebraDimensions::*& member, ShownUnit& unit) {
    if (const DimensionParameter* p = findDimensionParameter(key)) {
        member = p->member;
        unit = shownOf(*p);
        return true;
    }
    for (const auto& s : kSpecialDimensions)
        if (key == s.key) {
            member = s.member;
            unit = ShownUnit::Mm;
            return true;
        }
    return false;
}

[[noreturn]] void raiseSpecError(const std::string& message) {
    throw SpecFileError(message);
}

DocumentReader specReader(const std::string& origin) {
    return DocumentReader(origin, "", raiseSpecError, {true, true});
}

} // namespace

nlohmann::ordered_json specJson(const SpineSpec& spec) {
    // Built with sorted keys (the order the files have always had), returned in that order.
    json j;
    j["format"] = "spinelab-spine";
    j["version"] = kSpecJsonVersion;
    j["subject"] = {{"height_m", spec.subject.height},
                    {"mass_kg", spec.subject.mass},
                    {"sex", spec.subject.sex == Sex::Male ? "male" : "female"}};
    json sagittal = json::object();
    putShown(sagittal, "cervical_lordosis", ShownUnit::Deg, spec.sagittal.cervicalLordosis);
    putShown(sagittal, "thoracic_kyphosis", ShownUnit::Deg, spec.sagittal.thoracicKyphosis);
    putShown(sagittal, "lumbar_lordosis", ShownUnit::Deg, spec.sagittal.lumbarLordosis);
    putShown(sagittal, "pelvic_incidence", ShownUnit::Deg, spec.sagittal.pelvicIncidence);
    putShown(sagittal, "pelvic_tilt", ShownUnit::Deg, spec.sagittal.pelvicTilt);
    j["sagittal_deg"] = sagittal;
    json curves = json::array();
    for (const auto& c : spec.coronalCurves) {
        json curve = {{"upper_end", c.upperEnd},
                      {"apex", c.apex},
                      {"lower_end", c.lowerEnd},
                      {"convexity", c.convexity == CurveSide::Right ? "right" : "left"},
                      {"body_wedge_share", c.bodyWedgeShare}};
        putShown(curve, "cobb_deg", ShownUnit::Deg, c.cobb);
        putShown(curve, "apical_rotation_deg", ShownUnit::Deg, c.apicalRotation);
        curves.push_back(curve);
    }
    j["coronal_curves"] = curves;
    json levels = json::object();
    for (const auto& level : spec.levels) {
        const bool special = level.region == Region::Sacrum || level.region == Region::Pelvis;
        json dims = json::object();
        for (const auto& p : dimensionParameters()) {
            const double value = level.dims.*(p.member);
            if (!special || value != 0)
                putShown(dims, std::string(p.key), shownOf(p), value);
        }
        for (const auto& sd : kSpecialDimensions)
            if (level.dims.*(sd.member) != 0)
                putShown(dims, sd.key, ShownUnit::Mm, level.dims.*(sd.member));
        json l = {{"dimensions", dims}};
        putShown(l, "disc_height_below_mm", ShownUnit::Mm, level.discHeightBelow);
        l["disc_share_below"] = level.discShareBelow;
        l["mass_kg"] = level.mass;
        l["inertia_kg_m2"] = {level.inertia.x(), level.inertia.y(), level.inertia.z()};
        levels[level.name] = l;
    }
    j["levels"] = levels;
    return nlohmann::ordered_json(j);
}

std::string specToJson(const SpineSpec& spec) {
    return specJson(spec).dump(2) + "\n";
}

SpineSpec specFromJson(const std::string& text, const SpineSpec& base, const std::string& origin) {
    json j;
    try {
        j = parseJson(text);
    } catch (const JsonSyntaxError& e) {
        throw SpecFileError(origin + ": not valid JSON (" + e.what() + ")");
    }
    return specFromDocument(j, base, origin);
}

SpineSpec specFromDocument(const nlohmann::json& j, const SpineSpec& base,
                           const std::string& origin) {
    const DocumentReader r = specReader(origin);
    r.object(j, "document");
    if (!j.contains("format") || j["format"] != "spinelab-spine")
        r.fail("format", "missing or not \"spinelab-spine\"; this is not a SpineLab spine file");
    if (j.contains("version")) {
        double v = r.number(j["version"], "version");
        if (v > kSpecJsonVersion)
            r.fail("version", "file version " + std::to_string(static_cast<int>(v)) +
                                  " is newer than this SpineLab supports (" +
                                  std::to_string(kSpecJsonVersion) + ")");
    }
    SpineSpec spec = base;
    if (j.contains("subject")) {
        const json& s = r.object(j["subject"], "subject");
        if (s.contains("height_m"))
            spec.subject.height = r.number(s["height_m"], "subject.height_m");
        if (s.contains("mass_kg"))
            spec.subject.mass = r.number(s["mass_kg"], "subject.mass_kg");
        if (s.contains("sex")) {
            if (s["sex"] == "male")
                spec.subject.sex = Sex::Male;
            else if (s["sex"] == "female")
                spec.subject.sex = Sex::Female;
            else
                r.fail("subject.sex", "must be \"male\" or \"female\"");
        }
        if (const auto p = subjectHeightProblem(spec.subject.height))
            r.fail("subject.height_m", *p);
        if (const auto p = subjectMassProblem(spec.subject.mass))
            r.fail("subject.mass_kg", *p);
    }
    if (j.contains("sagittal_deg")) {
        const json& s = r.object(j["sagittal_deg"], "sagittal_deg");
        const std::pair<const char*, double SagittalProfile::*> fields[] = {
            {"cervical_lordosis", &SagittalProfile::cervicalLordosis},
            {"thoracic_kyphosis", &SagittalProfile::thoracicKyphosis},
            {"lumbar_lordosis", &SagittalProfile::lumbarLordosis},
            {"pelvic_incidence", &SagittalProfile::pelvicIncidence},
            {"pelvic_tilt", &SagittalProfile::pelvicTilt}};
        for (const auto& [key, member] : fields) {
            r.requireShownBesideSi(s, key, "sagittal_deg");
            if (s.contains(key))
                spec.sagittal.*member = r.shown(s, key, ShownUnit::Deg, "sagittal_deg");
        }
    }
    if (j.contains("coronal_curves")) {
        const json& curves = j["coronal_curves"];
        if (!curves.is_array())
            r.fail("coronal_curves", "expected an array of curves");
        spec.coronalCurves.clear();
        for (std::size_t i = 0; i < curves.size(); ++i) {
            const std::string path = "coronal_curves[" + std::to_string(i) + "]";
            const json& c = r.object(curves[i], path);
            CoronalCurve curve;
            auto level = [&](const char* key) {
                if (!c.contains(key) || !c[key].is_string())
                    r.fail(path + "." + key, "expected a level name such as \"T8\"");
                std::string name = c[key].get<std::string>();
                if (spec.indexOf(name) < 0)
                    r.fail(path + "." + key, "unknown level '" + name + "'");
                return name;
            };
            curve.upperEnd = level("upper_end");
            curve.apex = level("apex");
            curve.lowerEnd = level("lower_end");
            if (!c.contains("cobb_deg"))
                r.fail(path + ".cobb_deg", "missing");
            curve.cobb = r.shown(c, "cobb_deg", ShownUnit::Deg, path);
            if (c.contains("convexity")) {
                if (c["convexity"] == "right")
                    curve.convexity = CurveSide::Right;
                else if (c["convexity"] == "left")
                    curve.convexity = CurveSide::Left;
                else
                    r.fail(path + ".convexity", "must be \"right\" or \"left\"");
            }
            r.requireShownBesideSi(c, "apical_rotation_deg", path);
            if (c.contains("apical_rotation_deg"))
                curve.apicalRotation = r.shown(c, "apical_rotation_deg", ShownUnit::Deg, path);
            if (c.contains("body_wedge_share"))
                curve.bodyWedgeShare = r.number(c["body_wedge_share"], path + ".body_wedge_share");
            spec.coronalCurves.push_back(curve);
        }
    }
    if (j.contains("levels")) {
        const json& levels = r.object(j["levels"], "levels");
        for (auto it = levels.begin(); it != levels.end(); ++it) {
            const std::string path = "levels." + it.key();
            int i = spec.indexOf(it.key());
            if (i < 0)
                r.fail(path, "unknown level (expected C1..C7, T1..T12, L1..L5, Sacrum, Pelvis)");
            LevelSpec& level = spec.levels[static_cast<std::size_t>(i)];
            const json& l = r.object(it.value(), path);
            if (l.contains("dimensions")) {
                const json& d = r.object(l["dimensions"], path + ".dimensions");
                for (auto dit = d.begin(); dit != d.end(); ++dit) {
                    const std::string field = path + ".dimensions";
                    std::string key = dit.key();
                    const bool si = isSiKey(key);
                    if (si)
                        key.resize(key.size() - kSiSuffix.size());
                    double VertebraDimensions::*member = nullptr;
                    ShownUnit unit = ShownUnit::Mm;
                    if (!findDimension(key, member, unit))
                        r.fail(field + "." + dit.key(), "unknown dimension");
                    if (si)
                        r.requireShownBesideSi(d, key, field); // read with its shown key
                    else
                        level.dims.*member = r.shown(d, key, unit, field);
                }
            }
            r.requireShownBesideSi(l, "disc_height_below_mm", path);
            if (l.contains("disc_height_below_mm"))
                level.discHeightBelow = r.shown(l, "disc_height_below_mm", ShownUnit::Mm, path);
            if (l.contains("disc_share_below"))
                level.discShareBelow = r.number(l["disc_share_below"], path + ".disc_share_below");
            if (l.contains("mass_kg"))
                level.mass = r.number(l["mass_kg"], path + ".mass_kg");
            if (l.contains("inertia_kg_m2")) {
                const json& in = l["inertia_kg_m2"];
                if (!in.is_array() || in.size() != 3)
                    r.fail(path + ".inertia_kg_m2", "expected three principal inertias [x, y, z]");
                for (int k = 0; k < 3; ++k)
                    level.inertia[k] = r.number(in[static_cast<std::size_t>(k)],
                                                path + ".inertia_kg_m2[" + std::to_string(k) + "]");
            }
        }
    }
    return spec;
}

SpineSpec loadSpecJson(const std::filesystem::path& file, const SpineSpec& base) {
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw SpecFileError("cannot open " + file.string());
    std::ostringstream text;
    text << in.rdbuf();
    return specFromJson(text.str(), base, file.string());
}

SpineSpec loadSpecJson(const std::filesystem::path& file) {
    return loadSpecJson(file, defaultSpineSpec());
}

void saveSpecJson(const std::filesystem::path& file, const SpineSpec& spec) {
    try {
        writeFileAtomically(file, specToJson(spec));
    } catch (const AtomicWriteError& e) {
        switch (e.stage()) {
        case AtomicWriteError::Stage::Create:
            throw SpecFileError("cannot write " + e.temporary().string());
        case AtomicWriteError::Stage::Write:
            throw SpecFileError("cannot write " + e.temporary().string() + " (disk full?)");
        case AtomicWriteError::Stage::Replace:
            break;
        }
        throw SpecFileError("cannot replace " + file.string() + ": " + e.reason());
    }
}

} // namespace spine::engine
