// Per-thread scratch memory of the solvers, allocated once for a model: the tangent matrix, its
// factorisation (symbolic analysis done here, once), force vectors and a backup state for rollback.
#pragma once

#include "engine/fe/block_ldlt.h"
#include "engine/fe/fe_model.h"
#include "engine/fe/fe_state.h"

#include <Eigen/Core>

namespace spine::engine {

struct FeEnergies {
    double strain = 0;   ///< J, beams and trusses
    double spring = 0;   ///< J, virtual springs
    double external = 0; ///< J, potential of the conservative applied loads (-work)
    double kinetic = 0;  ///< J
    double total() const { return strain + spring + external + kinetic; }
};

struct FeWorkspace {
    explicit FeWorkspace(const FeModel& model);

    /// The tangent as 6x6 node blocks (FeModel::blocks), assembled in place, then factorised in
    /// place by the solvers (the fast path).
    BlockLdlt blockSolver;
    /// The tangent as a scalar sparse upper triangle in the permuted free-DOF numbering; filled
    /// only on request (FeAssembler::Options::sparseTangent; checks and tests).
    FeModel::SparseMatrix K;
    Eigen::VectorXd fint; ///< 6N internal forces (elements + springs)
    Eigen::VectorXd fext; ///< 6N applied loads (scaled by loadScale)
    /// 6N: the beams' and trusses' part of fint (in fint instead if elementsInFint).
    Eigen::VectorXd fintElements;
    Eigen::VectorXd rhs;        ///< free DOFs
    Eigen::VectorXd delta;      ///< free DOFs
    Eigen::VectorXd stepDelta;  ///< free DOFs, increment over a time step
    Eigen::VectorXd residual6n; ///< 6N residual (fixed DOFs 0), the block solver's right side
    Eigen::VectorXd delta6n;    ///< 6N Newton correction (fixed DOFs 0)
    Eigen::VectorXd step6n;     ///< 6N increment over a time step (fixed DOFs 0)
    Eigen::VectorXd work6n;     ///< 6N scratch
    Eigen::VectorXd work6n2;    ///< 6N scratch
    Eigen::VectorXd fintPrev;   ///< 6N, internal forces at the start of the step (explicit)
    /// 6N: fext - fint - damping forces at the start of the step (the implicit HHT term).
    Eigen::VectorXd forcePrev;
    /// 6N: the same at the implicit step's last evaluation (swapped with forcePrev on success).
    Eigen::VectorXd forceNew;
    /// 6N: the stiffness-proportional damping forces at the current iterate (implicit, with
    /// stiffness damping), scratch.
    Eigen::VectorXd dampNew;
    /// 6N: J alpha + w x J w at the rotations of the anisotropic nodes (FeModel::
    /// anisotropicNodes), 0 elsewhere (the implicit residual).
    Eigen::VectorXd gyro6n;
    /// 6N: the mass-proportional damping ra J w at the rotations of the anisotropic nodes, 0
    /// elsewhere (the implicit residual without stiffness-proportional damping).
    Eigen::VectorXd dampGyro6n;
    FeState backup; ///< rollback copy
    FeState trial;  ///< line-search copy
    FeEnergies energies;
    /// The implicit integrator's last evaluation (FeAssembler::assembleImplicit): configuration,
    /// tangent factors and load inputs. The next step's first iteration is at the same
    /// configuration and reuses the element forces and tangent blocks.
    struct Evaluation {
        bool valid = false;
        double cK = 0, cM = 0, strain = 0, forceScale = 0;
        std::vector<Eigen::Vector3d> u, x;
        std::vector<Eigen::Matrix3d> R;
        FeLoadInputs loads;
    } lastEvaluation;
    /// The element forces are held by fint, not fintElements (no active spring: the assembler
    /// swaps the vectors instead of copying; fintElements is then stale).
    bool elementsInFint = false;
    /// N: root sum of squares of the element end forces (a reference for convergence tests when
    /// the loads are internal, e.g. a follower load, and fext and the reactions vanish).
    double internalForceScale = 0;
};

} // namespace spine::engine
