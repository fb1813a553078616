// Default material parameters of the spine beam model, read from resources/data/fe/*.csv (each row
// carries its citation): disc rotational stiffness per level and DOF, ligament stiffness per level,
// and a few model constants.
#pragma once

#include <filesystem>
#include <map>
#include <string>

namespace spine::engine {

struct DiscStiffness {
    double flexionExtension = 0; ///< N m/rad (K_f, beam analogy -> E)
    double lateralBending = 0;   ///< N m/rad (reported; the beam's value follows from the geometry)
    double axialRotation = 0;    ///< N m/rad (K_t, beam analogy -> G)
};

struct LigamentStiffness {
    double cc = 0; ///< N/m, left transverse processes (C-C)
    double dd = 0; ///< N/m, right transverse processes (D-D)
    double ee = 0; ///< N/m, spinous processes (E-E)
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

    /// Reads disc_stiffness.csv, ligament_stiffness.csv and fe_defaults.csv from `dir`
    /// (resources/data/fe). Throws DataError naming the file, line and field.
    static SpineFeParameters load(const std::filesystem::path& dir);
    /// load(defaultDataDirectory() / "fe").
    static SpineFeParameters loadDefault();
};

} // namespace spine::engine
