// The mutable state of one FE simulation (owned by one thread): configuration, velocities,
// accelerations, time and the per-step inputs (load scale, the values and attachment points of
// the model's load slots, the prescribed values of the fixed DOFs).
#pragma once

#include "engine/fe/fe_model.h"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace spine::engine {

/// The inputs the load terms of an assembly depend on (besides the configuration): the load
/// scale and, per load slot of the model (FeModel::forces, moments, springs), where it acts and
/// its value. The model fixes how many slots there are and which are followers (a follower
/// force or moment turns with its node; moments and follower forces make the tangent
/// non-symmetric, FeModel::nonSymmetricTangent); everything here may change between steps without a
/// compile. A slot whose node is -1 is detached: it acts nowhere (the assembler ignores any other
/// node index outside the model too; checkInputs reports those).
struct FeLoadInputs {
    double loadScale = 1; ///< multiplies forces, moments, gravity, prescribed values
    /// Per force slot: the node and the point's offset in the node frame (m).
    std::vector<FeEnd> forceAt;
    /// Per force slot (N, times loadScale): in W for a dead force, in the node frame for a
    /// follower force (FeState::initial: R0^T times the spec's force).
    std::vector<Eigen::Vector3d> force;
    std::vector<int> momentNode; ///< per moment slot
    /// Per moment slot (N m, times loadScale): in W, or in the node frame for a follower moment.
    std::vector<Eigen::Vector3d> moment;
    /// Per virtual spring: the node and the attached point's offset in the node frame (m).
    std::vector<FeEnd> springAt;
    std::vector<Eigen::Vector3d> springTarget; ///< per virtual spring (m, W)
    std::vector<double> springStiffness;       ///< per virtual spring (N/m), 0 disables it

    /// Copy of the inputs of the same model, without allocating.
    void assignLoads(const FeLoadInputs& other);
    /// True if every input is bitwise the other's (same model).
    bool sameLoads(const FeLoadInputs& other) const;
};

struct FeState : FeLoadInputs {
    std::vector<Eigen::Vector3d> x; ///< node positions (m), always X0 + u
    /// Node displacements from the reference (m): the primary unknowns. Elements take their chords
    /// from u, not from x, so the round-off of absolute coordinates (1e-16 x 0.5 m) times the
    /// stiffness of short disc elements (1e12 N/m) does not floor the residual.
    std::vector<Eigen::Vector3d> u;
    std::vector<Eigen::Matrix3d> R; ///< node orientations R_WN
    Eigen::VectorXd v;              ///< 6N: linear velocity, spatial angular velocity per node
    Eigen::VectorXd a;              ///< 6N: linear, spatial angular acceleration
    double time = 0;                ///< s
    /// Per constrained node (FeModel::constrainedNodes, in that order): the values of its fixed
    /// DOFs (m, rad as FeConstraintSpec::value) reached at load scale 1; which DOFs are fixed is
    /// the model's (FeModel::fixed).
    std::vector<std::array<double, 6>> prescribed;

    /// The reference configuration at rest, with the given load scale; the inputs are the spec's
    /// loads, springs and prescribed values.
    static FeState initial(const FeModel& model, double loadScale = 0);

    /// Copy of the values of another state of the same model, without allocating.
    void assign(const FeState& other);
    /// The same without v and a (configuration, time, inputs).
    void assignConfiguration(const FeState& other);
    /// Time and inputs only (load inputs, prescribed values).
    void assignInputs(const FeState& other);

    /// The attachment of the world point p of the current configuration to a node: the node and
    /// p's offset in the node frame, R^T (p - x) (a grab point for springAt or forceAt).
    FeEnd attachment(int node, const Eigen::Vector3d& p) const;
    /// The prescribed values of a constrained node (FeModel::constrainedNodes); nullptr if the
    /// node has no fixed DOF.
    std::array<double, 6>* prescribedOf(const FeModel& model, int node);
    /// Empty if every input fits the model (slot counts, nodes in range or detached, finite
    /// values, stiffness >= 0), else the first problem, naming the field (e.g. "springAt[0].node
    /// 700 is not a node of the model").
    std::string checkInputs(const FeModel& model) const;
};

} // namespace spine::engine
