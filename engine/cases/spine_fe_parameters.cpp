#include "engine/cases/spine_fe_parameters.h"

#include "engine/anatomy/csv_table.h"
#include "engine/anatomy/template_data.h"

namespace spine::engine {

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

} // namespace spine::engine
