// Per-step outputs of the spine model: vertebra poses and motions from the initial state, disc
// forces and moments in the disc frame, ligament tensions, reactions at constraints, energies.
#pragma once

#include "engine/cases/spine_fe_model.h"
#include "engine/fe/fe_model.h"
#include "engine/fe/fe_state.h"
#include "engine/fe/fe_workspace.h"

#include <string>
#include <vector>

namespace spine::engine {

struct VertebraResult {
    std::string name;
    Eigen::Vector3d position = Eigen::Vector3d::Zero(); ///< m, body centre in W
    Eigen::Matrix3d orientation = Eigen::Matrix3d::Identity();
    Eigen::Vector3d translation = Eigen::Vector3d::Zero(); ///< m, from the initial state
    Eigen::Vector3d rotation = Eigen::Vector3d::Zero();    ///< rad, rotation vector R R0^T (in W)
};

/// Section forces that the upper vertebra transmits through the disc (mid-height element), in the
/// disc frame (X anterior, Y superior along the disc, Z right).
struct DiscResult {
    std::string name;
    double axialForce = 0;    ///< N, tension positive (compression negative)
    double shearAnterior = 0; ///< N
    double shearLateral = 0;  ///< N (to the right)
    double torsion = 0;       ///< N m, about Y
    double lateralMoment = 0; ///< N m, about X
    double flexionMoment = 0; ///< N m, about Z (positive: extension, ISB right-hand rule)
};

struct LigamentResult {
    std::string name;
    double tension = 0; ///< N (0 when slack)
    double strain = 0;  ///< (l - L0) / L0
};

struct ReactionResult {
    std::string node;
    Eigen::Vector3d force = Eigen::Vector3d::Zero();  ///< N, on the model from the support
    Eigen::Vector3d moment = Eigen::Vector3d::Zero(); ///< N m, about the node
};

struct SpineResults {
    std::vector<VertebraResult> vertebrae;
    std::vector<DiscResult> discs;
    std::vector<LigamentResult> ligaments;
    std::vector<ReactionResult> reactions;
    FeEnergies energies;
};

struct SpineFeResults {
    /// Evaluates the outputs (allocates; call from a non-real-time thread or keep `out` reused).
    static void compute(const SpineFeModel& spine, const FeModel& model, const FeState& state,
                        FeWorkspace& ws, SpineResults& out);
};

} // namespace spine::engine
