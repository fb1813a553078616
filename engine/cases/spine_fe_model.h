// The beam FE model of the spine (chapter 4.2) built from a SpineAnatomy: rigid vertebrae (one
// 6-DOF node each, carrying the landmarks A-E), discs from B of the upper to A of the lower
// vertebra as several cylinder-type beams (I_y, I_z from the disc's elliptical cross-section; E
// from the disc's bending stiffness K_f and G J from its torsional stiffness K_t by beam analogy, K
// = E I / h, K_t = G J / h), tension-only ligaments C-C, D-D, E-E, and a quasi-rigid sacrum-pelvis
// beam.
#pragma once

#include "engine/anatomy/spine_anatomy.h"
#include "engine/cases/spine_fe_parameters.h"
#include "engine/fe/fe_model_spec.h"

#include <string>
#include <vector>

namespace spine::engine {

struct SpineFeOptions {
    std::string topLevel = "T1"; ///< most cranial level of the model (C1..L5); the pelvis closes it
    int elementsPerDisc = 0;     ///< beams per disc; 0: the parameters' default
    bool ligaments = true;
};

struct SpineFeDisc {
    std::string name;
    int upperBody = -1; ///< index into SpineFeModel::bodies
    int lowerBody = -1;
    int firstBeam = -1; ///< index into spec.beams
    int beamCount = 0;
    double height = 0; ///< m, B-A distance
    double E = 0, G = 0, A = 0, Iy = 0, Iz = 0, J = 0;
};

struct SpineFeLigament {
    std::string name; ///< e.g. "L4-L5 E-E"
    int truss = -1;   ///< index into spec.trusses
};

struct SpineFeBody {
    std::string name; ///< level name
    int node = -1;    ///< node index in spec.nodes
    int anatomyIndex = -1;
};

struct SpineFeModel {
    FeModelSpec spec;
    std::vector<SpineFeBody> bodies; ///< cranial to caudal, ending Sacrum, Pelvis
    std::vector<SpineFeDisc> discs;
    std::vector<SpineFeLigament> ligaments;
    int sacropelvicBeam = -1;

    int bodyIndex(std::string_view name) const;   ///< -1 if absent
    int nodeOf(std::string_view levelName) const; ///< throws std::out_of_range
    /// World point of a vertebra landmark ('A'..'E') or "centre", at the reference configuration.
    Eigen::Vector3d landmark(std::string_view levelName, char point) const;

    /// Fix all six DOFs of the pelvis.
    void fixPelvis();
    /// Constrain T1 (or `level`) in the two horizontal translations X and Z (prone patient).
    void constrainHorizontal(std::string_view level = "T1");

    std::vector<Landmarks> landmarksWorld; ///< per body, reference configuration
};

/// Builds the beam model. Throws FeModelError naming a missing level or parameter.
SpineFeModel buildSpineFeModel(const SpineAnatomy& anatomy, const SpineFeParameters& parameters,
                               const SpineFeOptions& options = {});

} // namespace spine::engine
