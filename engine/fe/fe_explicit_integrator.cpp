#include "engine/fe/fe_explicit_integrator.h"

#include "engine/fe/fe_assembler.h"
#include "engine/fe/fe_configuration.h"
#include "engine/fe/so3.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace spine::engine {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

// Accelerations from the net force f (6N) at the state's velocity: M a = f - gyro.
void accelerations(const FeModel& model, FeState& s, const Eigen::VectorXd& f, double massScale) {
    for (std::size_t n = 0; n < model.X0.size(); ++n) {
        const auto i = static_cast<Eigen::Index>(6 * n);
        const double m = model.mass[n];
        s.a.segment<3>(i) = m > 0 ? Vector3d(f.segment<3>(i) / (m * massScale)) : Vector3d::Zero();
        const double j = model.isotropicInertia[n];
        if (j >= 0) { // J = j I: no gyroscopic moment
            s.a.segment<3>(i + 3) =
                j > 0 ? Vector3d(f.segment<3>(i + 3) / (j * massScale)) : Vector3d::Zero();
            continue;
        }
        const Matrix3d Jw = s.R[n] * model.inertiaBody[n] * s.R[n].transpose();
        const Matrix3d Jinv = s.R[n] * model.inertiaBodyInv[n] * s.R[n].transpose();
        const Vector3d w = s.v.segment<3>(i + 3);
        s.a.segment<3>(i + 3) = Jinv * (f.segment<3>(i + 3) - w.cross(Jw * w)) / massScale;
    }
    FeConfiguration::maskFixed(model, s.a);
}

} // namespace

FeExplicitIntegrator::FeExplicitIntegrator(const FeModel& model, double dt)
    : m_model(model), m_dt(dt) {}

double FeExplicitIntegrator::stableTimeStep(const FeModel& model, const FeState& state,
                                            FeWorkspace& ws) {
    FeAssembler::Options opt;
    FeAssembler::assemble(model, state, ws, opt);
    const int nf = model.freeDofCount();
    Eigen::VectorXd inv(nf);
    for (int f = 0; f < nf; ++f) {
        const int d = model.freeToDof[static_cast<std::size_t>(f)];
        const auto n = static_cast<std::size_t>(d / 6);
        double m = model.mass[n];
        if (d % 6 >= 3) {
            const Eigen::SelfAdjointEigenSolver<Matrix3d> es(model.inertiaBody[n]);
            m = es.eigenvalues().minCoeff();
        }
        if (!(m > 0)) {
            return 0.0;
        }
        inv(f) = 1.0 / std::sqrt(m);
    }
    // Gershgorin row sums of |M^-1/2 K M^-1/2| over the free DOFs, from the node blocks.
    Eigen::VectorXd row = Eigen::VectorXd::Zero(nf);
    const FeBlockStructure& bs = model.blocks;
    auto add = [&](int rowNode, int colNode, const BlockLdlt::Matrix6d& B, bool both) {
        for (int i = 0; i < 6; ++i) {
            const int fi = model.dofToFree[static_cast<std::size_t>(6 * rowNode + i)];
            for (int j = 0; j < 6; ++j) {
                const int fj = model.dofToFree[static_cast<std::size_t>(6 * colNode + j)];
                if (fi < 0 || fj < 0) {
                    continue;
                }
                const double v = std::abs(B(i, j)) * inv(fi) * inv(fj);
                row(fi) += v;
                if (both) {
                    row(fj) += v;
                }
            }
        }
    };
    for (int p = 0; p < bs.positions; ++p) {
        const int n = bs.order[static_cast<std::size_t>(p)];
        add(n, n, ws.blockSolver.assembled(p), false);
        for (int k = bs.nbrStart[static_cast<std::size_t>(p)];
             k < bs.nbrStart[static_cast<std::size_t>(p) + 1]; ++k) {
            const int a =
                bs.order[static_cast<std::size_t>(bs.nbrPos[static_cast<std::size_t>(k)])];
            add(a, n, ws.blockSolver.assembled(bs.nbrBlock[static_cast<std::size_t>(k)]), true);
        }
    }
    const double lambda = row.maxCoeff();
    return lambda > 0 ? 2.0 / std::sqrt(lambda) : INFINITY;
}

void FeExplicitIntegrator::initialize(FeState& state, FeWorkspace& ws) const {
    FeAssembler::Options opt;
    opt.tangent = false;
    FeConfiguration::imposeConstraints(m_model, state);
    FeAssembler::assemble(m_model, state, ws, opt);
    ws.fintPrev = ws.fint;
    ws.work6n = ws.fext - ws.fint;
    FeAssembler::addMassTimes(m_model, state, state.v, -m_model.spec().rayleighAlpha, ws.work6n);
    accelerations(m_model, state, ws.work6n, 1.0);
}

FeSolveReport FeExplicitIntegrator::step(FeState& state, FeWorkspace& ws) const {
    FeSolveReport rep;
    rep.increments = 1;
    const double dt = m_dt;
    const double ra = m_model.spec().rayleighAlpha;
    const double rb = m_model.spec().rayleighBeta;
    ws.backup.assign(state);
    ws.work6n2 = ws.fintPrev;

    // Displacement update (eq. 9).
    for (std::size_t n = 0; n < state.x.size(); ++n) {
        const auto i = static_cast<Eigen::Index>(6 * n);
        Vector3d dx = dt * state.v.segment<3>(i) + 0.5 * dt * dt * state.a.segment<3>(i);
        Vector3d dth = dt * state.v.segment<3>(i + 3) + 0.5 * dt * dt * state.a.segment<3>(i + 3);
        for (int k = 0; k < 3; ++k) {
            if (m_model.dofToFree[6 * n + static_cast<std::size_t>(k)] < 0) {
                dx(k) = 0;
            }
            if (m_model.dofToFree[6 * n + 3 + static_cast<std::size_t>(k)] < 0) {
                dth(k) = 0;
            }
        }
        state.u[n] += dx;
        state.x[n] = m_model.X0[n] + state.u[n];
        if (dth.squaredNorm() > 0) {
            state.R[n] = expSo3(dth) * state.R[n];
        }
    }
    state.time += dt;
    FeConfiguration::imposeConstraints(m_model, state);
    // Half-step velocity.
    state.v += 0.5 * dt * state.a;

    FeAssembler::Options opt;
    opt.tangent = false;
    const bool finite = FeAssembler::assemble(m_model, state, ws, opt);
    // Net force (eq. 10) with damping at the half-step velocity; the mass-proportional part is
    // treated implicitly: (1 + ra dt/2) M a = f - ra M v*.
    ws.work6n = ws.fext - ws.fint - (rb / dt) * (ws.fint - ws.work6n2);
    FeAssembler::addMassTimes(m_model, state, state.v, -ra, ws.work6n);
    accelerations(m_model, state, ws.work6n, 1.0 + 0.5 * dt * ra);
    state.v += 0.5 * dt * state.a;
    FeConfiguration::maskFixed(m_model, state.v);
    ws.fintPrev = ws.fint;
    if (!finite || !state.v.allFinite() || !state.a.allFinite()) {
        state.assign(ws.backup);
        ws.fintPrev = ws.work6n2;
        rep.status = FeStatus::Diverged;
        rep.message =
            "explicit step produced non-finite values (time step above the stable limit?)";
    }
    return rep;
}

} // namespace spine::engine
