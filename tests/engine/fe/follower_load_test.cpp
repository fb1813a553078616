// Follower loads (forces and moments fixed in the node frame) and the load stiffness in the
// tangent: the full non-symmetric tangent against finite differences, Newton's quadratic
// convergence, and the equilibria against independent solutions (circular arc, planar elastica by
// shooting, and the dead-load problem with the same final load).
#include "fe_test_models.h"

#include "engine/fe/fe_assembler.h"
#include "engine/fe/fe_configuration.h"
#include "engine/fe/fe_model.h"
#include "engine/fe/fe_static_solver.h"
#include "engine/fe/so3.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>
#include <random>

namespace spine::engine {
namespace {

using test::cantilever;
using test::CantileverParams;

constexpr double kPi = std::numbers::pi;

using test::Solved;

Solved solve(const FeModelSpec& spec, int increments) {
    return test::solveStatic(spec, increments, 1e-10);
}

// r = fint - fext on the free DOFs (permuted free numbering).
Eigen::VectorXd residual(const FeModel& m, const FeState& s, FeWorkspace& ws) {
    FeAssembler::Options o;
    o.tangent = false;
    FeAssembler::assemble(m, s, ws, o);
    ws.work6n = ws.fint - ws.fext;
    Eigen::VectorXd r(m.freeDofCount());
    FeConfiguration::gatherResidual(m, ws.work6n, r);
    return r;
}

// The tangent is the exact derivative of the residual in the exponential chart up to the
// chart's own antisymmetric term -1/2 [tau]x per node (tau: the node's residual moment, zero at
// equilibrium): J_fd = K - 1/2 sum_n [tau_n]x, non-symmetric terms included (follower force and
// moment, dead moment, dead force at an offset), on a randomly deformed model.
TEST(FollowerLoads, NonSymmetricTangentMatchesFiniteDifferences) {
    FeModelSpec s;
    for (int i = 0; i < 4; ++i) {
        FeNodeSpec n;
        n.position = Eigen::Vector3d(0.1 * i, 0.02 * i * i, 0.01 * i);
        n.orientation = expSo3(Eigen::Vector3d(0.1 * i, -0.2, 0.3 * i));
        s.addNode(n);
    }
    for (int i = 0; i < 3; ++i) {
        FeBeamSpec b;
        b.E = 2e6;
        b.G = 0.8e6;
        b.A = 3e-4;
        b.Iy = 1e-8;
        b.Iz = 2e-8;
        b.J = 2.5e-8;
        b.shearCoefficient = 0.5;
        b.a.node = i;
        b.b.node = i + 1;
        if (i == 1) {
            b.a.point = Eigen::Vector3d(0.11, 0.03, 0.01);
        }
        s.beams.push_back(b);
    }
    FeForceSpec follower;
    follower.at.node = 3;
    follower.at.point = Eigen::Vector3d(0.31, 0.2, 0.05);
    follower.force = Eigen::Vector3d(20, -40, 30);
    follower.follower = true;
    s.forces.push_back(follower);
    FeForceSpec dead;
    dead.at.node = 2;
    dead.at.point = Eigen::Vector3d(0.2, 0.1, 0.04);
    dead.force = Eigen::Vector3d(-10, 20, 10);
    s.forces.push_back(dead);
    FeMomentSpec fm;
    fm.node = 3;
    fm.moment = Eigen::Vector3d(1, 2, -1.5);
    fm.follower = true;
    s.moments.push_back(fm);
    FeMomentSpec dm;
    dm.node = 1;
    dm.moment = Eigen::Vector3d(-2, 1, 1);
    s.moments.push_back(dm);
    FeConstraintSpec c;
    c.node = 0;
    c.fixed.fill(true);
    s.constraints.push_back(c);
    auto model = FeModel::compile(s);
    ASSERT_TRUE(model->nonSymmetricTangent);
    FeState st = FeState::initial(*model, 1.0);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1, 1);
    for (std::size_t n = 1; n < 4; ++n) {
        const Eigen::Vector3d du = 0.01 * Eigen::Vector3d(u(rng), u(rng), u(rng));
        st.x[n] += du;
        st.u[n] += du;
        st.R[n] = expSo3(0.3 * Eigen::Vector3d(u(rng), u(rng), u(rng))) * st.R[n];
    }
    FeWorkspace ws(*model);
    FeAssembler::Options opt;
    FeAssembler::assemble(*model, st, ws, opt);
    Eigen::MatrixXd K = FeAssembler::denseTangent(*model, ws);
    // The chart term from the node residual moments.
    ws.work6n = ws.fint - ws.fext;
    for (int n = 0; n < model->nodeCount(); ++n) {
        const Eigen::Vector3d tau = ws.work6n.segment<3>(6 * n + 3);
        const Eigen::Matrix3d S = -0.5 * skew(tau);
        for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j) {
                const int fi = model->dofToFree[static_cast<std::size_t>(6 * n + 3 + i)];
                const int fj = model->dofToFree[static_cast<std::size_t>(6 * n + 3 + j)];
                if (fi >= 0 && fj >= 0) {
                    K(fi, fj) += S(i, j);
                }
            }
        }
    }
    const int nf = model->freeDofCount();
    Eigen::MatrixXd fd(nf, nf);
    const double h = 1e-6;
    for (int j = 0; j < nf; ++j) {
        Eigen::VectorXd d = Eigen::VectorXd::Zero(nf);
        d(j) = h;
        FeState sp = st;
        FeConfiguration::applyIncrement(*model, sp, d, 1.0);
        FeState sm = st;
        FeConfiguration::applyIncrement(*model, sm, d, -1.0);
        fd.col(j) = (residual(*model, sp, ws) - residual(*model, sm, ws)) / (2 * h);
    }
    const double asym = (K - K.transpose()).norm();
    EXPECT_GT(asym, 1e-3 * K.norm());       // the load stiffness is really non-symmetric here
    EXPECT_GT(asym, 1e3 * 1e-6 * K.norm()); // and far above the finite-difference tolerance
    EXPECT_LT((fd - K).norm(), 1e-6 * K.norm()) << "K\n" << K << "\nFD\n" << fd;
}

// An end follower moment about the bending axis bends the cantilever into the same circular arc
// as a dead moment (curvature M/EI), in as many Newton iterations (the follower moment's load
// stiffness vanishes for rotations about its own axis).
TEST(FollowerLoads, EndFollowerMomentRollsTheCantileverIntoACircularArc) {
    CantileverParams p;
    p.elements = 40;
    const double EI = p.E * test::circleI(p.radius);
    const double L = p.length;
    int iterations[2] = {0, 0};
    for (const bool follower : {true, false}) {
        FeModelSpec spec = cantilever(p);
        FeMomentSpec m;
        m.node = p.elements;
        m.moment = Eigen::Vector3d(0, 0, 0.5 * 2 * kPi * EI / L); // a half circle
        m.follower = follower;
        spec.moments.push_back(m);
        const Solved s = solve(spec, 10);
        ASSERT_TRUE(s.report.ok()) << s.report.message;
        iterations[follower ? 0 : 1] = s.report.iterations;
        const Eigen::Vector3d tip = s.state.x.back();
        EXPECT_NEAR(tip.x(), 0.0, 0.005 * L);
        EXPECT_NEAR(tip.y(), 2 * L / kPi, 0.005 * 2 * L / kPi);
        EXPECT_NEAR(std::abs(logSo3(s.state.R.back()).z()), kPi, 0.005 * kPi);
        // Every node on the circle of radius EI/M about (0, R).
        const double R = L / kPi;
        for (const Eigen::Vector3d& x : s.state.x) {
            EXPECT_NEAR((x - Eigen::Vector3d(0, R, 0)).norm(), R, 0.005 * R);
        }
    }
    EXPECT_LE(iterations[0], 1.1 * iterations[1])
        << "follower " << iterations[0] << ", dead " << iterations[1];
}

// A 3D follower moment (bending about both axes and torsion): its equilibrium is the one of the
// dead moment equal to the follower moment in its final direction, R_tip m.
TEST(FollowerLoads, ThreeDimensionalFollowerMomentEqualsTheDeadMomentInItsFinalDirection) {
    CantileverParams p;
    p.elements = 30;
    const double EI = p.E * test::circleI(p.radius);
    const double L = p.length;
    FeModelSpec spec = cantilever(p);
    FeMomentSpec m;
    m.node = p.elements;
    m.moment = (EI / L) * Eigen::Vector3d(0.6, 0.5, 1.2);
    m.follower = true;
    spec.moments.push_back(m);
    const Solved f = solve(spec, 10);
    ASSERT_TRUE(f.report.ok()) << f.report.message;
    const Eigen::Vector3d Mfinal = f.state.R.back() * m.moment; // node frame = W at rest
    FeModelSpec deadSpec = cantilever(p);
    FeMomentSpec d;
    d.node = p.elements;
    d.moment = Mfinal;
    deadSpec.moments.push_back(d);
    const Solved g = solve(deadSpec, 10);
    ASSERT_TRUE(g.report.ok()) << g.report.message;
    for (std::size_t n = 0; n < f.state.x.size(); ++n) {
        EXPECT_LT((f.state.x[n] - g.state.x[n]).norm(), 1e-6 * L) << "node " << n;
    }
    EXPECT_LT((f.state.R.back() - g.state.R.back()).norm(), 1e-6);
    // Large rotation: the tip turned by more than a radian.
    EXPECT_GT(logSo3(f.state.R.back()).norm(), 1.0);
}

// Planar elastica of a cantilever (clamped at s = 0, along X) under a dead tip force F, by
// shooting on the root curvature: EI theta'' = F_x sin(theta) - F_y cos(theta), theta(0) = 0,
// theta'(L) = 0; RK4 in s. Returns the tip (x, y, theta).
Eigen::Vector3d elasticaTip(double EI, double L, const Eigen::Vector2d& F, double kappa0Guess) {
    auto shoot = [&](double k0, Eigen::Vector3d& tip) {
        const int n = 4000;
        const double h = L / n;
        // y = (theta, theta', x, y)
        Eigen::Vector4d y(0, k0, 0, 0);
        auto f = [&](const Eigen::Vector4d& s) {
            return Eigen::Vector4d(s(1), (F.x() * std::sin(s(0)) - F.y() * std::cos(s(0))) / EI,
                                   std::cos(s(0)), std::sin(s(0)));
        };
        for (int i = 0; i < n; ++i) {
            const Eigen::Vector4d k1 = f(y);
            const Eigen::Vector4d k2 = f(y + 0.5 * h * k1);
            const Eigen::Vector4d k3 = f(y + 0.5 * h * k2);
            const Eigen::Vector4d k4 = f(y + h * k3);
            y += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
        }
        tip = Eigen::Vector3d(y(2), y(3), y(0));
        return y(1); // theta'(L), to vanish
    };
    double a = kappa0Guess;
    double b = 1.01 * kappa0Guess;
    Eigen::Vector3d tip;
    double fa = shoot(a, tip);
    double fb = shoot(b, tip);
    for (int it = 0; it < 60 && std::abs(fb) > 1e-13 / L; ++it) { // secant
        const double c = b - fb * (b - a) / (fb - fa);
        a = b;
        fa = fb;
        b = c;
        fb = shoot(b, tip);
    }
    shoot(b, tip);
    return tip;
}

// A follower tip force that stays perpendicular to the tip (f = -P e_y in the tip frame): the FE
// equilibrium is the planar elastica under the dead force P (sin theta_L, -cos theta_L) of its own
// final direction, computed independently by shooting.
TEST(FollowerLoads, PerpendicularFollowerTipForceMatchesTheElastica) {
    CantileverParams p;
    p.elements = 60;
    const double EI = p.E * test::circleI(p.radius);
    const double L = p.length;
    for (const double k : {1.0, 3.0}) {
        const double P = k * EI / (L * L);
        FeModelSpec spec = cantilever(p);
        FeForceSpec f;
        f.at.node = p.elements;
        f.force = Eigen::Vector3d(0, -P, 0);
        f.follower = true;
        spec.forces.push_back(f);
        const Solved s = solve(spec, 10);
        ASSERT_TRUE(s.report.ok()) << s.report.message;
        const double thetaL = logSo3(s.state.R.back()).z();
        const Eigen::Vector2d F(P * std::sin(thetaL), -P * std::cos(thetaL));
        const double kappa0 = logSo3(s.state.R[1]).z() / (L / p.elements);
        const Eigen::Vector3d tip = elasticaTip(EI, L, F, kappa0);
        std::cout << "k = " << k << ": FE tip (" << s.state.x.back().x() << ", "
                  << s.state.x.back().y() << ", " << thetaL << "), elastica (" << tip.x() << ", "
                  << tip.y() << ", " << tip.z() << ")\n";
        EXPECT_NEAR(s.state.x.back().x(), tip.x(), 2e-3 * L) << "k " << k;
        EXPECT_NEAR(s.state.x.back().y(), tip.y(), 2e-3 * L) << "k " << k;
        EXPECT_NEAR(thetaL, tip.z(), 2e-3 * std::abs(tip.z())) << "k " << k;
        // The follower force turned with the tip: by more than 30 degrees at k = 3.
        if (k == 3.0) {
            EXPECT_GT(std::abs(thetaL), 0.5);
        }
    }
}

// Newton on the follower-force cantilever from an equilibrium to a 20 % larger load: with the
// load stiffness in the tangent the residual falls quadratically (each ratio r_k+1 / r_k^2 stays
// bounded, r reaches round-off in a few iterations); with the symmetric part of the tangent only
// (the load stiffness dropped), the same iteration converges linearly.
TEST(FollowerLoads, NewtonConvergesQuadraticallyWithTheLoadStiffness) {
    CantileverParams p;
    p.elements = 30;
    const double EI = p.E * test::circleI(p.radius);
    const double L = p.length;
    const double P = 3.0 * EI / (L * L);
    FeModelSpec spec = cantilever(p);
    FeForceSpec f;
    f.at.node = p.elements;
    f.force = Eigen::Vector3d(0, -P, 0);
    f.follower = true;
    spec.forces.push_back(f);
    auto model = FeModel::compile(spec);
    FeWorkspace ws(*model);
    FeState start = FeState::initial(*model, 0.0);
    FeStaticOptions so;
    so.tolerance = 1e-12;
    ASSERT_TRUE(FeStaticSolver::solve(*model, start, ws, 0.8, so).ok());
    start.loadScale = 1.0;
    auto newton = [&](bool full, std::vector<double>& history) {
        FeState st = start;
        for (int it = 0; it < 40; ++it) {
            FeAssembler::Options o;
            FeAssembler::assemble(*model, st, ws, o);
            ws.work6n = ws.fext - ws.fint;
            Eigen::VectorXd r(model->freeDofCount());
            FeConfiguration::gatherResidual(*model, ws.work6n, r);
            history.push_back(r.norm());
            if (r.norm() < 1e-10 * P) { // round-off floor ~2e-11 P
                return;
            }
            Eigen::MatrixXd K = FeAssembler::denseTangent(*model, ws);
            if (!full) {
                K = 0.5 * (K + K.transpose()).eval(); // the load stiffness is non-symmetric
                // (its symmetric part is kept: the control drops only the antisymmetric part)
            }
            const Eigen::VectorXd d = K.partialPivLu().solve(r);
            FeConfiguration::applyIncrement(*model, st, d, 1.0);
        }
    };
    std::vector<double> full;
    std::vector<double> sym;
    newton(true, full);
    newton(false, sym);
    std::cout << "residuals, full tangent:";
    for (const double r : full) {
        std::cout << " " << r;
    }
    std::cout << "\nresiduals, symmetric part only:";
    for (const double r : sym) {
        std::cout << " " << r;
    }
    std::cout << "\n";
    ASSERT_GE(full.size(), 3u);
    EXPECT_LE(full.size(), 8u); // converged in at most 7 iterations
    // Quadratic: r_k+1 <= C r_k^2 with a bounded C (r in units of the load P), above round-off.
    auto quadratic = [&](const std::vector<double>& h) {
        bool ok = true;
        for (std::size_t k = 1; k + 1 < h.size(); ++k) {
            if (h[k + 1] / P > 1e-9) {
                ok = ok && h[k + 1] / P < 100 * (h[k] / P) * (h[k] / P);
            }
        }
        return ok;
    };
    EXPECT_TRUE(quadratic(full));
    // Without the antisymmetric load stiffness the iteration is only linear: more iterations,
    // and the quadratic bound fails.
    EXPECT_GT(sym.size(), full.size() + 3);
    EXPECT_FALSE(quadratic(sym));
}

} // namespace
} // namespace spine::engine
