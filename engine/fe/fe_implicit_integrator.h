// Implicit HHT-alpha (Newmark for alpha = 0) time integration with Newton-Raphson and the sparse
// LDL^T factorisation (symbolic analysis done once in the workspace). Rotations: the step unknown
// is the spatial rotation increment d, R_{n+1} = exp([d]) R_n, with Newmark on d; the spatial
// inertia R J R^T and the gyroscopic term are taken at the current iterate. Rayleigh damping C = aM
// + bK. step() allocates nothing; a diverging or NaN step is rolled back and reported.
#pragma once

#include "engine/fe/fe_model.h"
#include "engine/fe/fe_solve_report.h"
#include "engine/fe/fe_state.h"
#include "engine/fe/fe_workspace.h"

#include <vector>

namespace spine::engine {

struct FeImplicitOptions {
    double dt = 1e-3;               ///< s
    double alpha = 0;               ///< HHT alpha in [-1/3, 0] (0: trapezoidal Newmark)
    int maxIterations = 10;         ///< Newton iterations per step
    double tolerance = 1e-6;        ///< residual / reference force
    bool acceptUnconverged = false; ///< keep a finite, unconverged step (fixed-iteration real time)
};

class FeImplicitIntegrator {
public:
    FeImplicitIntegrator(const FeModel& model, const FeImplicitOptions& options);

    /// Computes the start-of-step forces and a consistent initial acceleration for `state`.
    void initialize(FeState& state, FeWorkspace& ws) const;
    /// Advances state by dt at the current load scale / spring targets.
    FeSolveReport step(FeState& state, FeWorkspace& ws) const;

    const FeImplicitOptions& options() const { return m_options; }

private:
    const FeModel& m_model;
    FeImplicitOptions m_options;
    double m_beta = 0.25;
    double m_gamma = 0.5;
    double m_size = 1e-3; ///< model extent (m), for the round-off convergence test
    /// Per node: 0 all DOFs free, 1 some fixed, 2 all fixed (the configuration update).
    std::vector<unsigned char> m_nodeFixity;
};

} // namespace spine::engine
