// Outcome of a solver call: converged or not, iterations, final residual, and a message on failure.
#pragma once

#include <string>

namespace spine::engine {

enum class FeStatus {
    Converged,
    NotConverged,    ///< iteration limit reached (state rolled back)
    Diverged,        ///< residual grew without bound or became NaN (state rolled back)
    SingularTangent, ///< factorisation failed (state rolled back)
    Cancelled,       ///< stopped on request between steps (solveSpineCase with a SolveControl)
};

struct FeSolveReport {
    FeStatus status = FeStatus::Converged;
    int iterations = 0;  ///< Newton iterations in total
    int increments = 0;  ///< load increments / time steps taken
    double residual = 0; ///< N (norm of the free-DOF residual)
    std::string message; ///< empty when converged
    bool ok() const { return status == FeStatus::Converged; }
};

} // namespace spine::engine
