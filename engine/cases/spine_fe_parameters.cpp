#include "engine/cases/spine_fe_parameters.h"

#include "engine/anatomy/csv_table.h"
#include "engine/anatomy/template_data.h"

#include "engine/document/document_reader.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace spine::engine {
namespace {

using OJson = nlohmann::ordered_json;
using Json = nlohmann::json;

constexpr const char* kDataFiles[] = {"disc_stiffness.csv", "ligament_stiffness.csv",
                                      "fe_defaults.csv"};

/// The keys of one disc's stiffness and one level's ligaments, with their members.
constexpr std::pair<const char*, double DiscStiffness::*> kDiscKeys[] = {
    {"flexion_extension_Nm_per_rad", &DiscStiffness::flexionExtension},
    {"lateral_bending_Nm_per_rad", &DiscStiffness::lateralBending},
    {"axial_rotation_Nm_per_rad", &DiscStiffness::axialRotation},
};
constexpr std::pair<const char*, double LigamentStiffness::*> kLigamentKeys[] = {
    {"C-C_N_per_m", &LigamentStiffness::cc},
    {"D-D_N_per_m", &LigamentStiffness::dd},
    {"E-E_N_per_m", &LigamentStiffness::ee},
};
constexpr std::pair<const char*, double SpineFeParameters::*> kConstantKeys[] = {
    {"disc_density_kg_m3", &SpineFeParameters::discDensity},
    {"disc_poisson_ratio", &SpineFeParameters::discPoisson},
    {"disc_shear_coefficient", &SpineFeParameters::discShearCoefficient},
    {"sacropelvic_E_Pa", &SpineFeParameters::sacropelvicE},
    {"sacropelvic_radius_m", &SpineFeParameters::sacropelvicRadius},
    {"ligament_toe_strain", &SpineFeParameters::ligamentToeStrain},
};

[[noreturn]] void raise(const std::string& message) {
    throw FeParametersError(message);
}

/// A member that must be there ("missing").
const Json& required(const DocumentReader& r, const Json& j, const char* key,
                     const std::string& field) {
    if (!j.contains(key))
        r.fail(DocumentReader::join(field, key), "missing");
    return j[key];
}

} // namespace

SpineFeParameters SpineFeParameters::load(const std::filesystem::path& dir) {
    SpineFeParameters p;
    const CsvTable discs = CsvTable::read(dir / "disc_stiffness.csv");
    for (const CsvTable::Row& r : discs.rows()) {
        const std::string disc = discs.field(r, "disc");
        const std::string dof = discs.field(r, "dof");
        const double k = discs.number(r, "stiffness_Nm_per_rad");
        if (!(k > 0)) {
            throw DataError(discs.origin() + ":" + std::to_string(r.line) +
                            ": stiffness_Nm_per_rad must be > 0");
        }
        DiscStiffness& d = p.discs[disc];
        if (dof == "flexion_extension") {
            d.flexionExtension = k;
        } else if (dof == "lateral_bending") {
            d.lateralBending = k;
        } else if (dof == "axial_rotation") {
            d.axialRotation = k;
        } else {
            throw DataError(discs.origin() + ":" + std::to_string(r.line) + ": unknown dof '" +
                            dof + "'");
        }
    }
    const CsvTable ligs = CsvTable::read(dir / "ligament_stiffness.csv");
    for (const CsvTable::Row& r : ligs.rows()) {
        const std::string disc = ligs.field(r, "disc");
        const std::string lig = ligs.field(r, "ligament");
        const double k = ligs.number(r, "stiffness_N_per_m");
        LigamentStiffness& l = p.ligaments[disc];
        if (lig == "C-C") {
            l.cc = k;
        } else if (lig == "D-D") {
            l.dd = k;
        } else if (lig == "E-E") {
            l.ee = k;
        } else {
            throw DataError(ligs.origin() + ":" + std::to_string(r.line) + ": unknown ligament '" +
                            lig + "'");
        }
    }
    for (const char* name : kDataFiles) {
        const std::optional<FileFingerprint> print = fileFingerprint(dir / name);
        if (!print)
            throw DataError((dir / name).string() + ": cannot be read");
        p.sources.push_back({name, *print});
    }
    const CsvTable def = CsvTable::read(dir / "fe_defaults.csv");
    for (const CsvTable::Row& r : def.rows()) {
        const std::string name = def.field(r, "parameter");
        const double v = def.number(r, "value_SI");
        if (name == "disc_density") {
            p.discDensity = v;
        } else if (name == "disc_poisson_ratio") {
            p.discPoisson = v;
        } else if (name == "disc_shear_coefficient") {
            p.discShearCoefficient = v;
        } else if (name == "sacropelvic_E") {
            p.sacropelvicE = v;
        } else if (name == "sacropelvic_radius") {
            p.sacropelvicRadius = v;
        } else if (name == "ligament_toe_strain") {
            p.ligamentToeStrain = v;
        } else if (name == "elements_per_disc") {
            p.elementsPerDisc = static_cast<int>(v);
        }
    }
    return p;
}

SpineFeParameters SpineFeParameters::loadDefault() {
    return load(defaultDataDirectory() / "fe");
}

std::vector<std::string> SpineFeParameters::changedSources(const std::filesystem::path& dir) const {
    std::vector<std::string> changed;
    for (const FeDataSource& s : sources) {
        const std::optional<FileFingerprint> now = fileFingerprint(dir / s.file);
        if (!now || !(*now == s.fingerprint))
            changed.push_back(s.file);
    }
    return changed;
}

nlohmann::ordered_json feParametersJson(const SpineFeParameters& p) {
    OJson j;
    OJson files = OJson::array();
    for (const FeDataSource& s : p.sources)
        files.push_back({{"file", s.file},
                         {"bytes", s.fingerprint.bytes},
                         {"content_fnv1a64", hashToHex(s.fingerprint.hash)}});
    j["sources"] = files;
    OJson discs = OJson::object();
    for (const auto& [name, d] : p.discs) {
        OJson o;
        for (const auto& [key, member] : kDiscKeys)
            o[key] = d.*member;
        discs[name] = o;
    }
    j["discs"] = discs;
    OJson ligaments = OJson::object();
    for (const auto& [name, l] : p.ligaments) {
        OJson o;
        for (const auto& [key, member] : kLigamentKeys)
            o[key] = l.*member;
        ligaments[name] = o;
    }
    j["ligaments"] = ligaments;
    for (const auto& [key, member] : kConstantKeys)
        j[key] = p.*member;
    j["elements_per_disc"] = p.elementsPerDisc;
    return j;
}

SpineFeParameters feParametersFromDocument(const nlohmann::json& j, const std::string& origin,
                                           const std::string& fieldPrefix) {
    const DocumentReader r(origin, fieldPrefix, raise);
    r.allowKeys(j, "",
                {"sources", "discs", "ligaments", "disc_density_kg_m3", "disc_poisson_ratio",
                 "disc_shear_coefficient", "sacropelvic_E_Pa", "sacropelvic_radius_m",
                 "ligament_toe_strain", "elements_per_disc"});
    SpineFeParameters p;
    const Json& files = required(r, j, "sources", "");
    if (!files.is_array())
        r.fail("sources", "expected an array");
    for (std::size_t i = 0; i < files.size(); ++i) {
        const std::string f = DocumentReader::item("sources", i);
        const Json& o = r.object(files[i], f);
        r.allowKeys(o, f, {"file", "bytes", "content_fnv1a64"});
        FeDataSource s;
        const Json& name = required(r, o, "file", f);
        if (!name.is_string() || name.get<std::string>().empty())
            r.fail(f + ".file", "expected a file name");
        s.file = name.get<std::string>();
        const Json& bytes = required(r, o, "bytes", f);
        if (!bytes.is_number_unsigned())
            r.fail(f + ".bytes", "expected the file's size in bytes");
        s.fingerprint.bytes = bytes.get<std::uint64_t>();
        const Json& hash = required(r, o, "content_fnv1a64", f);
        const auto h = hash.is_string() ? hashFromHex(hash.get<std::string>()) : std::nullopt;
        if (!h)
            r.fail(f + ".content_fnv1a64", "expected 16 lower-case hexadecimal digits");
        s.fingerprint.hash = *h;
        p.sources.push_back(s);
    }
    const Json& discs = r.object(required(r, j, "discs", ""), "discs");
    for (auto it = discs.begin(); it != discs.end(); ++it) {
        const std::string f = "discs." + it.key();
        const Json& o = r.object(*it, f);
        r.allowKeys(o, f, {kDiscKeys[0].first, kDiscKeys[1].first, kDiscKeys[2].first});
        DiscStiffness d;
        for (const auto& [key, member] : kDiscKeys) {
            d.*member = r.number(required(r, o, key, f), f + "." + key);
            if (!(d.*member > 0))
                r.fail(f + "." + key, "must be > 0");
        }
        p.discs[it.key()] = d;
    }
    const Json& ligaments = r.object(required(r, j, "ligaments", ""), "ligaments");
    for (auto it = ligaments.begin(); it != ligaments.end(); ++it) {
        const std::string f = "ligaments." + it.key();
        const Json& o = r.object(*it, f);
        r.allowKeys(o, f, {kLigamentKeys[0].first, kLigamentKeys[1].first, kLigamentKeys[2].first});
        LigamentStiffness l;
        for (const auto& [key, member] : kLigamentKeys) {
            l.*member = r.number(required(r, o, key, f), f + "." + key);
            if (l.*member < 0)
                r.fail(f + "." + key, "must be >= 0");
        }
        p.ligaments[it.key()] = l;
    }
    for (const auto& [key, member] : kConstantKeys) {
        p.*member = r.number(required(r, j, key, ""), key);
        if (!(p.*member > 0) && std::string(key) != "ligament_toe_strain")
            r.fail(key, "must be > 0");
        if (p.*member < 0)
            r.fail(key, "must be >= 0");
    }
    if (!(p.discPoisson < 0.5))
        r.fail("disc_poisson_ratio", "must be < 0.5");
    const Json& n = required(r, j, "elements_per_disc", "");
    if (!n.is_number_integer() || n.get<long long>() < 1 || n.get<long long>() > 1000)
        r.fail("elements_per_disc", "expected a whole number from 1 to 1000");
    p.elementsPerDisc = n.get<int>();
    return p;
}

} // namespace spine::engine
