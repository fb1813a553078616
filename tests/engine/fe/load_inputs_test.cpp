// Loads, springs and prescribed values as state inputs (FeLoadInputs, FeState::prescribed): set
// between solves or steps without a compile, they give the analytic solutions and the results of
// the same loads compiled into the model, and the implicit step after a changed input is the
// step without the record of the last evaluation.
#include "fe_test_models.h"

#include "engine/fe/fe_assembler.h"
#include "engine/fe/fe_implicit_integrator.h"
#include "engine/fe/fe_model.h"
#include "engine/fe/fe_state.h"
#include "engine/fe/fe_static_solver.h"
#include "engine/fe/so3.h"

#include <gtest/gtest.h>

#include <cmath>

namespace spine::engine {
namespace {

using test::cantilever;
using test::CantileverParams;

// Static solve to load scale 1 from the reference configuration with the inputs of `inputs`.
FeState solveWith(const FeModel& model, const FeState& inputs) {
    FeState st = FeState::initial(model, 0.0);
    st.assignInputs(inputs);
    st.loadScale = 0.0;
    FeWorkspace ws(model);
    FeStaticOptions o;
    o.increments = 2;
    o.tolerance = 1e-10;
    const FeSolveReport r = FeStaticSolver::solve(model, st, ws, 1.0, o);
    EXPECT_TRUE(r.ok()) << r.message;
    return st;
}

FeState solveInitial(const FeModelSpec& spec) {
    auto model = FeModel::compile(spec);
    return solveWith(*model, FeState::initial(*model));
}

void expectSameConfiguration(const FeState& a, const FeState& b) {
    ASSERT_EQ(a.x.size(), b.x.size());
    for (std::size_t n = 0; n < a.x.size(); ++n) {
        EXPECT_EQ(a.u[n], b.u[n]) << "node " << n;
        EXPECT_EQ(a.R[n], b.R[n]) << "node " << n;
    }
}

double maxDifference(const FeState& a, const FeState& b) {
    double d = 0;
    for (std::size_t n = 0; n < a.x.size(); ++n) {
        d = std::max({d, (a.u[n] - b.u[n]).norm(), (a.R[n] - b.R[n]).norm()});
    }
    return d;
}

// A tip force set in the state of a model whose force slot starts at rest (zero, at another
// node): the Euler-Bernoulli deflection P L^3 / (3 EI), and bitwise the solution of the force
// compiled into the model.
TEST(LoadInputs, TipForceSetInTheStateGivesTheAnalyticDeflectionAndTheCompiledResult) {
    CantileverParams p;
    const double EI = p.E * test::circleI(p.radius);
    const double L = p.length;
    const double P = 1e-4; // N: linear regime
    FeModelSpec compiled = cantilever(p);
    FeForceSpec f;
    f.at.node = p.elements;
    f.force = Eigen::Vector3d(0, -P, 0);
    compiled.forces.push_back(f);
    FeModelSpec slot = cantilever(p);
    FeForceSpec idle;
    idle.at.node = 3;
    slot.forces.push_back(idle);
    auto model = FeModel::compile(slot);
    FeState in = FeState::initial(*model);
    in.forceAt[0] = in.attachment(p.elements, model->X0.back());
    in.force[0] = Eigen::Vector3d(0, -P, 0);
    EXPECT_EQ(in.checkInputs(*model), "");
    const FeState s = solveWith(*model, in);
    const double tip = -(s.x.back().y() - model->X0.back().y());
    EXPECT_NEAR(tip, P * L * L * L / (3 * EI), 1e-4 * P * L * L * L / (3 * EI));
    expectSameConfiguration(s, solveInitial(compiled));

    // The same slot at a point off the axis: the compiled force at that point.
    const Eigen::Vector3d point(L, 0.02, 0.01);
    compiled.forces[0].at.point = point;
    in.forceAt[0] = in.attachment(p.elements, point);
    expectSameConfiguration(solveWith(*model, in), solveInitial(compiled));
}

// A spring attached at run time at a node and an offset (the model's spring slot starts off, at
// the fixed base) is the spring declared in the spec there. On the tip node itself: the series
// compliance, tip deflection k c t / (1 + k c) with c = L^3 / (3 EI).
TEST(LoadInputs, SpringAttachedAtRunTimeIsTheDeclaredSpring) {
    CantileverParams p;
    const double EI = p.E * test::circleI(p.radius);
    const double L = p.length;
    const double c = L * L * L / (3 * EI);
    const double k = 0.5 / c; // the tip moves a third of the way to the target
    const double t = 1e-5;    // m: linear regime
    FeModelSpec slot = cantilever(p);
    FeSpringSpec idle;
    idle.at.node = 0;
    slot.springs.push_back(idle);
    auto model = FeModel::compile(slot);
    FeState in = FeState::initial(*model);
    in.springAt[0] = in.attachment(p.elements, model->X0.back());
    in.springStiffness[0] = k;
    in.springTarget[0] = model->X0.back() + Eigen::Vector3d(0, t, 0);
    const FeState s = solveWith(*model, in);
    EXPECT_NEAR(s.x.back().y(), k * c * t / (1 + k * c), 1e-4 * t);

    for (const Eigen::Vector3d& point :
         {Eigen::Vector3d(L, 0, 0), Eigen::Vector3d(L, 0.03, -0.02)}) {
        FeModelSpec declared = cantilever(p);
        FeSpringSpec sp;
        sp.at.node = p.elements;
        sp.at.point = point;
        sp.stiffness = 200 * k;
        sp.target = point + Eigen::Vector3d(0.01, 0.05, 0.02); // large motion
        declared.springs.push_back(sp);
        in.springAt[0] = in.attachment(p.elements, point);
        in.springStiffness[0] = sp.stiffness;
        in.springTarget[0] = sp.target;
        const FeState runTime = solveWith(*model, in);
        EXPECT_GT(runTime.x.back().y(), 0.01);
        expectSameConfiguration(runTime, solveInitial(declared));
    }
}

// A spring switched on, then off or detached: the solution returns to the unloaded one (the
// compiled tip force alone).
TEST(LoadInputs, SpringSwitchedOffOrDetachedReturnsToTheSolutionWithoutIt) {
    CantileverParams p;
    p.elements = 10;
    FeModelSpec spec = cantilever(p);
    FeForceSpec f;
    f.at.node = p.elements;
    f.force = Eigen::Vector3d(0, -0.2, 0);
    spec.forces.push_back(f);
    FeSpringSpec sp;
    sp.at.node = 5;
    sp.target = Eigen::Vector3d(0.2, 0.05, 0);
    spec.springs.push_back(sp); // stiffness 0: off
    auto model = FeModel::compile(spec);
    FeWorkspace ws(*model);
    FeState s = FeState::initial(*model, 0.0);
    FeStaticOptions o;
    o.tolerance = 1e-12;
    ASSERT_TRUE(FeStaticSolver::solve(*model, s, ws, 1.0, o).ok());
    const FeState unloaded = s;
    EXPECT_LT(unloaded.x.back().y(), -0.005);
    for (const bool detach : {false, true}) {
        s.springStiffness[0] = 50;
        s.springAt[0] = s.attachment(7, s.x[7] + Eigen::Vector3d(0, 0.01, 0));
        ASSERT_TRUE(FeStaticSolver::equilibrate(*model, s, ws, o).ok());
        EXPECT_GT(maxDifference(s, unloaded), 1e-3);
        EXPECT_GT(ws.energies.spring, 0);
        if (detach) {
            s.springAt[0].node = -1;
        } else {
            s.springStiffness[0] = 0;
        }
        ASSERT_TRUE(FeStaticSolver::equilibrate(*model, s, ws, o).ok());
        EXPECT_LT(maxDifference(s, unloaded), 1e-9) << (detach ? "detached" : "off");
        EXPECT_EQ(ws.energies.spring, 0);
    }
}

// A follower moment set in the state of a model that declared the slot a follower (the block LU
// of the non-symmetric tangent): the circular arc of curvature M / EI, and bitwise the solution
// of the follower moment compiled into the model; the slot moved to another node likewise.
TEST(LoadInputs, FollowerMomentInTheStateIsTheCompiledFollowerMoment) {
    CantileverParams p;
    p.elements = 40;
    const double EI = p.E * test::circleI(p.radius);
    const double L = p.length;
    const Eigen::Vector3d M(0, 0, 0.5 * EI / L); // tip rotation 0.5 rad
    FeModelSpec slot = cantilever(p);
    FeMomentSpec idle;
    idle.node = 1;
    idle.follower = true;
    slot.moments.push_back(idle);
    auto model = FeModel::compile(slot);
    ASSERT_TRUE(model->nonSymmetricTangent);
    for (const int node : {p.elements, p.elements / 2}) {
        FeState in = FeState::initial(*model);
        in.momentNode[0] = node;
        in.moment[0] = model->R0[static_cast<std::size_t>(node)].transpose() * M; // node frame
        const FeState s = solveWith(*model, in);
        const double theta = M.z() * L * node / p.elements / EI;
        EXPECT_NEAR(logSo3(s.R[static_cast<std::size_t>(node)]).z(), theta, 1e-4 * theta);
        FeModelSpec compiled = cantilever(p);
        FeMomentSpec m;
        m.node = node;
        m.moment = M;
        m.follower = true;
        compiled.moments.push_back(m);
        expectSameConfiguration(s, solveInitial(compiled));
    }
}

// A prescribed value set in the state (which DOFs are fixed is the model's): the base moved by
// 1 cm plus the linear tip deflection P L^3 / (3 EI), and bitwise the compiled prescribed value.
TEST(LoadInputs, PrescribedValueInTheStateIsTheCompiledOne) {
    CantileverParams p;
    p.elements = 10;
    const double EI = p.E * test::circleI(p.radius);
    const double L = p.length;
    const double P = 1e-4;
    FeModelSpec spec = cantilever(p);
    FeForceSpec f;
    f.at.node = p.elements;
    f.force = Eigen::Vector3d(0, -P, 0);
    spec.forces.push_back(f);
    auto model = FeModel::compile(spec);
    FeState in = FeState::initial(*model);
    std::array<double, 6>* base = in.prescribedOf(*model, 0);
    ASSERT_NE(base, nullptr);
    EXPECT_EQ(in.prescribedOf(*model, 1), nullptr);
    (*base)[1] = 0.01;
    const FeState s = solveWith(*model, in);
    EXPECT_EQ(s.x.front().y(), 0.01);
    EXPECT_NEAR(s.x.back().y(), 0.01 - P * L * L * L / (3 * EI), 1e-4 * P * L * L * L / (3 * EI));
    spec.constraints[0].value[1] = 0.01;
    expectSameConfiguration(s, solveInitial(spec));
}

// The implicit step after a change of any load input (a force's value or point, a moment's
// value, a spring moved to another node, detached) is the step without the record of the last
// evaluation: bitwise, or to round-off where the record's load tangent was removed and the new
// one added.
TEST(LoadInputs, StepAfterChangedInputsMatchesTheStepWithoutReuse) {
    CantileverParams p;
    p.elements = 10;
    p.totalMass = 3.0;
    FeModelSpec spec = cantilever(p);
    FeForceSpec f;
    f.at.node = p.elements;
    f.force = Eigen::Vector3d(0, -0.5, 0);
    spec.forces.push_back(f);
    FeMomentSpec m;
    m.node = p.elements;
    spec.moments.push_back(m);
    FeSpringSpec sp;
    sp.at.node = p.elements;
    sp.at.point = Eigen::Vector3d(p.length, 0.01, 0);
    sp.stiffness = 20;
    sp.target = Eigen::Vector3d(p.length, 0.02, 0);
    spec.springs.push_back(sp);
    auto model = FeModel::compile(spec);
    FeImplicitOptions o;
    o.dt = 2e-3;
    o.maxIterations = 1;
    o.acceptUnconverged = true;
    const FeImplicitIntegrator im(*model, o);
    for (int change = 0; change < 6; ++change) {
        FeWorkspace ws(*model);
        FeState s = FeState::initial(*model, 0.5);
        im.initialize(s, ws);
        for (int i = 0; i < 5; ++i) {
            ASSERT_TRUE(im.step(s, ws).ok());
        }
        switch (change) {
        case 1:
            s.force[0].x() = 0.3;
            break;
        case 2:
            s.forceAt[0] = s.attachment(4, s.x[4] + Eigen::Vector3d(0, 0.02, 0));
            break;
        case 3:
            s.moment[0] = Eigen::Vector3d(0.01, 0, 0.02);
            break;
        case 4:
            s.springAt[0] = s.attachment(6, s.x[6] + Eigen::Vector3d(0, 0, 0.01));
            break;
        case 5:
            s.springAt[0].node = -1;
            break;
        default:
            break;
        }
        FeWorkspace noRecord = ws;
        noRecord.lastEvaluation.valid = false;
        FeState s2 = s;
        for (int i = 0; i < 3; ++i) {
            ASSERT_TRUE(im.step(s, ws).ok());
            ASSERT_TRUE(im.step(s2, noRecord).ok());
        }
        const double tol = change == 0 ? 0.0 : 1e-12;
        EXPECT_LE(maxDifference(s, s2), tol * p.length) << "change " << change;
        EXPECT_LE((s.v - s2.v).norm(), tol * std::max(1.0, s.v.norm())) << "change " << change;
    }
}

TEST(LoadInputs, CheckInputsNamesTheField) {
    CantileverParams p;
    p.elements = 4;
    FeModelSpec spec = cantilever(p);
    FeSpringSpec sp;
    sp.at.node = 4;
    spec.springs.push_back(sp);
    FeForceSpec f;
    f.at.node = 4;
    spec.forces.push_back(f);
    auto model = FeModel::compile(spec);
    FeState s = FeState::initial(*model);
    EXPECT_EQ(s.checkInputs(*model), "");
    s.springAt[0].node = -1; // detached
    EXPECT_EQ(s.checkInputs(*model), "");
    s.springAt[0].node = 9;
    EXPECT_EQ(s.checkInputs(*model), "springAt[0].node 9 is not a node of the model");
    s.springAt[0].node = 2;
    s.springStiffness[0] = -1;
    EXPECT_EQ(s.checkInputs(*model), "springStiffness[0] must be >= 0");
    s.springStiffness[0] = 1;
    s.force[0].y() = NAN;
    EXPECT_EQ(s.checkInputs(*model), "force[0] is not finite");
    s.force[0].y() = 0;
    s.force.push_back(Eigen::Vector3d::Zero());
    EXPECT_EQ(s.checkInputs(*model), "force: 2 entries for the model's 1");
}

} // namespace
} // namespace spine::engine
