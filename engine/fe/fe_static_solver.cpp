#include "engine/fe/fe_static_solver.h"

#include "engine/fe/fe_assembler.h"
#include "engine/fe/fe_configuration.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace spine::engine {
namespace {

// Energy-norm test: the work of a Newton correction |delta . r| below this fraction of the work of
// the increment's first correction is convergence (quadratic Newton reaches it in a few iterations;
// a residual at round-off level, whose corrections are tiny, passes it too). Unlike an absolute
// displacement test it is independent of the element stiffness: stubby, very stiff disc elements
// have Newton corrections of 1e-12 m that still carry newtons of residual.
constexpr double kEnergyTolerance = 1e-20;
// The energy test alone is accepted only when the residual is also small against the load.
constexpr double kEnergyResidual = 1e-4;
// A residual that stops decreasing below this fraction of the reference force is at round-off.
constexpr double kStagnation = 1e-6;
// Line search: accept a step whose energy slope |delta . r(alpha)| is below this ratio of |delta .
// r(0)|.
constexpr double kSlopeRatio = 0.9;

double residualNorm(const FeModel& model, FeWorkspace& ws, double& ref) {
    ws.residual6n = ws.fext - ws.fint;
    FeConfiguration::maskFixed(model, ws.residual6n);
    ref = std::max({ws.fext.norm(), ws.fint.norm(), 1e-3 * ws.internalForceScale, 1e-12});
    return ws.residual6n.norm();
}

} // namespace

FeSolveReport FeStaticSolver::equilibrate(const FeModel& model, FeState& state, FeWorkspace& ws,
                                          const FeStaticOptions& options) {
    FeSolveReport rep;
    ws.backup.assign(state);
    FeConfiguration::imposeConstraints(model, state);
    FeAssembler::Options withK;
    FeAssembler::Options noK;
    noK.tangent = false;
    double r0 = -1;
    double energy0 = -1;
    double lastEnergy = INFINITY;
    double rPrev = INFINITY;
    for (int it = 0; it <= options.maxIterations; ++it) {
        const bool finite = FeAssembler::assemble(model, state, ws, withK);
        double ref = 0;
        const double rn = residualNorm(model, ws, ref);
        rep.residual = rn;
        if (!finite || !std::isfinite(rn)) {
            rep.status = FeStatus::Diverged;
            rep.message = "non-finite forces (NaN/Inf) during equilibrium iterations";
            break;
        }
        if (r0 < 0) {
            r0 = rn;
        }
        const bool energyConverged =
            it > 0 && lastEnergy <= kEnergyTolerance * energy0 && rn <= kEnergyResidual * ref;
        const bool stagnant = it > 0 && rn <= kStagnation * ref && rn >= 0.5 * rPrev;
        rPrev = rn;
        if (rn <= options.tolerance * ref || energyConverged || stagnant) {
            rep.status = FeStatus::Converged;
            return rep;
        }
        if (rn > 1e10 * std::max(r0, ref)) {
            rep.status = FeStatus::Diverged;
            rep.message = "residual diverged";
            break;
        }
        if (it == options.maxIterations) {
            rep.status = FeStatus::NotConverged;
            rep.message = "no convergence in " + std::to_string(options.maxIterations) +
                          " iterations (residual " + std::to_string(rn) + " N)";
            break;
        }
        ws.delta6n = ws.residual6n;
        if (!ws.blockSolver.factorizeAndSolve(model.blocks, ws.delta6n)) {
            rep.status = FeStatus::SingularTangent;
            rep.message = "singular tangent stiffness (unstable or under-constrained)";
            break;
        }
        if (!ws.delta6n.allFinite()) {
            rep.status = FeStatus::Diverged;
            rep.message = "non-finite Newton increment";
            break;
        }
        ++rep.iterations;
        lastEnergy = std::abs(ws.delta6n.dot(ws.residual6n));
        if (energy0 < 0) {
            energy0 = std::max(lastEnergy, 1e-300);
        }
        // Backtracking line search. A full Newton step is accepted when the residual decreases
        // or when the energy slope along the correction, delta . r(alpha), has dropped below
        // kSlopeRatio of its value at alpha = 0 (Crisfield): with stiff, stubby elements the
        // residual norm of a good Newton step often rises at first, and backtracking on it alone
        // crawled (alpha ~ 1/64) and then cut the load step back.
        ws.trial.assign(state);
        double alpha = 1.0;
        double best = -1;
        double bestAlpha = 1.0;
        const int tries = options.lineSearch ? 6 : 1;
        for (int k = 0; k < tries; ++k) {
            state.assign(ws.trial);
            FeConfiguration::applyIncrement6n(model, state, ws.delta6n, alpha);
            const bool ok = FeAssembler::assemble(model, state, ws, noK);
            double refT = 0;
            const double rt = ok ? residualNorm(model, ws, refT) : INFINITY;
            const double slope =
                std::isfinite(rt) ? std::abs(ws.delta6n.dot(ws.residual6n)) : INFINITY;
            if (std::isfinite(slope) && (best < 0 || slope < best)) {
                best = slope;
                bestAlpha = alpha;
            }
            if (std::isfinite(rt) && (rt < rn || slope <= kSlopeRatio * lastEnergy)) {
                bestAlpha = alpha;
                break;
            }
            alpha *= 0.5;
        }
        if (best < 0) {
            rep.status = FeStatus::Diverged;
            rep.message = "non-finite forces after every line-search trial";
            break;
        }
        if (bestAlpha != alpha) {
            state.assign(ws.trial);
            FeConfiguration::applyIncrement6n(model, state, ws.delta6n, bestAlpha);
        }
    }
    state.assign(ws.backup);
    return rep;
}

FeSolveReport FeStaticSolver::solve(const FeModel& model, FeState& state, FeWorkspace& ws,
                                    double targetScale, const FeStaticOptions& options) {
    FeSolveReport total;
    const double start = state.loadScale;
    FeState saved = state;
    const double span = targetScale - start;
    const double nominal = span / std::max(1, options.increments);
    double step = nominal;
    double done = 0;
    int cutbacks = 0;
    if (span == 0.0) {
        return equilibrate(model, state, ws, options);
    }
    while (std::abs(done) < std::abs(span) * (1 - 1e-12)) {
        if (std::abs(done + step) > std::abs(span)) {
            step = span - done;
        }
        const double previous = state.loadScale;
        state.loadScale = start + done + step;
        const FeSolveReport r = equilibrate(model, state, ws, options);
        total.iterations += r.iterations;
        total.residual = r.residual;
        if (r.ok()) {
            done += step;
            ++total.increments;
            // After a cut-back, grow the step back towards the nominal increment once an increment
            // converges easily (otherwise one hard increment would halve all the following ones).
            if (r.iterations <= std::max(2, options.maxIterations / 4)) {
                step = std::abs(2 * step) < std::abs(nominal) ? 2 * step : nominal;
            }
            continue;
        }
        state.loadScale = previous;
        if (++cutbacks > options.maxCutbacks) {
            state = saved;
            total.status = r.status;
            total.message = "load stepping failed at load scale " +
                            std::to_string(previous + step) + ": " + r.message;
            return total;
        }
        step *= 0.5;
    }
    total.status = FeStatus::Converged;
    return total;
}

} // namespace spine::engine
