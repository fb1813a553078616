#include "engine/anatomy/spec_json.h"

#include "engine/anatomy/anatomy_rules.h"
#include "engine/anatomy/template_data.h"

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
constexpr double kDeg = std::numbers::pi / 180.0;

/// How a value is shown in the file: millimetres or degrees (read as v * 1e-3 or v * kDeg).
enum class Shown { Mm, Deg };

Shown shownOf(const DimensionParameter& p) {
    return p.unit == DimensionUnit::Length ? Shown::Mm : Shown::Deg;
}
double fromShown(Shown unit, double v) {
    return unit == Shown::Mm ? v * 1e-3 : v * kDeg;
}
double toShown(Shown unit, double si) {
    return unit == Shown::Mm ? si * 1e3 : si / kDeg;
}

/// Neighbouring doubles tried on each side of the naive conversion.
constexpr int kExactSearch = 8;

/// The display value whose conversion back is exactly `si`, with the shortest text among those
/// within kExactSearch doubles of the naive conversion (ties: the nearest); none if no such value.
std::optional<double> exactShown(Shown unit, double si) {
    const double naive = toShown(unit, si);
    std::optional<double> best;
    std::size_t bestLength = 0;
    auto consider = [&](double v) {
        if (!std::isfinite(v) || fromShown(unit, v) != si)
            return;
        const std::size_t length = json(v).dump().size();
        if (!best || length < bestLength) {
            best = v;
            bestLength = length;
        }
    };
    consider(naive);
    double up = naive, down = naive;
    for (int i = 0; i < kExactSearch; ++i) {
        up = std::nextafter(up, std::numeric_limits<double>::infinity());
        down = std::nextafter(down, -std::numeric_limits<double>::infinity());
        consider(up);
        consider(down);
    }
    return best;
}

constexpr std::string_view kSiSuffix = "_si";

/// Writes `si` under `key` in mm or degrees such that it reads back exactly; when no display value
/// does, also writes the SI value under key + "_si".
void putShown(json& object, const std::string& key, Shown unit, double si) {
    if (const std::optional<double> v = exactShown(unit, si)) {
        object[key] = *v;
    } else {
        object[key] = toShown(unit, si);
        object[key + std::string(kSiSuffix)] = si;
    }
}

bool endsWithSi(const std::string& key) {
    return key.size() > kSiSuffix.size() &&
           std::string_view(key).substr(key.size() - kSiSuffix.size()) == kSiSuffix;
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
bool findDimension(const std::string& key, double VertebraDimensions::*& member, Shown& unit) {
    if (const DimensionParameter* p = findDimensionParameter(key)) {
        member = p->member;
        unit = shownOf(*p);
        return true;
    }
    for (const auto& s : kSpecialDimensions)
        if (key == s.key) {
            member = s.member;
            unit = Shown::Mm;
            return true;
        }
    return false;
}

class Reader {
public:
    explicit Reader(std::string origin) : m_origin(std::move(origin)) {}

    [[noreturn]] void fail(const std::string& path, const std::string& what) const {
        throw SpecFileError(m_origin + ": " + path + ": " + what);
    }

    double number(const json& j, const std::string& path) const {
        if (!j.is_number())
            fail(path, "expected a number, found " + std::string(j.type_name()));
        double v = j.get<double>();
        if (!std::isfinite(v))
            fail(path, "not a finite number");
        return v;
    }

    /// The value of `key` in `object` (shown in mm or degrees), or the exact SI value of key_si
    /// when the file has one.
    double shown(const json& object, const std::string& key, Shown unit,
                 const std::string& path) const {
        const std::string si = key + std::string(kSiSuffix);
        if (object.contains(si))
            return number(object[si], path + std::string(kSiSuffix));
        return fromShown(unit, number(object[key], path));
    }

    const json& object(const json& j, const std::string& path) const {
        if (!j.is_object())
            fail(path, "expected an object, found " + std::string(j.type_name()));
        return j;
    }

private:
    std::string m_origin;
};

} // namespace

std::string specToJson(const SpineSpec& spec) {
    json j;
    j["format"] = "spinelab-spine";
    j["version"] = kSpecJsonVersion;
    j["subject"] = {{"height_m", spec.subject.height},
                    {"mass_kg", spec.subject.mass},
                    {"sex", spec.subject.sex == Sex::Male ? "male" : "female"}};
    json sagittal = json::object();
    putShown(sagittal, "cervical_lordosis", Shown::Deg, spec.sagittal.cervicalLordosis);
    putShown(sagittal, "thoracic_kyphosis", Shown::Deg, spec.sagittal.thoracicKyphosis);
    putShown(sagittal, "lumbar_lordosis", Shown::Deg, spec.sagittal.lumbarLordosis);
    putShown(sagittal, "pelvic_incidence", Shown::Deg, spec.sagittal.pelvicIncidence);
    putShown(sagittal, "pelvic_tilt", Shown::Deg, spec.sagittal.pelvicTilt);
    j["sagittal_deg"] = sagittal;
    json curves = json::array();
    for (const auto& c : spec.coronalCurves) {
        json curve = {{"upper_end", c.upperEnd},
                      {"apex", c.apex},
                      {"lower_end", c.lowerEnd},
                      {"convexity", c.convexity == CurveSide::Right ? "right" : "left"},
                      {"body_wedge_share", c.bodyWedgeShare}};
        putShown(curve, "cobb_deg", Shown::Deg, c.cobb);
        putShown(curve, "apical_rotation_deg", Shown::Deg, c.apicalRotation);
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
                putShown(dims, sd.key, Shown::Mm, level.dims.*(sd.member));
        json l = {{"dimensions", dims}};
        putShown(l, "disc_height_below_mm", Shown::Mm, level.discHeightBelow);
        l["disc_share_below"] = level.discShareBelow;
        l["mass_kg"] = level.mass;
        l["inertia_kg_m2"] = {level.inertia.x(), level.inertia.y(), level.inertia.z()};
        levels[level.name] = l;
    }
    j["levels"] = levels;
    return j.dump(2) + "\n";
}

SpineSpec specFromJson(const std::string& text, const SpineSpec& base, const std::string& origin) {
    Reader r(origin);
    json j;
    try {
        j = json::parse(text);
    } catch (const json::parse_error& e) {
        throw SpecFileError(origin + ": not valid JSON (" + e.what() + ")");
    }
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
        for (const auto& [key, member] : fields)
            if (s.contains(key) || s.contains(key + std::string(kSiSuffix)))
                spec.sagittal.*member =
                    r.shown(s, key, Shown::Deg, std::string("sagittal_deg.") + key);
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
            curve.cobb = r.shown(c, "cobb_deg", Shown::Deg, path + ".cobb_deg");
            if (c.contains("convexity")) {
                if (c["convexity"] == "right")
                    curve.convexity = CurveSide::Right;
                else if (c["convexity"] == "left")
                    curve.convexity = CurveSide::Left;
                else
                    r.fail(path + ".convexity", "must be \"right\" or \"left\"");
            }
            if (c.contains("apical_rotation_deg"))
                curve.apicalRotation =
                    r.shown(c, "apical_rotation_deg", Shown::Deg, path + ".apical_rotation_deg");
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
                    std::string key = dit.key();
                    const bool si = endsWithSi(key);
                    if (si)
                        key.resize(key.size() - kSiSuffix.size());
                    else if (d.contains(key + std::string(kSiSuffix)))
                        continue; // the exact SI value wins
                    double VertebraDimensions::*member = nullptr;
                    Shown unit = Shown::Mm;
                    if (!findDimension(key, member, unit))
                        r.fail(path + ".dimensions." + dit.key(), "unknown dimension");
                    const double v = r.number(dit.value(), path + ".dimensions." + dit.key());
                    level.dims.*member = si ? v : fromShown(unit, v);
                }
            }
            if (l.contains("disc_height_below_mm"))
                level.discHeightBelow =
                    r.shown(l, "disc_height_below_mm", Shown::Mm, path + ".disc_height_below_mm");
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
    const std::filesystem::path tmp = file.string() + ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out)
            throw SpecFileError("cannot write " + tmp.string());
        out << specToJson(spec);
        out.flush();
        if (!out)
            throw SpecFileError("cannot write " + tmp.string() + " (disk full?)");
    }
    std::error_code ec;
    std::filesystem::rename(tmp, file, ec);
    if (ec) {
        std::filesystem::remove(tmp);
        throw SpecFileError("cannot replace " + file.string() + ": " + ec.message());
    }
}

} // namespace spine::engine
