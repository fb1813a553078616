#include "engine/anatomy/template_data.h"

#include "engine/document/units.h"

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <set>
#include <vector>

namespace spine::engine {

namespace fs = std::filesystem;

namespace {

std::string where(const CsvTable& t, const CsvTable::Row& row) {
    return t.origin() + ":" + std::to_string(row.line) + ": ";
}

LevelSpec& levelByName(SpineSpec& spec, const std::string& name, const CsvTable& t,
                       const CsvTable::Row& row) {
    int i = spec.indexOf(name);
    if (i < 0)
        throw DataError(where(t, row) + "unknown level '" + name + "'");
    return spec.levels[static_cast<std::size_t>(i)];
}

void loadDimensions(SpineSpec& spec, const fs::path& file) {
    const CsvTable t = CsvTable::read(file);
    std::set<std::pair<std::string, std::string>> seen;
    for (const auto& row : t.rows()) {
        const std::string& levelName = t.field(row, "level");
        const std::string& key = t.field(row, "parameter");
        const DimensionParameter* p = findDimensionParameter(key);
        if (!p)
            throw DataError(where(t, row) + "unknown parameter '" + key + "'");
        LevelSpec& level = levelByName(spec, levelName, t, row);
        if (level.region == Region::Sacrum || level.region == Region::Pelvis)
            throw DataError(where(t, row) + "level '" + levelName +
                            "' belongs in pelvis_sacrum.csv");
        if (!seen.insert({levelName, key}).second)
            throw DataError(where(t, row) + "duplicate value for " + levelName + " " + key);
        const std::string& unit = t.field(row, "unit");
        if (p->unit == DimensionUnit::Length && unit != "mm" && unit != "m")
            throw DataError(where(t, row) + key + " must be a length (mm), not '" + unit + "'");
        if (p->unit == DimensionUnit::Angle && unit != "deg" && unit != "rad")
            throw DataError(where(t, row) + key + " must be an angle (deg), not '" + unit + "'");
        double v = toSi(t.number(row, "value"), unit);
        if (p->unit == DimensionUnit::Length && !(v > 0))
            throw DataError(where(t, row) + levelName + " " + key + " must be positive");
        if (p->unit == DimensionUnit::Angle && std::abs(v) > std::numbers::pi / 2)
            throw DataError(where(t, row) + levelName + " " + key +
                            " must lie between -90 and 90 degrees");
        level.dims.*(p->member) = v;
    }
    for (const auto& level : spec.levels) {
        if (level.region == Region::Sacrum || level.region == Region::Pelvis)
            continue;
        for (const auto& p : dimensionParameters())
            if (!seen.count({level.name, std::string(p.key)}))
                throw DataError(file.string() + ": missing " + std::string(p.key) + " for " +
                                level.name);
    }
}

void loadDiscs(SpineSpec& spec, const fs::path& file) {
    const CsvTable t = CsvTable::read(file);
    std::set<std::string> seen;
    for (const auto& row : t.rows()) {
        const std::string& disc = t.field(row, "disc");
        auto dash = disc.find('-');
        if (dash == std::string::npos)
            throw DataError(where(t, row) + "disc name '" + disc + "' is not UPPER-LOWER");
        const std::string upper = disc.substr(0, dash);
        int i = spec.indexOf(upper);
        if (i < 0 || i + 1 >= static_cast<int>(spec.levels.size()) ||
            discName(upper, spec.levels[static_cast<std::size_t>(i) + 1].name) != disc)
            throw DataError(where(t, row) + "unknown disc '" + disc + "'");
        if (!seen.insert(disc).second)
            throw DataError(where(t, row) + "duplicate disc '" + disc + "'");
        LevelSpec& level = spec.levels[static_cast<std::size_t>(i)];
        level.discHeightBelow = toSi(t.number(row, "mid_height"), t.field(row, "unit"));
        if (!(level.discHeightBelow > 0))
            throw DataError(where(t, row) + disc + " height must be positive");
        level.discShareBelow = t.number(row, "sagittal_share");
        if (level.discShareBelow < 0 || level.discShareBelow > 1)
            throw DataError(where(t, row) + disc + " sagittal_share must lie in [0, 1]");
    }
    for (std::size_t i = 0; i + 1 < spec.levels.size(); ++i) {
        const auto& level = spec.levels[i];
        if (level.region == Region::Sacrum || level.region == Region::Pelvis)
            continue;
        const std::string name = discName(level.name, spec.levels[i + 1].name);
        if (!seen.count(name))
            throw DataError(file.string() + ": missing disc " + name);
    }
}

void loadMasses(SpineSpec& spec, const fs::path& file) {
    const CsvTable t = CsvTable::read(file);
    std::set<std::string> seen;
    for (const auto& row : t.rows()) {
        const std::string& name = t.field(row, "level");
        LevelSpec& level = levelByName(spec, name, t, row);
        if (!seen.insert(name).second)
            throw DataError(where(t, row) + "duplicate level '" + name + "'");
        level.mass = t.number(row, "mass");
        level.inertia = {t.number(row, "Ixx"), t.number(row, "Iyy"), t.number(row, "Izz")};
        if (!(level.mass > 0) || !(level.inertia.minCoeff() > 0))
            throw DataError(where(t, row) + name + " mass and inertias must be positive");
    }
    for (const auto& level : spec.levels)
        if (!seen.count(level.name))
            throw DataError(file.string() + ": missing mass of " + level.name);
}

std::map<std::string, double> loadParameters(const fs::path& file,
                                             const std::set<std::string>& required) {
    const CsvTable t = CsvTable::read(file);
    std::map<std::string, double> values;
    for (const auto& row : t.rows()) {
        const std::string& key = t.field(row, "parameter");
        if (!required.count(key))
            continue;
        if (values.count(key))
            throw DataError(where(t, row) + "duplicate parameter '" + key + "'");
        const std::string& unit = t.field(row, "unit");
        if (unit == "-")
            continue; // non-numeric (e.g. sex) handled by the caller
        values[key] = toSi(t.number(row, "value"), unit);
    }
    for (const auto& key : required)
        if (!values.count(key))
            throw DataError(file.string() + ": missing parameter '" + key + "'");
    return values;
}

void requirePositive(const std::map<std::string, double>& v, const fs::path& file) {
    for (const auto& [key, value] : v)
        if (!(value > 0))
            throw DataError(file.string() + ": parameter '" + key + "' must be positive");
}

} // namespace

double toSi(double value, const std::string& unit) {
    if (unit == "mm")
        return value * kMPerMm;
    if (unit == "m" || unit == "kg" || unit == "kg*m2" || unit == "-" || unit == "rad")
        return value;
    if (unit == "deg")
        return value * kPi / 180.0; // (v * pi) / 180, as the data were always read
    throw DataError("unknown unit '" + unit + "'");
}

fs::path defaultDataDirectory() {
    if (const char* env = std::getenv("SPINELAB_DATA_DIR"); env && *env) {
        fs::path p(env);
        if (!fs::is_directory(p))
            throw DataError("SPINELAB_DATA_DIR=" + p.string() + " is not a directory");
        return p;
    }
    std::vector<fs::path> candidates;
    // Relative to the running program (<prefix>/bin/spinelab -> <prefix>/share/spinelab/data), so
    // a relocated or packaged installation finds its own data.
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec)
        candidates.push_back(exe.parent_path().parent_path() / "share" / "spinelab" / "data");
    candidates.emplace_back(SPINELAB_INSTALLED_DATA_DIR);
    candidates.emplace_back(SPINELAB_SOURCE_DATA_DIR);
    for (const auto& p : candidates)
        if (fs::is_regular_file(p / "vertebra_dimensions.csv", ec))
            return p;
    throw DataError(std::string("SpineLab data files not found (looked in ") +
                    SPINELAB_INSTALLED_DATA_DIR + " and " + SPINELAB_SOURCE_DATA_DIR +
                    "); set SPINELAB_DATA_DIR");
}

SpineSpec loadTemplateSpec(const fs::path& dataDir) {
    SpineSpec spec;
    for (const auto& name : templateLevelNames()) {
        LevelSpec level;
        level.name = name;
        level.region = *regionOfLevel(name);
        spec.levels.push_back(level);
    }

    loadDimensions(spec, dataDir / "vertebra_dimensions.csv");
    loadDiscs(spec, dataDir / "disc_heights.csv");
    loadMasses(spec, dataDir / "segment_masses.csv");

    const fs::path sagittalFile = dataDir / "sagittal_profile.csv";
    auto sag =
        loadParameters(sagittalFile, {"cervical_lordosis_C2_C7", "thoracic_kyphosis_T1_T12",
                                      "lumbar_lordosis_T12_S1", "pelvic_incidence", "pelvic_tilt"});
    spec.sagittal.cervicalLordosis = sag.at("cervical_lordosis_C2_C7");
    spec.sagittal.thoracicKyphosis = sag.at("thoracic_kyphosis_T1_T12");
    spec.sagittal.lumbarLordosis = sag.at("lumbar_lordosis_T12_S1");
    spec.sagittal.pelvicIncidence = sag.at("pelvic_incidence");
    spec.sagittal.pelvicTilt = sag.at("pelvic_tilt");

    const fs::path pelvisFile = dataDir / "pelvis_sacrum.csv";
    auto pel = loadParameters(pelvisFile, {"s1_endplate_width", "s1_endplate_depth",
                                           "sacrum_length", "sacrum_width", "sacrum_thickness",
                                           "pelvic_radius", "hip_width", "iliac_crest_width",
                                           "pelvis_height", "pelvis_depth", "dens_height"});
    requirePositive(pel, pelvisFile);
    auto& sacrum = spec.levels[static_cast<std::size_t>(spec.indexOf("Sacrum"))].dims;
    sacrum.endplateWidthUpper = sacrum.endplateWidthLower = pel.at("s1_endplate_width");
    sacrum.endplateDepthUpper = sacrum.endplateDepthLower = pel.at("s1_endplate_depth");
    sacrum.sacrumLength = pel.at("sacrum_length");
    sacrum.sacrumWidth = pel.at("sacrum_width");
    sacrum.sacrumThickness = pel.at("sacrum_thickness");
    auto& pelvis = spec.levels[static_cast<std::size_t>(spec.indexOf("Pelvis"))].dims;
    pelvis.pelvicRadius = pel.at("pelvic_radius");
    pelvis.hipWidth = pel.at("hip_width");
    pelvis.iliacCrestWidth = pel.at("iliac_crest_width");
    pelvis.pelvisHeight = pel.at("pelvis_height");
    pelvis.pelvisDepth = pel.at("pelvis_depth");
    spec.levels[static_cast<std::size_t>(spec.indexOf("C2"))].dims.densHeight =
        pel.at("dens_height");

    const fs::path subjectFile = dataDir / "subject.csv";
    auto subj = loadParameters(subjectFile, {"height", "mass"});
    requirePositive(subj, subjectFile);
    spec.subject.height = subj.at("height");
    spec.subject.mass = subj.at("mass");
    const CsvTable st = CsvTable::read(subjectFile);
    for (const auto& row : st.rows())
        if (st.field(row, "parameter") == "sex") {
            const std::string& s = st.field(row, "value");
            if (s == "male")
                spec.subject.sex = Sex::Male;
            else if (s == "female")
                spec.subject.sex = Sex::Female;
            else
                throw DataError(where(st, row) + "sex must be 'male' or 'female', not '" + s + "'");
        }
    return spec;
}

SpineSpec defaultSpineSpec() {
    return loadTemplateSpec(defaultDataDirectory());
}

} // namespace spine::engine
