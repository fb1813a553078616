// Verification of the corotational beam, the truss and the static solver against analytic
// solutions.
#include "fe_test_models.h"

#include "engine/fe/beam_element.h"
#include "engine/fe/fe_assembler.h"
#include "engine/fe/fe_configuration.h"
#include "engine/fe/fe_model.h"
#include "engine/fe/fe_static_solver.h"
#include "engine/fe/so3.h"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

namespace spine::engine {
namespace {

using test::cantilever;
using test::CantileverParams;

constexpr double kPi = std::numbers::pi;

using test::Solved;

Solved solve(const FeModelSpec& spec, int increments) {
    return test::solveStatic(spec, increments);
}

TEST(CantileverLinear, TipForceDeflectionAndRotationMatchEulerBernoulli) {
    CantileverParams p;
    FeModelSpec spec = cantilever(p);
    const double EI = p.E * test::circleI(p.radius);
    const double P = 1e-4; // N: deflection ~1e-5 L, linear regime
    FeForceSpec f;
    f.at.node = p.elements;
    f.force = Eigen::Vector3d(0, -P, 0);
    spec.forces.push_back(f);
    const Solved s = solve(spec, 1);
    ASSERT_TRUE(s.report.ok()) << s.report.message;
    const Eigen::Vector3d tip = s.state.x.back() - s.model->X0.back();
    const double L = p.length;
    EXPECT_NEAR(-tip.y(), P * L * L * L / (3 * EI), 1e-4 * P * L * L * L / (3 * EI));
    const Eigen::Vector3d th = logSo3(s.state.R.back());
    EXPECT_NEAR(-th.z(), P * L * L / (2 * EI), 1e-4 * P * L * L / (2 * EI));
}

TEST(CantileverLinear, LateralAndTorsionalLoads) {
    CantileverParams p;
    p.elements = 8;
    FeModelSpec spec = cantilever(p);
    const double EI = p.E * test::circleI(p.radius);
    const double GJ = p.E / (2 * (1 + p.nu)) * 2 * test::circleI(p.radius);
    FeForceSpec f;
    f.at.node = p.elements;
    f.force = Eigen::Vector3d(0, 0, 1e-4);
    spec.forces.push_back(f);
    FeMomentSpec m;
    m.node = p.elements;
    m.moment = Eigen::Vector3d(1e-4, 0, 0);
    spec.moments.push_back(m);
    const Solved s = solve(spec, 1);
    ASSERT_TRUE(s.report.ok()) << s.report.message;
    const double L = p.length;
    const Eigen::Vector3d tip = s.state.x.back() - s.model->X0.back();
    EXPECT_NEAR(tip.z(), 1e-4 * L * L * L / (3 * EI), 1e-3 * 1e-4 * L * L * L / (3 * EI));
    const Eigen::Vector3d th = logSo3(s.state.R.back());
    EXPECT_NEAR(th.x(), 1e-4 * L / GJ, 1e-3 * 1e-4 * L / GJ);
}

// Short thick (Timoshenko) cantilever, L = 2.5 r: the tip deflection under a tip force is
// P L^3/(3 E I) + P L/(kappa G A) (bending + shear, Timoshenko 1921), the tip rotation P L^2/(2 E
// I) (shear does not rotate the section). The shear part is ~60 % of the bending part here. Exact
// for any number of elements, including the stubby ones of a subdivided disc (L/r ~ 0.02).
TEST(CantileverTimoshenko, ShortThickBeamTipDeflectionIncludesShear) {
    for (const int elements : {1, 4, 28, 100}) {
        CantileverParams p;
        p.elements = elements;
        p.length = 0.05;
        p.radius = 0.02;
        FeModelSpec spec = cantilever(p);
        const double kappa = 6 * (1 + p.nu) / (7 + 6 * p.nu); // Cowper (1966), solid circle
        for (FeBeamSpec& b : spec.beams) {
            b.shearCoefficient = kappa;
        }
        const double EI = p.E * test::circleI(p.radius);
        const double GA = p.E / (2 * (1 + p.nu)) * test::circleArea(p.radius);
        const double L = p.length;
        const double P = 1e-3; // N: deflection ~1e-7 L, linear regime
        FeForceSpec f;
        f.at.node = p.elements;
        f.force = Eigen::Vector3d(0, 0, P);
        spec.forces.push_back(f);
        const Solved s = solve(spec, 1);
        ASSERT_TRUE(s.report.ok()) << elements << ": " << s.report.message;
        const Eigen::Vector3d tip = s.state.x.back() - s.model->X0.back();
        const double expected = P * L * L * L / (3 * EI) + P * L / (kappa * GA);
        EXPECT_NEAR(tip.z(), expected, 1e-4 * expected) << elements << " elements";
        const Eigen::Vector3d th = logSo3(s.state.R.back());
        EXPECT_NEAR(-th.y(), P * L * L / (2 * EI), 1e-4 * P * L * L / (2 * EI)) << elements;
    }
}

// A stubby Timoshenko chain (28 elements of L = r/40, the chapter's disc subdivision) converges
// under a large end moment and shear: Newton from rest in a few load increments.
TEST(CantileverTimoshenko, StubbySubdividedChainConvergesUnderLargeLoad) {
    CantileverParams p;
    p.elements = 28;
    p.length = 0.01;
    p.radius = 0.0125;
    FeModelSpec spec = cantilever(p);
    for (FeBeamSpec& b : spec.beams) {
        b.shearCoefficient = 0.9;
    }
    const double EI = p.E * test::circleI(p.radius);
    FeMomentSpec m;
    m.node = p.elements;
    m.moment = Eigen::Vector3d(0, 0, 0.5 * EI / p.length); // 0.5 rad of end rotation
    spec.moments.push_back(m);
    FeForceSpec f;
    f.at.node = p.elements;
    f.force = Eigen::Vector3d(0, 0, 2.0); // N: shear
    spec.forces.push_back(f);
    const Solved s = solve(spec, 5);
    ASSERT_TRUE(s.report.ok()) << s.report.message;
    // Pure moment part: the tip turns by M L / EI about z (plus the small out-of-plane shear).
    const Eigen::Vector3d th = logSo3(s.state.R.back());
    EXPECT_NEAR(th.z(), 0.5, 0.02);
}

// Pure end moment: the elastica is a circular arc of curvature M/EI. At M = pi EI/L a half circle,
// at M = 2 pi EI/L the beam rolls up into a full circle and the tip returns to the base.
TEST(CantileverElastica, EndMomentRollsIntoHalfAndFullCircle) {
    CantileverParams p;
    p.elements = 60;
    const double EI = p.E * test::circleI(p.radius);
    const double L = p.length;
    for (const double turns : {0.5, 1.0}) {
        FeModelSpec spec = cantilever(p);
        FeMomentSpec m;
        m.node = p.elements;
        m.moment = Eigen::Vector3d(0, 0, turns * 2 * kPi * EI / L);
        spec.moments.push_back(m);
        const Solved s = solve(spec, static_cast<int>(20 * turns));
        ASSERT_TRUE(s.report.ok()) << s.report.message;
        const Eigen::Vector3d tip = s.state.x.back();
        if (turns == 0.5) {
            // Semicircle of radius L/pi: tip at (0, 2L/pi).
            EXPECT_NEAR(tip.x(), 0.0, 0.01 * L);
            EXPECT_NEAR(tip.y(), 2 * L / kPi, 0.01 * 2 * L / kPi);
            const Eigen::Vector3d th = logSo3(s.state.R.back());
            EXPECT_NEAR(std::abs(th.z()), kPi, 0.01 * kPi);
        } else {
            EXPECT_LT(tip.norm(), 0.01 * L) << "tip " << tip.transpose();
            // Mid node turned by pi, at the top of the circle (0, L/pi).
            const auto mid = static_cast<std::size_t>(p.elements / 2);
            EXPECT_NEAR(s.state.x[mid].y(), L / kPi, 0.01 * L / kPi);
            EXPECT_NEAR(std::abs(logSo3(s.state.R[mid]).z()), kPi, 0.01 * kPi);
            // The tip triad is back to the reference orientation.
            EXPECT_LT((s.state.R.back() - Eigen::Matrix3d::Identity()).norm(), 0.02 * 2 * kPi);
        }
    }
}

// Cantilever with a transverse tip load at large deflection: Mattiasson K (1981) "Numerical results
// from large deflection beam and frame problems analysed by means of elliptic integrals",
// Int J Numer Meth Eng 17:145-153, Table 1: k = P L^2 / EI -> (horizontal tip displacement u/L,
// vertical tip deflection w/L, tip rotation).
TEST(CantileverLargeDeflection, MatchesMattiassonEllipticIntegralTable) {
    struct Row {
        double k, u, w, phi;
    };
    const Row rows[] = {{1.0, 0.05643, 0.30172, 0.46135},
                        {2.0, 0.16064, 0.49346, 0.78175},
                        {5.0, 0.38763, 0.71379, 1.21537},
                        {10.0, 0.55536, 0.81061, 1.43677}};
    CantileverParams p;
    p.elements = 40;
    const double EI = p.E * test::circleI(p.radius);
    const double L = p.length;
    for (const Row& r : rows) {
        FeModelSpec spec = cantilever(p);
        FeForceSpec f;
        f.at.node = p.elements;
        f.force = Eigen::Vector3d(0, -r.k * EI / (L * L), 0);
        spec.forces.push_back(f);
        const Solved s = solve(spec, 10);
        ASSERT_TRUE(s.report.ok()) << s.report.message;
        const Eigen::Vector3d d = s.state.x.back() - s.model->X0.back();
        EXPECT_NEAR(-d.x() / L, r.u, 0.005) << "k=" << r.k;
        EXPECT_NEAR(-d.y() / L, r.w, 0.005) << "k=" << r.k;
        EXPECT_NEAR(-logSo3(s.state.R.back()).z(), r.phi, 0.005 * r.phi) << "k=" << r.k;
    }
}

// A node on a line (only X free) held by a tension-only truss and an ordinary truss in parallel.
TEST(Truss, TensionOnlyTrussIsSlackInCompression) {
    FeModelSpec s;
    FeNodeSpec a;
    a.position = Eigen::Vector3d::Zero();
    FeNodeSpec b;
    b.position = Eigen::Vector3d(0.1, 0, 0);
    s.addNode(a);
    s.addNode(b);
    FeTrussSpec lig;
    lig.a.node = 0;
    lig.b.node = 1;
    lig.EA = 1000.0; // k = 10 kN/m
    lig.tensionOnly = true;
    FeTrussSpec bar = lig;
    bar.EA = 300.0; // k = 3 kN/m
    bar.tensionOnly = false;
    s.trusses = {lig, bar};
    FeConstraintSpec c0;
    c0.node = 0;
    c0.fixed.fill(true);
    FeConstraintSpec c1;
    c1.node = 1;
    c1.fixed.fill(true);
    c1.fixed[0] = false;
    s.constraints = {c0, c1};
    for (const double F : {1.0, -1.0}) {
        FeModelSpec spec = s;
        FeForceSpec f;
        f.at.node = 1;
        f.force = Eigen::Vector3d(F, 0, 0);
        spec.forces.push_back(f);
        const Solved r = solve(spec, 1);
        ASSERT_TRUE(r.report.ok()) << r.report.message;
        const double u = r.state.x[1].x() - 0.1;
        if (F > 0) {
            EXPECT_NEAR(u, F / (10000.0 + 3000.0), 1e-9);
        } else {
            EXPECT_NEAR(u, F / 3000.0, 1e-9);
        }
    }
}

// The assembled tangent is the symmetric part of the derivative of the internal forces in the
// exponential chart (checked by central differences on a deformed model with offsets).
TEST(Tangent, ConsistentWithFiniteDifferencesOfForces) {
    // kappa = 0: Euler-Bernoulli; 0.05: Timoshenko with Phi ~ 5 (shear-dominated segments).
    for (const double kappa : {0.0, 0.05}) {
        FeModelSpec s;
        for (int i = 0; i < 3; ++i) {
            FeNodeSpec n;
            n.position = Eigen::Vector3d(0.1 * i, 0.02 * i * i, 0.0);
            n.orientation = expSo3(Eigen::Vector3d(0.1 * i, -0.2, 0.3 * i));
            s.addNode(n);
        }
        FeBeamSpec b;
        b.E = 2e6;
        b.G = 0.8e6;
        b.A = 3e-4;
        b.Iy = 1e-8;
        b.Iz = 2e-8;
        b.J = 2.5e-8;
        b.shearCoefficient = kappa;
        b.a.node = 0;
        b.a.point = Eigen::Vector3d(0.0, 0.01, 0.0);
        b.b.node = 1;
        b.b.point = Eigen::Vector3d(0.1, 0.0, 0.01);
        s.beams.push_back(b);
        b.a.node = 1;
        b.a.point = Eigen::Vector3d(0.11, 0.03, 0.0);
        b.b.node = 2;
        b.b.point = Eigen::Vector3d(0.2, 0.08, -0.01);
        s.beams.push_back(b);
        FeTrussSpec t;
        t.a.node = 0;
        t.a.point = Eigen::Vector3d(0.0, -0.02, 0.0);
        t.b.node = 2;
        t.b.point = Eigen::Vector3d(0.2, 0.05, 0.02);
        t.EA = 50.0;
        t.restLength = 0.1; // pre-stretched: in tension
        s.trusses.push_back(t);
        FeSpringSpec sp;
        sp.at.node = 2;
        sp.at.point = Eigen::Vector3d(0.21, 0.09, 0.0);
        sp.stiffness = 100.0;
        sp.target = Eigen::Vector3d(0.25, 0.1, 0.03);
        s.springs.push_back(sp);
        FeForceSpec f;
        f.at.node = 2;
        f.at.point = Eigen::Vector3d(0.2, 0.1, 0.02);
        f.force = Eigen::Vector3d(0.3, -0.5, 0.2);
        s.forces.push_back(f);
        FeConstraintSpec c;
        c.node = 0;
        c.fixed.fill(true);
        s.constraints.push_back(c);
        auto model = FeModel::compile(s);
        FeState st = FeState::initial(*model, 1.0);
        // Deform.
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> u(-1, 1);
        for (int n = 1; n < 3; ++n) {
            const Eigen::Vector3d du = 0.01 * Eigen::Vector3d(u(rng), u(rng), u(rng));
            st.x[static_cast<std::size_t>(n)] += du;
            st.u[static_cast<std::size_t>(n)] += du;
            st.R[static_cast<std::size_t>(n)] =
                expSo3(0.3 * Eigen::Vector3d(u(rng), u(rng), u(rng))) *
                st.R[static_cast<std::size_t>(n)];
        }
        FeWorkspace ws(*model);
        FeAssembler::Options opt;
        FeAssembler::assemble(*model, st, ws, opt);
        const int nf = model->freeDofCount();
        const Eigen::MatrixXd K = FeAssembler::denseTangent(*model, ws);
        Eigen::VectorXd g0(nf);
        ws.work6n = ws.fint - ws.fext;
        FeConfiguration::gatherResidual(*model, ws.work6n, g0);
        const double E0 = ws.energies.strain + ws.energies.spring + ws.energies.external;

        Eigen::MatrixXd fd(nf, nf);
        Eigen::VectorXd gradFd(nf);
        const double h = 1e-6;
        for (int j = 0; j < nf; ++j) {
            Eigen::VectorXd d = Eigen::VectorXd::Zero(nf);
            d(j) = h;
            FeState sp1 = st;
            FeConfiguration::applyIncrement(*model, sp1, d, 1.0);
            FeState sm1 = st;
            FeConfiguration::applyIncrement(*model, sm1, d, -1.0);
            Eigen::VectorXd gp(nf);
            Eigen::VectorXd gm(nf);
            FeAssembler::Options noK;
            noK.tangent = false;
            FeAssembler::assemble(*model, sp1, ws, noK);
            const double Ep = ws.energies.strain + ws.energies.spring + ws.energies.external;
            ws.work6n = ws.fint - ws.fext;
            FeConfiguration::gatherResidual(*model, ws.work6n, gp);
            FeAssembler::assemble(*model, sm1, ws, noK);
            const double Em = ws.energies.strain + ws.energies.spring + ws.energies.external;
            ws.work6n = ws.fint - ws.fext;
            FeConfiguration::gatherResidual(*model, ws.work6n, gm);
            fd.col(j) = (gp - gm) / (2 * h);
            gradFd(j) = (Ep - Em) / (2 * h);
        }
        (void)E0;
        // Forces are the energy gradient.
        EXPECT_LT((gradFd - g0).norm(), 1e-6 * g0.norm());
        const Eigen::MatrixXd sym = 0.5 * (fd + fd.transpose());
        EXPECT_LT((sym - K).norm(), 1e-5 * K.norm()) << "kappa " << kappa << "\nK\n"
                                                     << K << "\nFD\n"
                                                     << sym;
    }
}

// The chord kernel (the assembler's fast path, 9 chord variables) is the same element as the
// reference 12x12 evaluation: energy, forces and tangent agree to round-off on random deformed
// configurations, Euler-Bernoulli and Timoshenko.
TEST(BeamKernel, ChordKernelMatchesTheReferenceElement) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int trial = 0; trial < 50; ++trial) {
        BeamSection s;
        s.L0 = 0.01 + 0.1 * std::abs(u(rng));
        s.EA = 1e3 * (1.5 + u(rng));
        s.GJ = 0.2 * (1.5 + u(rng));
        s.EIy = 0.1 * (1.5 + u(rng));
        s.EIz = 0.3 * (1.5 + u(rng));
        s.phi2 = trial % 2 ? 5 * std::abs(u(rng)) : 0.0;
        s.phi3 = trial % 2 ? 50 * std::abs(u(rng)) : 0.0;
        const Eigen::Vector3d d =
            s.L0 * (Eigen::Vector3d::UnitX() + 0.3 * Eigen::Vector3d(u(rng), u(rng), u(rng)));
        const Eigen::Matrix3d T1 = expSo3(0.5 * Eigen::Vector3d(u(rng), u(rng), u(rng)));
        const Eigen::Matrix3d T2 = expSo3(0.5 * Eigen::Vector3d(u(rng), u(rng), u(rng)));
        Vector12d g;
        Matrix12d H;
        BeamStress st;
        const double E = evaluateBeamChord(s, d, T1, T2, g, &H, &st);
        BeamChordForce f;
        BeamChordTangent h;
        BeamStress sk;
        const double Ek = evaluateBeamKernel(beamStiffness(s), d, T1.col(1), T1.col(2), T2.col(1),
                                             T2.col(2), f, &h, &sk);
        const double scaleG = g.norm();
        const double scaleH = H.norm();
        EXPECT_NEAR(Ek, E, 1e-12 * std::abs(E) + 1e-300);
        EXPECT_LT((g.segment<3>(6) - f.gd).norm(), 1e-12 * scaleG);
        EXPECT_LT((g.segment<3>(0) + f.gd).norm(), 1e-12 * scaleG);
        EXPECT_LT((g.segment<3>(3) - f.g1).norm(), 1e-12 * scaleG);
        EXPECT_LT((g.segment<3>(9) - f.g2).norm(), 1e-12 * scaleG);
        EXPECT_NEAR(sk.moment3b, st.moment3b, 1e-12 * std::abs(st.moment3b) + 1e-300);
        // 12x12 from the chord blocks: d = p2 - p1.
        Matrix12d Hk;
        const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
        (void)I;
        Hk.block<3, 3>(0, 0) = h.block(0, 0);
        Hk.block<3, 3>(6, 6) = h.block(0, 0);
        Hk.block<3, 3>(0, 6) = -h.block(0, 0);
        Hk.block<3, 3>(6, 0) = -h.block(0, 0);
        Hk.block<3, 3>(0, 3) = -h.block(0, 1);
        Hk.block<3, 3>(6, 3) = h.block(0, 1);
        Hk.block<3, 3>(0, 9) = -h.block(0, 2);
        Hk.block<3, 3>(6, 9) = h.block(0, 2);
        Hk.block<3, 3>(3, 0) = -h.block(0, 1).transpose();
        Hk.block<3, 3>(3, 6) = h.block(0, 1).transpose();
        Hk.block<3, 3>(9, 0) = -h.block(0, 2).transpose();
        Hk.block<3, 3>(9, 6) = h.block(0, 2).transpose();
        Hk.block<3, 3>(3, 3) = h.block(1, 1);
        Hk.block<3, 3>(3, 9) = h.block(1, 2);
        Hk.block<3, 3>(9, 3) = h.block(1, 2).transpose();
        Hk.block<3, 3>(9, 9) = h.block(2, 2);
        EXPECT_LT((Hk - H).norm(), 1e-12 * scaleH) << "trial " << trial << "\n" << (Hk - H);
    }
}

} // namespace
} // namespace spine::engine
