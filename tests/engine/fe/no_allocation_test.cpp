// The real-time steps (implicit, explicit, static equilibrium iterations) allocate nothing: global
// operator new/delete are replaced in this executable by counting versions.
#include "fe_test_models.h"

#include "engine/fe/fe_explicit_integrator.h"
#include "engine/fe/fe_implicit_integrator.h"
#include "engine/fe/fe_model.h"
#include "engine/fe/fe_static_solver.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> gAllocations{0};
// Not inlined: GCC would otherwise match the inlined std::free against the replaced operator new
// at some call sites (-Wmismatched-new-delete).
[[gnu::noinline]] void release(void* p) noexcept {
    std::free(p);
}
} // namespace

void* operator new(std::size_t n) {
    ++gAllocations;
    if (void* p = std::malloc(n == 0 ? 1 : n)) {
        return p;
    }
    throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
    return operator new(n);
}
void* operator new(std::size_t n, std::align_val_t a) {
    ++gAllocations;
    const std::size_t al = static_cast<std::size_t>(a);
    if (void* p = std::aligned_alloc(al, (n + al - 1) / al * al)) {
        return p;
    }
    throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) {
    return operator new(n, a);
}
void operator delete(void* p) noexcept {
    release(p);
}
void operator delete[](void* p) noexcept {
    release(p);
}
void operator delete(void* p, std::size_t) noexcept {
    release(p);
}
void operator delete[](void* p, std::size_t) noexcept {
    release(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
    release(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
    release(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
    release(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
    release(p);
}

namespace spine::engine {
namespace {

FeModelSpec hapticCantilever() {
    test::CantileverParams p;
    p.elements = 60;
    p.totalMass = 3.0;
    FeModelSpec s = test::cantilever(p);
    s.rayleighAlpha = 2.0;
    s.rayleighBeta = 1e-4;
    FeSpringSpec sp;
    sp.at.node = p.elements;
    sp.at.point = Eigen::Vector3d(p.length, 0.01, 0);
    sp.stiffness = 200.0;
    sp.target = sp.at.point;
    s.springs.push_back(sp);
    FeForceSpec f;
    f.at.node = p.elements / 2;
    f.force = Eigen::Vector3d(0, -1, 0);
    s.forces.push_back(f);
    FeTrussSpec t;
    t.a.node = 0;
    t.a.point = Eigen::Vector3d(0, 0.05, 0);
    t.b.node = p.elements / 2;
    t.b.point = Eigen::Vector3d(p.length / 2, 0.01, 0);
    t.EA = 100.0;
    s.trusses.push_back(t);
    return s;
}

/// What `steps` implicit steps of `spec` did once the integrator had run one step: the heap
/// allocations made, the steps that succeeded, the final state. The spring target moves each step
/// (the haptic device moves).
struct ImplicitRun {
    long allocations = 0;
    int ok = 0;
    Eigen::Vector3d tip = Eigen::Vector3d::Zero();
};

ImplicitRun runImplicitSteps(const FeModelSpec& spec, int steps) {
    auto model = FeModel::compile(spec);
    FeWorkspace ws(*model);
    FeState s = FeState::initial(*model, 1.0);
    FeImplicitOptions o;
    o.dt = 1e-3;
    o.maxIterations = 3;
    o.acceptUnconverged = true;
    FeImplicitIntegrator im(*model, o);
    im.initialize(s, ws);
    ImplicitRun run;
    if (!im.step(s, ws).ok())
        return run;
    const long before = gAllocations.load();
    for (int i = 0; i < steps; ++i) {
        s.springTarget[0].y() += 1e-4;
        run.ok += im.step(s, ws).ok() ? 1 : 0;
    }
    run.allocations = gAllocations.load() - before;
    run.tip = s.x.back();
    return run;
}

TEST(NoAllocation, ImplicitStepsWithMovingSpringTarget) {
    const ImplicitRun run = runImplicitSteps(hapticCantilever(), 200);
    EXPECT_EQ(run.allocations, 0);
    EXPECT_EQ(run.ok, 200);
    EXPECT_GT(run.tip.y(), 0.001); // the spring pulled the tip up
}

// The same with follower loads: a non-symmetric tangent (block LU path).
TEST(NoAllocation, ImplicitStepsWithFollowerLoads) {
    FeModelSpec spec = hapticCantilever();
    FeForceSpec f;
    f.at.node = static_cast<int>(spec.nodes.size()) - 1;
    f.force = Eigen::Vector3d(0, 0, -0.5);
    f.follower = true;
    spec.forces.push_back(f);
    FeMomentSpec m;
    m.node = f.at.node;
    m.moment = Eigen::Vector3d(0.01, 0.0, 0.02);
    m.follower = true;
    spec.moments.push_back(m);
    ASSERT_TRUE(FeModel::compile(spec)->nonSymmetricTangent);
    const ImplicitRun run = runImplicitSteps(spec, 100);
    EXPECT_EQ(run.allocations, 0);
    EXPECT_EQ(run.ok, 100);
}

// The inputs of step i of a session that grabs, moves and releases the spring (at changing nodes
// and offsets), changes the force's value and point, and moves the prescribed base.
void changeInputs(const FeModel& model, FeState& s, int i) {
    const int n = 10 + (7 * i) % 50;
    const auto k = static_cast<std::size_t>(n);
    switch (i % 5) {
    case 0: // grab at a new node and offset
        s.springAt[0] = s.attachment(n, s.x[k] + Eigen::Vector3d(0, 0.01, 0.002 * (i % 3)));
        s.springTarget[0] = s.x[k] + Eigen::Vector3d(0, 0.012, 0);
        s.springStiffness[0] = 200.0;
        break;
    case 1: // drag
        s.springTarget[0].y() += 1e-3;
        break;
    case 2: // release (off, or detached)
        if (i % 2 == 0) {
            s.springStiffness[0] = 0;
        } else {
            s.springAt[0].node = -1;
        }
        break;
    case 3: // the force's value and point
        s.force[0] = Eigen::Vector3d(0.1, -1.0 - 0.001 * i, 0);
        s.forceAt[0] = s.attachment(n, s.x[k] + Eigen::Vector3d(0, 0, 0.01));
        break;
    default: // the base
        (*s.prescribedOf(model, 0))[1] = 1e-5 * (i % 7);
        break;
    }
}

// Grabs, drags and releases of the spring, changed forces and a moving base between steps.
TEST(NoAllocation, ImplicitStepsWithChangedInputs) {
    auto model = FeModel::compile(hapticCantilever());
    FeWorkspace ws(*model);
    FeState s = FeState::initial(*model, 1.0);
    FeImplicitOptions o;
    o.dt = 1e-3;
    o.maxIterations = 3;
    o.acceptUnconverged = true;
    FeImplicitIntegrator im(*model, o);
    im.initialize(s, ws);
    ASSERT_TRUE(im.step(s, ws).ok());
    const Eigen::Vector3d before = s.x.back();
    const long allocations = gAllocations.load();
    int ok = 0;
    for (int i = 0; i < 200; ++i) {
        changeInputs(*model, s, i);
        ok += im.step(s, ws).ok() ? 1 : 0;
    }
    EXPECT_EQ(gAllocations.load() - allocations, 0);
    EXPECT_EQ(ok, 200);
    EXPECT_GT((s.x.back() - before).norm(), 1e-4); // the inputs moved it
}

TEST(NoAllocation, ExplicitSteps) {
    auto model = FeModel::compile(hapticCantilever());
    FeWorkspace ws(*model);
    FeState s = FeState::initial(*model, 1.0);
    const double dt = 0.5 * FeExplicitIntegrator::stableTimeStep(*model, s, ws);
    FeExplicitIntegrator ex(*model, dt);
    ex.initialize(s, ws);
    ASSERT_TRUE(ex.step(s, ws).ok());
    const long before = gAllocations.load();
    for (int i = 0; i < 500; ++i) {
        s.springTarget[0].y() += 1e-6;
        ASSERT_TRUE(ex.step(s, ws).ok());
    }
    EXPECT_EQ(gAllocations.load() - before, 0);
    EXPECT_GT(std::abs(s.x[30].y()), 1e-9); // it moved under the load
}

TEST(NoAllocation, StaticEquilibriumIterations) {
    auto model = FeModel::compile(hapticCantilever());
    FeWorkspace ws(*model);
    FeState s = FeState::initial(*model, 0.0);
    ASSERT_TRUE(FeStaticSolver::equilibrate(*model, s, ws).ok());
    s.loadScale = 1.0;
    const long before = gAllocations.load();
    const FeSolveReport r = FeStaticSolver::equilibrate(*model, s, ws);
    EXPECT_EQ(gAllocations.load() - before, 0);
    EXPECT_TRUE(r.ok());
    EXPECT_GT(r.iterations, 0);
}

TEST(NoAllocation, ExplicitStepsWithChangedInputs) {
    auto model = FeModel::compile(hapticCantilever());
    FeWorkspace ws(*model);
    FeState s = FeState::initial(*model, 1.0);
    const double dt = 0.5 * FeExplicitIntegrator::stableTimeStep(*model, s, ws);
    FeExplicitIntegrator ex(*model, dt);
    ex.initialize(s, ws);
    ASSERT_TRUE(ex.step(s, ws).ok());
    const long before = gAllocations.load();
    for (int i = 0; i < 500; ++i) {
        changeInputs(*model, s, i / 20);
        ASSERT_TRUE(ex.step(s, ws).ok());
    }
    EXPECT_EQ(gAllocations.load() - before, 0);
}

TEST(NoAllocation, StaticEquilibriumWithChangedInputs) {
    auto model = FeModel::compile(hapticCantilever());
    FeWorkspace ws(*model);
    FeState s = FeState::initial(*model, 1.0);
    ASSERT_TRUE(FeStaticSolver::equilibrate(*model, s, ws).ok());
    const long before = gAllocations.load();
    for (int i = 0; i < 10; ++i) {
        changeInputs(*model, s, i);
        EXPECT_TRUE(FeStaticSolver::equilibrate(*model, s, ws).ok());
    }
    EXPECT_EQ(gAllocations.load() - before, 0);
}

} // namespace
} // namespace spine::engine
