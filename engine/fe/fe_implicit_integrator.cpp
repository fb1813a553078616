#include "engine/fe/fe_implicit_integrator.h"

#include "engine/fe/fe_assembler.h"
#include "engine/fe/fe_configuration.h"
#include "engine/fe/fe_simd.h"
#include "engine/fe/so3.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <string>

namespace spine::engine {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

void zeroFixed(const FeModel& model, Eigen::VectorXd& v) {
    FeConfiguration::maskFixed(model, v);
}

// Bitwise equality of two fixed-size Eigen objects (as FeAssembler::sameAsLastEvaluation).
template <class M>
bool sameBits(const M& a, const M& b) {
    return std::memcmp(a.data(), b.data(), sizeof(M)) == 0;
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
    m_nodeFixity.reserve(model.fixed.size());
    for (const auto& fx : model.fixed) {
        const auto nFixed = std::count(fx.begin(), fx.end(), true);
        m_nodeFixity.push_back(nFixed == 0 ? 0 : (nFixed == 6 ? 2 : 1));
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

// The predictor: step increment D = 0 and its Newmark kinematics (fixed DOFs: 0), one pass.
SPINE_FE_HOT void newmarkPredictor(const FeModel& model, const NewmarkCoefficients& c,
                                   const FeState& s0, FeState& state, Eigen::VectorXd& D) {
    const double* __restrict mask = model.freeMask.data();
    double* __restrict d = D.data();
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
    // 0.0 - x is not folded to -x (signed zeros): the operations of the kinematics of D = 0.
    const simd::D4 zero = {0, 0, 0, 0};
    std::size_t i = 0;
    for (; i + 4 <= n; i += 4) {
        simd::store4(d + i, zero);
        const simd::D4 a0i = simd::load4(a0 + i);
        const simd::D4 a1 = (zero - dt * simd::load4(v0 + i) - c2 * a0i) * ib;
        const simd::D4 mi = simd::load4(mask + i);
        simd::store4(a + i, mi * a1);
        simd::store4(v + i, mi * (simd::load4(v0 + i) + (g1 * a0i + g * a1)));
    }
    for (; i < n; ++i) {
        d[i] = 0.0;
        const double a1 = (0.0 - dt * v0[i] - c2 * a0[i]) * ib;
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

// The Newmark kinematics of the step increment d (fixed DOFs 0) from the start of the step, at
// 4 or 2 DOFs (the loads and stores go through simd::load4 / load2: unaligned; a template on the
// vector type would drop its aligned(8) attribute).
struct Kinematics {
    const double* __restrict mask;
    const double* __restrict v0;
    const double* __restrict a0;
    double* __restrict v;
    double* __restrict a;
    double ib, dt, c2, g1, g;
};

#define SPINE_FE_KINEMATICS_AT(V, load, store)                                                     \
    SPINE_FE_INLINE void accumulateAt(const Kinematics& k, std::size_t i,                          \
                                      const double* __restrict pd, double* __restrict d, V& m) {   \
        const V q = simd::load(pd + i);                                                            \
        const V di = simd::load(d + i) + q;                                                        \
        simd::store(d + i, di);                                                                    \
        const V aq = q < 0 ? -q : q;                                                               \
        m = m > aq ? m : aq;                                                                       \
        const V a0i = simd::load(k.a0 + i);                                                        \
        const V v0i = simd::load(k.v0 + i);                                                        \
        const V a1 = (di - k.dt * v0i - k.c2 * a0i) * k.ib;                                        \
        const V mi = simd::load(k.mask + i);                                                       \
        simd::store(k.a + i, mi * a1);                                                             \
        simd::store(k.v + i, mi * (v0i + (k.g1 * a0i + k.g * a1)));                                \
    }
// step += delta at DOFs [i, i + 4) or [i, i + 2) and their kinematics; m = max(m, |delta|).
SPINE_FE_KINEMATICS_AT(simd::V4, load4, store4)
SPINE_FE_KINEMATICS_AT(simd::V2, load2, store2)
#undef SPINE_FE_KINEMATICS_AT

// The configuration (flat arrays) and its update at node n from the accumulated step
// increment d: start of the step + d, fixed components untouched. fixity: per node 0 (all DOFs
// free), 1 (some fixed) or 2 (all fixed: the configuration is left as imposed).
struct Configuration {
    const std::array<bool, 6>* fixed;
    const unsigned char* fixity;
    const double* __restrict X0;
    const double* __restrict u0;
    const double* __restrict R0;
    double* __restrict u;
    double* __restrict x;
    double* __restrict R;
};

SPINE_FE_INLINE void configure(const Configuration& cf, const double* __restrict d, std::size_t n) {
    const std::size_t i = 6 * n;
    const std::size_t k3 = 3 * n;
    if (cf.fixity[n] == 0) {
        for (std::size_t j = 0; j < 3; ++j) {
            cf.u[k3 + j] = cf.u0[k3 + j] + d[i + j];
            cf.x[k3 + j] = cf.X0[k3 + j] + cf.u[k3 + j];
        }
        rotate(d + i + 3, cf.R0 + 9 * n, cf.R + 9 * n);
        return;
    }
    if (cf.fixity[n] == 2) {
        return;
    }
    const std::array<bool, 6>& fx = cf.fixed[n];
    for (std::size_t j = 0; j < 3; ++j) {
        if (!fx[j]) {
            cf.u[k3 + j] = cf.u0[k3 + j] + d[i + j];
            cf.x[k3 + j] = cf.X0[k3 + j] + cf.u[k3 + j];
        }
    }
    if (!(fx[3] && fx[4] && fx[5])) {
        rotate(d + i + 3, cf.R0 + 9 * n, cf.R + 9 * n);
    }
}

// step += delta, the Newmark kinematics of the new step increment and the configuration
// = start of the step + step (fixed components untouched) in one pass over the nodes, two at a
// time (12 DOFs: three 4-wide vectors); returns max |delta|. fixity: see Configuration.
SPINE_FE_HOT double updateIncrement(const FeModel& model, const unsigned char* fixity,
                                    const NewmarkCoefficients& c, const FeState& s0, FeState& state,
                                    Eigen::VectorXd& step, const Eigen::VectorXd& delta) {
    using simd::V2;
    using simd::V4;
    Kinematics k{model.freeMask.data(), s0.v.data(), s0.a.data(), state.v.data(),   state.a.data(),
                 1.0 / c.bdt2,          c.dt,        c.c2,        c.dt * (1 - c.g), c.dt * c.g};
    const double* __restrict pd = delta.data();
    double* __restrict d = step.data();
    // The configuration as flat arrays (no reloads of the vectors' data pointers after stores).
    const Configuration cf{model.fixed.data(),      fixity,
                           model.X0.front().data(), s0.u.front().data(),
                           s0.R.front().data(),     state.u.front().data(),
                           state.x.front().data(),  state.R.front().data()};
    const std::size_t nn = state.x.size();
    V4 m4 = {0, 0, 0, 0};
    std::size_t n = 0;
    for (; n + 2 <= nn; n += 2) {
        const std::size_t i = 6 * n;
        accumulateAt(k, i, pd, d, m4);
        accumulateAt(k, i + 4, pd, d, m4);
        accumulateAt(k, i + 8, pd, d, m4);
        configure(cf, d, n);
        configure(cf, d, n + 1);
    }
    V2 m2 = {0, 0};
    if (n < nn) {
        accumulateAt(k, 6 * n, pd, d, m4);
        accumulateAt(k, 6 * n + 4, pd, d, m2);
        configure(cf, d, n);
    }
    return std::max(std::max(std::max(m4[0], m4[1]), std::max(m4[2], m4[3])),
                    std::max(m2[0], m2[1]));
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
    // rollback restores them from the backup). If the step starts at the configuration of the
    // last recorded evaluation (the end of the previous step), the record's copy of it becomes
    // the backup's (swapped, O(1)); the record then no longer holds it (invalidated).
    FeWorkspace::Evaluation& ev = ws.lastEvaluation;
    bool sameStart = FeAssembler::sameAsLastEvaluation(state, ws);
    if (sameStart) {
        ws.backup.u.swap(ev.u);
        ws.backup.x.swap(ev.x);
        ws.backup.R.swap(ev.R);
        ws.backup.assignInputs(state);
        ev.valid = false;
    } else {
        ws.backup.assignConfiguration(state);
    }
    ws.backup.v.swap(state.v);
    ws.backup.a.swap(state.a);
    const FeState& s0 = ws.backup;
    state.time = s0.time + c.dt;
    FeConfiguration::imposeConstraints(m_model, state);
    // The constraints change only the constrained nodes: still the evaluation's configuration
    // (= the backup's) if those are unchanged.
    for (const int node : m_model.constrainedNodes) {
        const auto n = static_cast<std::size_t>(node);
        sameStart = sameStart && sameBits(state.u[n], s0.u[n]) && sameBits(state.x[n], s0.x[n]) &&
                    sameBits(state.R[n], s0.R[n]);
    }

    // The effective tangent cK K + cM M is assembled directly (the stiffness-proportional damping
    // force b K v is then (b / cK) (cK K + cM M) v - b (cM / cK) M v). Every evaluation assembles
    // the tangent: the last one of a step is reused by the first one of the next step, which is
    // at the same configuration (FeAssembler::assembleImplicit), so a step costs one assembly per
    // Newton iteration.
    double r0 = -1;
    double lastStep = INFINITY;
    // The predictor's increment and kinematics (the configuration is that of the step start).
    newmarkPredictor(m_model, c, s0, state, ws.step6n);
    for (int it = 0; it <= m_options.maxIterations; ++it) {
        // Only the first evaluation can be at the recorded configuration.
        const bool finite =
            FeAssembler::assembleImplicit(m_model, state, ws, cK, cM, it == 0 && sameStart);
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
        lastStep =
            updateIncrement(m_model, m_nodeFixity.data(), c, s0, state, ws.step6n, ws.delta6n);
        ++rep.iterations;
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
