// Assembly of internal/applied forces and of the tangent K_eff = cK K + cM M into the workspace:
// element kernels in chord form (beam_element.h), scattered straight into the 6x6 node blocks of
// the block tangent (ws.blockSolver, structure FeModel::blocks). The tangent includes the load
// stiffness of applied moments and follower forces (non-symmetric; FeModel::nonSymmetricTangent).
#pragma once

#include "engine/fe/fe_model.h"
#include "engine/fe/fe_state.h"
#include "engine/fe/fe_workspace.h"

namespace spine::engine {

struct FeAssembler {
    struct Options {
        bool tangent = true;
        double stiffnessFactor = 1; ///< cK
        double massFactor = 0;      ///< cM
        /// Also fill the scalar sparse upper triangle ws.K (free DOFs; slow: for checks and
        /// tests; a non-symmetric tangent is symmetrised there).
        bool sparseTangent = false;
    };

    /// Fills ws.fint, ws.fext, ws.energies (potential parts) and, if requested, the tangent, with
    /// the loads and springs of the state's inputs (FeLoadInputs). Returns false if any force is
    /// not finite. Allocates nothing.
    static bool assemble(const FeModel& model, const FeState& state, FeWorkspace& ws,
                         const Options& options);

    /// The implicit integrator's evaluation: as assemble() with the tangent cK K + cM M, except
    /// that the element forces and tangent of the last recorded evaluation are reused if
    /// `sameConfiguration` (the caller has checked that state's u, x and R are bitwise those of
    /// the record, sameAsLastEvaluation: a time step starts where the previous one ended) and
    /// cK, cM are those of the record; the spring and load terms are redone unless the load
    /// inputs (FeLoadInputs: load scale, the slots' attachments and values) are also the
    /// record's (then fint, fext and the load energies are kept: those of the record, left in
    /// the workspace since recordImplicitEvaluation).
    /// Invalidates the record (the factorisation that follows works in place). Returns true:
    /// non-finite forces show in the residual the caller forms from every entry of fint and fext
    /// (FeImplicitIntegrator checks its norm).
    static bool assembleImplicit(const FeModel& model, const FeState& state, FeWorkspace& ws,
                                 double cK, double cM, bool sameConfiguration);
    /// True if the last evaluation is recorded and state's u, x and R are bitwise its own.
    static bool sameAsLastEvaluation(const FeState& state, const FeWorkspace& ws);
    /// Records the evaluation just made by assembleImplicit (its blocks are not factorised) for
    /// the next step.
    static void recordImplicitEvaluation(const FeState& state, FeWorkspace& ws, double cK,
                                         double cM);

    /// Adds cM * M (lumped, spatial) to the block tangent.
    static void addMassToTangent(const FeModel& model, const FeState& state, double cM,
                                 FeWorkspace& ws);

    /// Adds cM * M (lumped, spatial) times vector `in` (6N) into `out` (6N).
    static void addMassTimes(const FeModel& model, const FeState& state, const Eigen::VectorXd& in,
                             double cM, Eigen::VectorXd& out);

    /// Kinetic energy 1/2 v^T M v.
    static double kineticEnergy(const FeModel& model, const FeState& state);

    /// out(6N) = K v (v 6N, only free DOFs used; fixed rows of out are 0) with the assembled
    /// block tangent (before it is factorised).
    static void tangentTimes(const FeModel& model, const FeWorkspace& ws, const Eigen::VectorXd& v,
                             Eigen::VectorXd& out);

    /// The assembled block tangent as a dense matrix over the free DOFs (permuted free numbering,
    /// as ws.rhs), non-symmetric terms included. For tests and checks.
    static Eigen::MatrixXd denseTangent(const FeModel& model, const FeWorkspace& ws);

    /// Copies the symmetric part of the assembled block tangent into ws.K.
    static void fillSparseTangent(const FeModel& model, FeWorkspace& ws);

    /// World point of an attachment in the current state.
    static Eigen::Vector3d pointOf(const FeModel& model, const FeState& state, const FeEnd& end);
};

} // namespace spine::engine
