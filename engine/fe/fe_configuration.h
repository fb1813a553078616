// Configuration updates shared by the solvers: applying a free-DOF increment (x += dx,
// R = exp([dth]) R), imposing the prescribed DOFs at a load scale, and the free-DOF residual.
#pragma once

#include "engine/fe/fe_model.h"
#include "engine/fe/fe_state.h"

#include <Eigen/Core>

namespace spine::engine {

struct FeConfiguration {
    /// Applies alpha * delta (free DOFs, permuted numbering) to the state's configuration.
    static void applyIncrement(const FeModel& model, FeState& state, const Eigen::VectorXd& delta,
                               double alpha);
    /// The same with a 6N node-major increment (fixed entries ignored).
    static void applyIncrement6n(const FeModel& model, FeState& state,
                                 const Eigen::VectorXd& delta6n, double alpha);
    /// Zeroes the entries of the fixed DOFs of a 6N vector.
    static void maskFixed(const FeModel& model, Eigen::VectorXd& v6n);
    /// Sets the constrained DOFs to their prescribed values (state.prescribed) at
    /// state.loadScale.
    static void imposeConstraints(const FeModel& model, FeState& state);
    /// Gathers r = fext - fint (6N) into free DOFs.
    static void gatherResidual(const FeModel& model, const Eigen::VectorXd& full6n,
                               Eigen::VectorXd& free);
};

} // namespace spine::engine
