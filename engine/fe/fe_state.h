// The mutable state of one FE simulation (owned by one thread): configuration, velocities,
// accelerations, time, load scale and the haptic spring inputs.
#pragma once

#include "engine/fe/fe_model.h"

#include <Eigen/Core>

#include <vector>

namespace spine::engine {

struct FeState {
    std::vector<Eigen::Vector3d> x; ///< node positions (m), always X0 + u
    /// Node displacements from the reference (m): the primary unknowns. Elements take their chords
    /// from u, not from x, so the round-off of absolute coordinates (1e-16 x 0.5 m) times the
    /// stiffness of short disc elements (1e12 N/m) does not floor the residual.
    std::vector<Eigen::Vector3d> u;
    std::vector<Eigen::Matrix3d> R; ///< node orientations R_WN
    Eigen::VectorXd v;              ///< 6N: linear velocity, spatial angular velocity per node
    Eigen::VectorXd a;              ///< 6N: linear, spatial angular acceleration
    double time = 0;                ///< s
    double loadScale = 1;           ///< multiplies forces, moments, gravity, prescribed values
    std::vector<Eigen::Vector3d> springTarget; ///< per virtual spring (m, W)
    std::vector<double> springStiffness;       ///< per virtual spring (N/m), 0 disables it

    /// The reference configuration at rest, with the given load scale.
    static FeState initial(const FeModel& model, double loadScale = 0);

    /// Copy of the values of another state of the same model, without allocating.
    void assign(const FeState& other);
    /// The same without v and a (configuration, time, load scale, spring inputs).
    void assignConfiguration(const FeState& other);
    /// Time, load scale and spring inputs only.
    void assignInputs(const FeState& other);
};

} // namespace spine::engine
