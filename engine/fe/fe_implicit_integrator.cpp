#include "engine/fe/fe_implicit_integrator.h"

#include "engine/fe/fe_assembler.h"
#include "engine/fe/fe_configuration.h"
#include "engine/fe/fe_simd.h"
#include "engine/fe/so3.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace spine::engine {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

void zeroFixed(const FeModel& model, Eigen::VectorXd& v) {
    FeConfiguration::maskFixed(model, v);
}

} // namespace

FeImplicitIntegrator::FeImplicitIntegrator(const FeModel& model, const FeImplicitOptions& options)
    : m_model(model), m_options(options) {
    m_options.alpha = std::clamp(m_options.alpha, -1.0 / 3.0, 0.0);
    m_beta = 0.25 * (1 - m_options.alpha) * (1 - m_options.alpha);
    m_gamma = 0.5 - m_options.alpha;
    for (const Eigen::Vector3d& x : model.X0) {
        m_size = std::max(m_size, (x - model.X0.front()).norm());
    }
}

void FeImplicitIntegrator::initialize(FeState& state, FeWorkspace& ws) const {
    FeAssembler::Options opt;
    FeConfiguration::imposeConstraints(m_model, state);
    FeAssembler::assemble(m_model, state, ws, opt);
    // Damping force C v.
    FeAssembler::tangentTimes(m_model, ws, state.v, ws.work6n2);
    ws.dampNew = m_model.spec().rayleighBeta * ws.work6n2;
    FeAssembler::addMassTimes(m_model, state, state.v, m_model.spec().rayleighAlpha, ws.dampNew);
    // The start-of-step term of the HHT residual, and the consistent initial acceleration
    // (lumped mass): M a = fext - fint - C v - gyro.
    ws.forcePrev = ws.fext - ws.fint - ws.dampNew;
    const Eigen::VectorXd& f0 = ws.forcePrev;
    for (std::size_t n = 0; n < m_model.X0.size(); ++n) {
        const auto i = static_cast<Eigen::Index>(6 * n);
        const double m = m_model.mass[n];
        state.a.segment<3>(i) = m > 0 ? Vector3d(f0.segment<3>(i) / m) : Vector3d::Zero();
        const Matrix3d Jw = state.R[n] * m_model.inertiaBody[n] * state.R[n].transpose();
        const Matrix3d Jinv = state.R[n] * m_model.inertiaBodyInv[n] * state.R[n].transpose();
        const Vector3d w = state.v.segment<3>(i + 3);
        state.a.segment<3>(i + 3) = Jinv * (f0.segment<3>(i + 3) - w.cross(Jw * w));
    }
    zeroFixed(m_model, state.a);
    zeroFixed(m_model, state.v);
}

namespace {

struct NewmarkCoefficients {
    double dt, al, b, g, ra, rb, bdt2, c2;
};

struct ResidualNorms {
    double r2 = 0, fext2 = 0, fint2 = 0, inertia2 = 0;
};

// Newmark kinematics from the step increment (fixed DOFs: 0).
SPINE_FE_HOT void newmarkKinematics(const FeModel& model, const NewmarkCoefficients& c,
                                    const FeState& s0, FeState& state, const Eigen::VectorXd& D) {
    const double* __restrict mask = model.freeMask.data();
    const double* __restrict d = D.data();
    const double* __restrict v0 = s0.v.data();
    const double* __restrict a0 = s0.a.data();
    double* __restrict v = state.v.data();
    double* __restrict a = state.a.data();
    const auto n = static_cast<std::size_t>(D.size());
    const double ib = 1.0 / c.bdt2;
    const double dt = c.dt;
    const double c2 = c.c2;
    const double g1 = dt * (1 - c.g);
    const double g = dt * c.g;
    for (std::size_t i = 0; i < n; ++i) {
        const double a1 = (d[i] - dt * v0[i] - c2 * a0[i]) * ib;
        a[i] = mask[i] * a1;
        v[i] = mask[i] * (v0[i] + (g1 * a0[i] + g * a1));
    }
}

// The inertia M a + gyro (lumped: FeModel::massDiagonal per DOF, the full J and its gyroscopic
// moment only at the anisotropic nodes, ws.gyro6n), the damping forces damp = the stiffness part
// (ws.dampNew, if StiffnessDamping) + the mass-proportional ra M v (its anisotropic part from
// ws.dampGyro6n), f = fext - fint - damp (stored in ws.forceNew: the next step's forcePrev), the
// HHT residual r = (1+al) f - al f_n - inertia (f_n = ws.forcePrev; fixed DOFs 0), and the norms
// of the residual and of the reference forces: one vector pass over the DOFs.
template <bool StiffnessDamping>
SPINE_FE_INLINE ResidualNorms newmarkResidual(const FeModel& model, const NewmarkCoefficients& c,
                                              const FeState& state, FeWorkspace& ws) {
    const double* __restrict v = state.v.data();
    const double* __restrict a = state.a.data();
    double* __restrict gyro = ws.gyro6n.data();
    // The damping read: dampNew (stiffness part) or the anisotropic part alone.
    double* __restrict damp = StiffnessDamping ? ws.dampNew.data() : ws.dampGyro6n.data();
    for (const int node : model.anisotropicNodes) {
        const auto n = static_cast<std::size_t>(node);
        const std::size_t i = 6 * n;
        const Matrix3d Jw = state.R[n] * model.inertiaBody[n] * state.R[n].transpose();
        const Vector3d w(v[i + 3], v[i + 4], v[i + 5]);
        const Vector3d al3(a[i + 3], a[i + 4], a[i + 5]);
        const Vector3d Jv = Jw * w;
        const Vector3d in = Jw * al3 + w.cross(Jv);
        for (int k = 0; k < 3; ++k) {
            gyro[i + 3 + k] = in(k);
            if constexpr (StiffnessDamping) {
                damp[i + 3 + k] += c.ra * Jv(k);
            } else {
                damp[i + 3 + k] = c.ra * Jv(k);
            }
        }
    }
    // Four entries at a time (6N is a multiple of 4 or of 2: a 2-wide tail).
    const double* mask = model.freeMask.data();
    const double* md = model.massDiagonal.data();
    const double* fext = ws.fext.data();
    const double* fint = ws.fint.data();
    const double* fP = ws.forcePrev.data();
    double* f = ws.forceNew.data();
    double* r = ws.residual6n.data();
    const double al1 = 1 + c.al;
    const double al = c.al;
    const double ra = c.ra;
    using simd::load4;
    simd::D4 r2 = {0, 0, 0, 0}, fe2 = r2, fi2 = r2, in2 = r2;
    const std::size_t nq = static_cast<std::size_t>(ws.residual6n.size());
    std::size_t q = 0;
    for (; q + 4 <= nq; q += 4) {
        const simd::D4 m = load4(md + q);
        const simd::D4 fe = load4(fext + q);
        const simd::D4 fi = load4(fint + q);
        const simd::D4 in = m * load4(a + q) + load4(gyro + q);
        const simd::D4 fq = fe - fi - (load4(damp + q) + (ra * m) * load4(v + q));
        simd::store4(f + q, fq);
        const simd::D4 rq = load4(mask + q) * (al1 * fq - in - al * load4(fP + q));
        simd::store4(r + q, rq);
        r2 += rq * rq;
        fe2 += fe * fe;
        fi2 += fi * fi;
        in2 += in * in;
    }
    ResidualNorms out;
    out.r2 = (r2[0] + r2[1]) + (r2[2] + r2[3]);
    out.fext2 = (fe2[0] + fe2[1]) + (fe2[2] + fe2[3]);
    out.fint2 = (fi2[0] + fi2[1]) + (fi2[2] + fi2[3]);
    out.inertia2 = (in2[0] + in2[1]) + (in2[2] + in2[3]);
    for (; q < nq; ++q) {
        const double in = md[q] * a[q] + gyro[q];
        f[q] = fext[q] - fint[q] - (damp[q] + (ra * md[q]) * v[q]);
        const double rq = mask[q] * (al1 * f[q] - in - al * fP[q]);
        r[q] = rq;
        out.r2 += rq * rq;
        out.fext2 += fext[q] * fext[q];
        out.fint2 += fint[q] * fint[q];
        out.inertia2 += in * in;
    }
    return out;
}

SPINE_FE_HOT ResidualNorms newmarkResidualStiffnessDamping(const FeModel& model,
                                                           const NewmarkCoefficients& c,
                                                           const FeState& state, FeWorkspace& ws) {
    return newmarkResidual<true>(model, c, state, ws);
}

SPINE_FE_HOT ResidualNorms newmarkResidualMassDamping(const FeModel& model,
                                                      const NewmarkCoefficients& c,
                                                      const FeState& state, FeWorkspace& ws) {
    return newmarkResidual<false>(model, c, state, ws);
}

// R = expSo3(theta) R0 (so3.h: the same Rodrigues coefficients and terms) with the
// columns of exp as padded 4-vectors: col k of R = e0 R0(0, k) + e1 R0(1, k) + e2 R0(2, k).
// R and R0: column-major 3x3 (distinct).
SPINE_FE_INLINE void rotate(const double* __restrict theta, const double* __restrict R0,
                            double* __restrict R) {
    using simd::V4;
    const double x = theta[0];
    const double y = theta[1];
    const double z = theta[2];
    const double a2 = x * x + y * y + z * z;
    double s = 0;
    double c = 0;
    rodriguesCoefficients(a2, s, c);
    const double d = 1.0 - c * a2;
    const V4 t = {x, y, z, 0.0};
    const V4 e0 = (c * x) * t + V4{d, s * z, -(s * y), 0.0};
    const V4 e1 = (c * y) * t + V4{-(s * z), d, s * x, 0.0};
    const V4 e2 = (c * z) * t + V4{s * y, -(s * x), d, 0.0};
    const V4 r0 = e0 * R0[0] + e1 * R0[1] + e2 * R0[2];
    const V4 r1 = e0 * R0[3] + e1 * R0[4] + e2 * R0[5];
    const V4 r2 = e0 * R0[6] + e1 * R0[7] + e2 * R0[8];
    // Columns 0 and 1 as 4-wide stores (the 4th entry is overwritten by the next column).
    simd::store4(R, r0);
    simd::store4(R + 3, r1);
    R[6] = r2[0];
    R[7] = r2[1];
    R[8] = r2[2];
}

// Configuration = start of the step + the step increment D (fixed components untouched).
SPINE_FE_HOT void newmarkConfiguration(const FeModel& model, const FeState& s0, FeState& state,
                                       const Eigen::VectorXd& D) {
    const FeBlockStructure& bs = model.blocks;
    for (int p = 0; p < bs.positions; ++p) {
        const auto n = static_cast<std::size_t>(bs.order[static_cast<std::size_t>(p)]);
        const auto i = static_cast<Eigen::Index>(6 * n);
        if (bs.partialIndex[static_cast<std::size_t>(p)] < 0) {
            state.u[n] = s0.u[n] + D.segment<3>(i);
            state.x[n] = model.X0[n] + state.u[n];
            rotate(D.data() + i + 3, s0.R[n].data(), state.R[n].data());
            continue;
        }
        const auto& fx = model.fixed[n];
        for (int k = 0; k < 3; ++k) {
            if (!fx[static_cast<std::size_t>(k)]) {
                state.u[n](k) = s0.u[n](k) + D(i + k);
                state.x[n](k) = model.X0[n](k) + state.u[n](k);
            }
        }
        if (!(fx[3] && fx[4] && fx[5])) {
            rotate(D.data() + i + 3, s0.R[n].data(), state.R[n].data());
        }
    }
}

// step += delta and newmarkKinematics of the new step increment in one pass (the same
// operations per entry); returns max |delta|.
SPINE_FE_HOT double accumulateKinematics(const FeModel& model, const NewmarkCoefficients& c,
                                         const FeState& s0, FeState& state, Eigen::VectorXd& step,
                                         const Eigen::VectorXd& delta) {
    const double* __restrict mask = model.freeMask.data();
    const double* __restrict p = delta.data();
    double* __restrict d = step.data();
    const double* __restrict v0 = s0.v.data();
    const double* __restrict a0 = s0.a.data();
    double* __restrict v = state.v.data();
    double* __restrict a = state.a.data();
    const auto n = static_cast<std::size_t>(delta.size());
    const double ib = 1.0 / c.bdt2;
    const double dt = c.dt;
    const double c2 = c.c2;
    const double g1 = dt * (1 - c.g);
    const double g = dt * c.g;
    simd::D4 m = {0, 0, 0, 0};
    std::size_t i = 0;
    for (; i + 4 <= n; i += 4) {
        const simd::D4 x = simd::load4(p + i);
        const simd::D4 di = simd::load4(d + i) + x;
        simd::store4(d + i, di);
        const simd::D4 ax = x < 0 ? -x : x;
        m = m > ax ? m : ax;
        const simd::D4 a0i = simd::load4(a0 + i);
        const simd::D4 a1 = (di - dt * simd::load4(v0 + i) - c2 * a0i) * ib;
        const simd::D4 mi = simd::load4(mask + i);
        simd::store4(a + i, mi * a1);
        simd::store4(v + i, mi * (simd::load4(v0 + i) + (g1 * a0i + g * a1)));
    }
    double out = std::max(std::max(m[0], m[1]), std::max(m[2], m[3]));
    for (; i < n; ++i) {
        d[i] += p[i];
        out = std::max(out, std::abs(p[i]));
        const double a1 = (d[i] - dt * v0[i] - c2 * a0[i]) * ib;
        a[i] = mask[i] * a1;
        v[i] = mask[i] * (v0[i] + (g1 * a0[i] + g * a1));
    }
    return out;
}

} // namespace

FeSolveReport FeImplicitIntegrator::step(FeState& state, FeWorkspace& ws) const {
    FeSolveReport rep;
    rep.increments = 1;
    NewmarkCoefficients c;
    c.dt = m_options.dt;
    c.al = m_options.alpha;
    c.b = m_beta;
    c.g = m_gamma;
    c.ra = m_model.spec().rayleighAlpha;
    c.rb = m_model.spec().rayleighBeta;
    c.bdt2 = c.b * c.dt * c.dt;
    c.c2 = c.dt * c.dt * (0.5 - c.b);
    const double cK = (1 + c.al) * (1 + c.rb * c.g / (c.b * c.dt));
    const double cM = 1 / (c.b * c.dt * c.dt) + (1 + c.al) * c.ra * c.g / (c.b * c.dt);
    const FeBlockStructure& bs = m_model.blocks;

    // Start of the step: the configuration is copied, v and a are swapped (O(1): the step's
    // kinematics overwrite every entry of state.v and state.a before anything reads them; a
    // rollback restores them from the backup).
    ws.backup.assignConfiguration(state);
    ws.backup.v.swap(state.v);
    ws.backup.a.swap(state.a);
    const FeState& s0 = ws.backup;
    simd::zero(ws.step6n.data(), static_cast<std::size_t>(ws.step6n.size()));
    state.time = s0.time + c.dt;
    FeConfiguration::imposeConstraints(m_model, state);

    // The effective tangent cK K + cM M is assembled directly (the stiffness-proportional damping
    // force b K v is then (b / cK) (cK K + cM M) v - b (cM / cK) M v). Every evaluation assembles
    // the tangent: the last one of a step is reused by the first one of the next step, which is
    // at the same configuration (FeAssembler::assembleImplicit), so a step costs one assembly per
    // Newton iteration.
    double r0 = -1;
    double lastStep = INFINITY;
    bool kinematicsDone = false; // by accumulateKinematics
    for (int it = 0; it <= m_options.maxIterations; ++it) {
        if (!kinematicsDone) {
            newmarkKinematics(m_model, c, s0, state, ws.step6n);
        }
        const bool finite = FeAssembler::assembleImplicit(m_model, state, ws, cK, cM);
        if (c.rb != 0) {
            FeAssembler::tangentTimes(m_model, ws, state.v, ws.work6n2);
            ws.dampNew = (c.rb / cK) * ws.work6n2;
            FeAssembler::addMassTimes(m_model, state, state.v, -c.rb * cM / cK, ws.dampNew);
        }
        const ResidualNorms norms = c.rb != 0
                                        ? newmarkResidualStiffnessDamping(m_model, c, state, ws)
                                        : newmarkResidualMassDamping(m_model, c, state, ws);
        const double rn = std::sqrt(norms.r2);
        rep.residual = rn;
        const double ref = std::max(
            {std::sqrt(norms.fext2), std::sqrt(norms.fint2), std::sqrt(norms.inertia2), 1e-12});
        if (!finite || !std::isfinite(rn)) {
            rep.status = FeStatus::Diverged;
            rep.message = "non-finite forces (NaN/Inf) in the implicit step";
            break;
        }
        if (r0 < 0) {
            r0 = rn;
        }
        if (it > 0 && (rn <= m_options.tolerance * ref || lastStep <= 1e-13 * m_size)) {
            rep.status = FeStatus::Converged;
            break;
        }
        if (rn > 1e10 * std::max(r0, ref)) {
            rep.status = FeStatus::Diverged;
            rep.message = "implicit step diverged";
            break;
        }
        if (it == m_options.maxIterations) {
            rep.status = m_options.acceptUnconverged ? FeStatus::Converged : FeStatus::NotConverged;
            if (!m_options.acceptUnconverged) {
                rep.message = "implicit step: no convergence in " +
                              std::to_string(m_options.maxIterations) + " iterations";
            }
            break;
        }
        // The correction is solved in place in the residual's storage (swapped, O(1): the next
        // residual pass rewrites every entry of the other vector).
        ws.delta6n.swap(ws.residual6n);
        if (!ws.blockSolver.factorizeAndSolve(bs, ws.delta6n)) {
            rep.status = FeStatus::SingularTangent;
            rep.message = "singular effective tangent in the implicit step";
            break;
        }
        lastStep = accumulateKinematics(m_model, c, s0, state, ws.step6n, ws.delta6n);
        kinematicsDone = true;
        ++rep.iterations;
        newmarkConfiguration(m_model, s0, state, ws.step6n);
    }
    if (!rep.ok()) {
        state.assign(ws.backup);
        return rep;
    }
    // The blocks hold the tangent at the final configuration (not factorised): the next step
    // starts there.
    FeAssembler::recordImplicitEvaluation(state, ws, cK, cM);
    // The next step's start-of-step term: that of the last residual pass (swapped, O(1); every
    // residual pass rewrites every entry of forceNew, and a rolled-back step keeps forcePrev).
    ws.forcePrev.swap(ws.forceNew);
    return rep;
}

} // namespace spine::engine
