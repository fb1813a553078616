// The material parameters of the spine beam model: disc rotational stiffness per level and DOF,
// ligament stiffness per level, and a few model constants. The defaults are read from
// resources/data/fe/*.csv (each row carries its citation); a project keeps the set its solves use,
// with the names and fingerprints of the data files it was read from (docs/project.md), so a
// result is reproducible from the project alone.
#pragma once

#include "engine/document/file_fingerprint.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace spine::engine {

struct DiscStiffness {
    double flexionExtension = 0; ///< N m/rad (K_f, beam analogy -> E)
    double lateralBending = 0;   ///< N m/rad (reported; the beam's value follows from the geometry)
    double axialRotation = 0;    ///< N m/rad (K_t, beam analogy -> G)
    bool operator==(const DiscStiffness&) const = default;
};

struct LigamentStiffness {
    double cc = 0; ///< N/m, left transverse processes (C-C)
    double dd = 0; ///< N/m, right transverse processes (D-D)
    double ee = 0; ///< N/m, spinous processes (E-E)
    bool operator==(const LigamentStiffness&) const = default;
};

/// A data file a parameter set was read from: its name in the data directory and its fingerprint
/// when read.
struct FeDataSource {
    std::string file; ///< e.g. "disc_stiffness.csv"
    FileFingerprint fingerprint;
    bool operator==(const FeDataSource&) const = default;
};

/// A parameter set that cannot be read from JSON; what() names the origin and the field.
class FeParametersError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct SpineFeParameters {
    std::map<std::string, DiscStiffness> discs;         ///< by disc name ("L4-L5")
    std::map<std::string, LigamentStiffness> ligaments; ///< by disc name
    double discDensity = 1100;                          ///< kg/m^3
    double discPoisson = 0.45;
    double discShearCoefficient = 0.9; ///< Timoshenko kappa of the disc beams (0: Euler-Bernoulli)
    double sacropelvicE = 12e9;        ///< Pa
    double sacropelvicRadius = 0.03;   ///< m
    int elementsPerDisc = 28;
    double ligamentToeStrain = 0.03; ///< strain at the end of the ligaments' toe region
    /// The data files the values were read from (empty if they were not read from files).
    std::vector<FeDataSource> sources;

    bool operator==(const SpineFeParameters&) const = default;

    /// Reads disc_stiffness.csv, ligament_stiffness.csv and fe_defaults.csv from `dir`
    /// (resources/data/fe). Throws DataError naming the file, line and field.
    static SpineFeParameters load(const std::filesystem::path& dir);
    /// load(defaultDataDirectory() / "fe").
    static SpineFeParameters loadDefault();

    /// The sources whose file in `dir` is missing or differs from its fingerprint (by file name).
    std::vector<std::string> changedSources(const std::filesystem::path& dir) const;
};

/// The parameter set as JSON (an object; SI values in keys that name their unit, read back bit
/// for bit; docs/project.md, "fe_parameters").
nlohmann::ordered_json feParametersJson(const SpineFeParameters& p);
/// Reads feParametersJson's object. Messages read "<origin>: <fieldPrefix><field>: ...".
/// Throws FeParametersError.
SpineFeParameters feParametersFromDocument(const nlohmann::json& j, const std::string& origin,
                                           const std::string& fieldPrefix);

} // namespace spine::engine
