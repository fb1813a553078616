// Verification of the time integrators: energy conservation, the Euler-Bernoulli natural frequency,
// the stable-step estimate, and agreement of explicit, implicit and static solutions.
#include "fe_test_models.h"

#include "engine/fe/fe_assembler.h"
#include "engine/fe/fe_explicit_integrator.h"
#include "engine/fe/fe_implicit_integrator.h"
#include "engine/fe/fe_model.h"
#include "engine/fe/fe_static_solver.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace spine::engine {
namespace {

using test::CantileverParams;

CantileverParams reference(int elements) {
    CantileverParams p;
    p.elements = elements;
    p.totalMass = 3.0;
    return p;
}

FeModelSpec withTipLoad(const CantileverParams& p, double P) {
    FeModelSpec s = test::cantilever(p);
    FeForceSpec f;
    f.at.node = p.elements;
    f.force = Eigen::Vector3d(0, -P, 0);
    s.forces.push_back(f);
    return s;
}

double totalEnergy(const FeModel& m, const FeState& s, FeWorkspace& ws) {
    FeAssembler::Options o;
    o.tangent = false;
    FeAssembler::assemble(m, s, ws, o);
    return ws.energies.strain + ws.energies.external + FeAssembler::kineticEnergy(m, s);
}

// Three implicit steps of s in ws, which holds the record of the last evaluation, and of a copy
// of s in a copy of ws without it; returns that copy.
FeState threeStepsWithoutTheRecord(const FeImplicitIntegrator& im, FeState& s, FeWorkspace& ws) {
    FeWorkspace noRecord = ws;
    noRecord.lastEvaluation.valid = false;
    FeState s2 = s;
    for (int i = 0; i < 3; ++i) {
        EXPECT_TRUE(im.step(s, ws).ok());
        EXPECT_TRUE(im.step(s2, noRecord).ok());
    }
    return s2;
}

// Implicit steps of 2 ms iterated to convergence (Newton to 1e-10, at most 20 iterations).
FeImplicitOptions convergedOptions() {
    FeImplicitOptions o;
    o.dt = 2e-3;
    o.tolerance = 1e-10;
    o.maxIterations = 20;
    return o;
}

// Release from the static deflection under a tip load, then undamped free vibration.
FeState deflected(const FeModel& model, FeWorkspace& ws) {
    FeState s = FeState::initial(model, 0.0);
    const FeSolveReport r = FeStaticSolver::solve(model, s, ws, 1.0);
    EXPECT_TRUE(r.ok()) << r.message;
    s.loadScale = 0.0; // release
    return s;
}

TEST(ExplicitNewmark, UndampedFreeVibrationConservesEnergy) {
    const CantileverParams p = reference(10);
    auto model = FeModel::compile(withTipLoad(p, 0.5)); // ~8 % of L tip deflection
    FeWorkspace ws(*model);
    FeState s = deflected(*model, ws);
    const double dtc = FeExplicitIntegrator::stableTimeStep(*model, s, ws);
    ASSERT_GT(dtc, 0);
    FeExplicitIntegrator ex(*model, 0.5 * dtc);
    ex.initialize(s, ws);
    const double e0 = totalEnergy(*model, s, ws);
    ASSERT_GT(e0, 0);
    double worst = 0;
    double minTip = 0;
    for (int i = 0; i < 10000; ++i) {
        ASSERT_TRUE(ex.step(s, ws).ok());
        if (i % 10 == 0) {
            worst = std::max(worst, std::abs(totalEnergy(*model, s, ws) - e0) / e0);
        }
        minTip = std::max(minTip, s.x.back().y());
    }
    EXPECT_LT(worst, 0.01);
    EXPECT_GT(minTip, 0.0); // it swung up past the straight position
}

TEST(ImplicitNewmark, TrapezoidalConservesEnergyAndHhtDissipates) {
    const CantileverParams p = reference(10);
    auto model = FeModel::compile(withTipLoad(p, 0.5));
    for (const double alpha : {0.0, -0.2}) {
        FeWorkspace ws(*model);
        FeState s = deflected(*model, ws);
        FeImplicitOptions o = convergedOptions();
        o.alpha = alpha;
        FeImplicitIntegrator im(*model, o);
        im.initialize(s, ws);
        const double e0 = totalEnergy(*model, s, ws);
        double worst = 0;
        for (int i = 0; i < 2000; ++i) {
            const FeSolveReport r = im.step(s, ws);
            ASSERT_TRUE(r.ok()) << r.message;
            worst = std::max(worst, std::abs(totalEnergy(*model, s, ws) - e0) / e0);
        }
        const double e1 = totalEnergy(*model, s, ws);
        EXPECT_LT(worst, 0.01);
        if (alpha != 0.0) {
            EXPECT_LT(e1, e0); // numerical dissipation (mostly of the high modes)
        }
    }
}

// The implicit step reuses the last evaluation of the previous step when it starts at that
// configuration. A state changed between steps (a node moved; the load scale, which moves the
// prescribed base) must step as with a workspace without that record, bitwise; so must the
// unchanged state (the reuse is exact).
TEST(ImplicitNewmark, StepAfterAChangedStateMatchesTheStepWithoutReuse) {
    const CantileverParams p = reference(10);
    FeModelSpec spec = withTipLoad(p, 0.5);
    spec.constraints[0].fixed.fill(true);
    spec.constraints[0].value[1] = 0.01; // base at y = 1 cm times the load scale
    auto model = FeModel::compile(spec);
    const FeImplicitIntegrator im(*model, convergedOptions());
    for (int change = 0; change < 3; ++change) {
        FeWorkspace ws(*model);
        FeState s = FeState::initial(*model, 0.5);
        im.initialize(s, ws);
        for (int i = 0; i < 5; ++i) {
            ASSERT_TRUE(im.step(s, ws).ok());
        }
        if (change == 1) {
            s.u[4].y() += 1e-4;
            s.x[4] = model->X0[4] + s.u[4];
        } else if (change == 2) {
            s.loadScale = 0.6;
        }
        const FeState s2 = threeStepsWithoutTheRecord(im, s, ws);
        for (std::size_t n = 0; n < s.x.size(); ++n) {
            EXPECT_EQ(s.u[n], s2.u[n]) << "change " << change << " node " << n;
            EXPECT_EQ(s.x[n], s2.x[n]) << "change " << change << " node " << n;
            EXPECT_EQ(s.R[n], s2.R[n]) << "change " << change << " node " << n;
        }
        EXPECT_EQ(s.v, s2.v) << "change " << change;
        EXPECT_EQ(s.a, s2.a) << "change " << change;
    }
}

// The same for the load inputs at an unchanged configuration: the load scale, a haptic spring
// switched on, its target moved. The record's forces are kept only if these are unchanged; the
// spring's tangent is then removed and added again (round-off), otherwise the steps are bitwise
// those without the record.
TEST(ImplicitNewmark, StepAfterChangedLoadInputsMatchesTheStepWithoutReuse) {
    const CantileverParams p = reference(10);
    FeModelSpec spec = withTipLoad(p, 0.5);
    FeSpringSpec spring;
    spring.at.node = p.elements;
    spring.at.point = Eigen::Vector3d(p.length, 0.01, 0); // offset from the tip node
    spring.target = Eigen::Vector3d(p.length, 0.02, 0);
    spec.springs.push_back(spring); // stiffness 0: off
    auto model = FeModel::compile(spec);
    FeImplicitOptions o;
    o.dt = 2e-3;
    o.maxIterations = 1; // fixed-iteration real time: the first residual is the step's
    o.acceptUnconverged = true;
    const FeImplicitIntegrator im(*model, o);
    for (int change = 0; change < 4; ++change) {
        FeWorkspace ws(*model);
        FeState s = FeState::initial(*model, 0.5);
        if (change == 3) {
            s.springStiffness[0] = 50;
        }
        im.initialize(s, ws);
        for (int i = 0; i < 5; ++i) {
            ASSERT_TRUE(im.step(s, ws).ok());
        }
        if (change == 1) {
            s.loadScale = 0.6;
        } else if (change == 2) {
            s.springStiffness[0] = 50;
        } else if (change == 3) {
            s.springTarget[0].y() += 0.01;
        }
        const FeState s2 = threeStepsWithoutTheRecord(im, s, ws);
        const double tol = change == 3 ? 1e-12 : 0.0;
        for (std::size_t n = 0; n < s.x.size(); ++n) {
            EXPECT_LE((s.u[n] - s2.u[n]).norm(), tol * p.length) << "change " << change;
            EXPECT_LE((s.R[n] - s2.R[n]).norm(), tol) << "change " << change;
        }
        EXPECT_LE((s.v - s2.v).norm(), tol * s.v.norm()) << "change " << change;
        EXPECT_GT((s.v - s2.v).norm() + s.v.norm(), 0.0);
    }
}

// First bending frequency of a uniform cantilever: omega1 = 1.8751^2 sqrt(EI / (m L^3)).
TEST(ExplicitNewmark, FirstBendingPeriodMatchesEulerBernoulli) {
    const CantileverParams p = reference(30);
    auto model = FeModel::compile(withTipLoad(p, 1e-3));
    FeWorkspace ws(*model);
    FeState s = deflected(*model, ws);
    const double EI = p.E * test::circleI(p.radius);
    const double omega =
        1.87510407 * 1.87510407 * std::sqrt(EI / (p.totalMass * std::pow(p.length, 3)));
    const double period = 2 * std::numbers::pi / omega;
    const double dt = 0.5 * FeExplicitIntegrator::stableTimeStep(*model, s, ws);
    FeExplicitIntegrator ex(*model, dt);
    ex.initialize(s, ws);
    // Upward zero crossings of the tip deflection.
    std::vector<double> crossings;
    double prev = s.x.back().y();
    while (s.time < 3.5 * period) {
        ASSERT_TRUE(ex.step(s, ws).ok());
        const double y = s.x.back().y();
        if (prev < 0 && y >= 0) {
            crossings.push_back(s.time - dt * y / (y - prev));
        }
        prev = y;
    }
    ASSERT_GE(crossings.size(), 3u);
    const double measured = (crossings.back() - crossings.front()) / double(crossings.size() - 1);
    EXPECT_NEAR(measured, period, 0.02 * period);
}

// The estimate is a lower bound of the exact critical step 2/omega_max of the linearised system,
// and not uselessly conservative.
TEST(ExplicitNewmark, StableStepEstimateBoundsTheExactCriticalStep) {
    const CantileverParams p = reference(10);
    auto model = FeModel::compile(test::cantilever(p));
    FeWorkspace ws(*model);
    FeState s = FeState::initial(*model, 0.0);
    const double est = FeExplicitIntegrator::stableTimeStep(*model, s, ws);
    const int nf = model->freeDofCount();
    const Eigen::MatrixXd K = FeAssembler::denseTangent(*model, ws);
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(nf, nf);
    for (int f = 0; f < nf; ++f) {
        const int d = model->freeToDof[static_cast<std::size_t>(f)];
        const auto n = static_cast<std::size_t>(d / 6);
        M(f, f) = d % 6 < 3 ? model->mass[n] : model->inertiaBody[n](d % 6 - 3, d % 6 - 3);
    }
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, M);
    const double exact = 2.0 / std::sqrt(es.eigenvalues().maxCoeff());
    EXPECT_LE(est, exact * (1 + 1e-9));
    EXPECT_GE(est, 0.3 * exact);
}

// A load ramped slowly, then held, with Rayleigh damping: explicit, implicit and static agree.
TEST(Integrators, ExplicitImplicitAndStaticAgreeOnSlowlyAppliedLoad) {
    const CantileverParams p = reference(10);
    FeModelSpec spec = withTipLoad(p, 0.5);
    spec.rayleighAlpha = 6.0; // about 50 % of critical damping of the first mode
    auto model = FeModel::compile(spec);
    FeWorkspace ws(*model);
    FeState st = FeState::initial(*model, 0.0);
    ASSERT_TRUE(FeStaticSolver::solve(*model, st, ws, 1.0).ok());
    const double yStatic = st.x.back().y();
    const double ramp = 3.0;
    const double tEnd = 8.0;

    FeState se = FeState::initial(*model, 0.0);
    const double dt = 0.5 * FeExplicitIntegrator::stableTimeStep(*model, se, ws);
    FeExplicitIntegrator ex(*model, dt);
    ex.initialize(se, ws);
    while (se.time < tEnd) {
        se.loadScale = std::min(se.time / ramp, 1.0);
        ASSERT_TRUE(ex.step(se, ws).ok());
    }
    FeState si = FeState::initial(*model, 0.0);
    FeImplicitOptions o;
    o.dt = 5e-3;
    FeImplicitIntegrator im(*model, o);
    im.initialize(si, ws);
    while (si.time < tEnd) {
        si.loadScale = std::min((si.time + o.dt) / ramp, 1.0);
        ASSERT_TRUE(im.step(si, ws).ok());
    }
    EXPECT_NEAR(se.x.back().y(), yStatic, 0.01 * std::abs(yStatic));
    EXPECT_NEAR(si.x.back().y(), yStatic, 0.01 * std::abs(yStatic));
}

TEST(Robustness, ExplicitStepBeyondStabilityIsRolledBackAndReported) {
    const CantileverParams p = reference(10);
    auto model = FeModel::compile(withTipLoad(p, 0.5));
    FeWorkspace ws(*model);
    FeState s = FeState::initial(*model, 1.0);
    const double dt = 50 * FeExplicitIntegrator::stableTimeStep(*model, s, ws);
    FeExplicitIntegrator ex(*model, dt);
    ex.initialize(s, ws);
    bool failed = false;
    for (int i = 0; i < 5000 && !failed; ++i) {
        FeState before = s;
        const FeSolveReport r = ex.step(s, ws);
        if (!r.ok()) {
            failed = true;
            EXPECT_EQ(r.status, FeStatus::Diverged);
            EXPECT_FALSE(r.message.empty());
            for (std::size_t n = 0; n < s.x.size(); ++n) {
                EXPECT_EQ(s.x[n], before.x[n]);
            }
            EXPECT_EQ(s.time, before.time);
        }
    }
    EXPECT_TRUE(failed);
}

// A non-finite implicit step (a haptic spring with a NaN target) is rolled back and reported; the
// step after it, with valid inputs again, is bitwise that of a run without the failed step (the
// start-of-step forces and the configuration kept by the rollback).
TEST(Robustness, ImplicitNonFiniteStepIsRolledBackAndTheNextStepIsUnaffected) {
    const CantileverParams p = reference(10);
    FeModelSpec spec = withTipLoad(p, 0.5);
    FeSpringSpec spring;
    spring.at.node = p.elements;
    spring.target = Eigen::Vector3d(p.length, 0.02, 0);
    spec.springs.push_back(spring); // stiffness 0: off
    auto model = FeModel::compile(spec);
    const FeImplicitIntegrator im(*model, convergedOptions());
    FeWorkspace ws(*model);
    FeState s = FeState::initial(*model, 0.5);
    im.initialize(s, ws);
    for (int i = 0; i < 5; ++i) {
        ASSERT_TRUE(im.step(s, ws).ok());
    }
    FeWorkspace wsRef = ws;
    FeState ref = s;
    s.springStiffness[0] = 50;
    s.springTarget[0].y() = std::numeric_limits<double>::quiet_NaN();
    const FeSolveReport bad = im.step(s, ws);
    EXPECT_EQ(bad.status, FeStatus::Diverged);
    EXPECT_FALSE(bad.message.empty());
    for (std::size_t n = 0; n < s.x.size(); ++n) {
        EXPECT_EQ(s.u[n], ref.u[n]);
        EXPECT_EQ(s.x[n], ref.x[n]);
        EXPECT_EQ(s.R[n], ref.R[n]);
    }
    EXPECT_EQ(s.v, ref.v);
    EXPECT_EQ(s.a, ref.a);
    EXPECT_EQ(s.time, ref.time);
    s.springStiffness[0] = 0;
    s.springTarget[0] = ref.springTarget[0];
    for (int i = 0; i < 3; ++i) {
        ASSERT_TRUE(im.step(s, ws).ok());
        ASSERT_TRUE(im.step(ref, wsRef).ok());
    }
    for (std::size_t n = 0; n < s.x.size(); ++n) {
        EXPECT_EQ(s.u[n], ref.u[n]) << "node " << n;
        EXPECT_EQ(s.R[n], ref.R[n]) << "node " << n;
    }
    EXPECT_EQ(s.v, ref.v);
    EXPECT_EQ(s.a, ref.a);
}

} // namespace
} // namespace spine::engine
