// spinelab-bench: prints steps per second of the implicit step (assembly + one Newton iteration +
// solve) and of the explicit step, for the reference cantilever (473 / 2,000 / 8,000 nodes, L 0.45
// m, r 0.01 m, E 1e8 Pa, nu 0.4, 3 kg lumped, base fixed, 5 N tip force, implicit dt 1 ms) and for
// the spine models built from the default template.
#include "engine/anatomy/spine_builder.h"
#include "engine/anatomy/template_data.h"
#include "engine/fe/fe_assembler.h"
#include "engine/fe/fe_configuration.h"
#include "engine/fe/fe_explicit_integrator.h"
#include "engine/fe/fe_implicit_integrator.h"
#include "engine/fe/fe_model.h"
#include "engine/fe/spine_fe_model.h"

#include <chrono>
#include <cstdio>
#include <numbers>
#include <string>

namespace {

using namespace spine::engine;

FeModelSpec cantilever(int nodes) {
    FeModelSpec s;
    const int elements = nodes - 1;
    const double L = 0.45;
    const double r = 0.01;
    const double A = std::numbers::pi * r * r;
    const double I = std::numbers::pi * r * r * r * r / 4;
    for (int i = 0; i < nodes; ++i) {
        FeNodeSpec n;
        n.position = Eigen::Vector3d(L * i / elements, 0, 0);
        s.addNode(n);
    }
    for (int i = 0; i < elements; ++i) {
        FeBeamSpec b;
        b.a.node = i;
        b.b.node = i + 1;
        b.E = 1e8;
        b.G = 1e8 / 2.8;
        b.A = A;
        b.Iy = I;
        b.Iz = I;
        b.J = 2 * I;
        b.density = 3.0 / (A * L);
        b.axis2 = Eigen::Vector3d::UnitY();
        s.beams.push_back(b);
    }
    FeConstraintSpec c;
    c.node = 0;
    c.fixed.fill(true);
    s.constraints.push_back(c);
    FeForceSpec f;
    f.at.node = elements;
    f.force = Eigen::Vector3d(0, -5, 0);
    s.forces.push_back(f);
    return s;
}

template <class F>
double stepsPerSecond(F&& step, double seconds) {
    using Clock = std::chrono::steady_clock;
    int n = 0;
    const auto t0 = Clock::now();
    double elapsed = 0;
    while (elapsed < seconds) {
        for (int k = 0; k < 10; ++k) {
            step();
        }
        n += 10;
        elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
    }
    return n / elapsed;
}

void row(const std::string& name, const FeModelSpec& spec, double seconds) {
    auto model = FeModel::compile(spec);
    FeWorkspace ws(*model);
    FeState s = FeState::initial(*model, 1.0);
    FeImplicitOptions o;
    o.dt = 1e-3;
    o.maxIterations = 1;
    o.acceptUnconverged = true;
    FeImplicitIntegrator im(*model, o);
    im.initialize(s, ws);
    const double imp = stepsPerSecond([&] { im.step(s, ws); }, seconds);
    FeState e = FeState::initial(*model, 1.0);
    const double dtc = FeExplicitIntegrator::stableTimeStep(*model, e, ws);
    FeExplicitIntegrator ex(*model, 0.5 * dtc);
    ex.initialize(e, ws);
    const double exp = stepsPerSecond([&] { ex.step(e, ws); }, seconds);
    std::printf("| %-34s | %6d | %6d | %12.0f | %12.0f | %10.3g |\n", name.c_str(),
                model->nodeCount(), model->freeDofCount(), imp, exp, 0.5 * dtc);
}

} // namespace

// --profile MODEL STEPS [explicit]: runs STEPS steps of one model (cantilever473, spine28) and
// nothing else, for valgrind --tool=callgrind (instruction counts per step).
int profile(const std::string& which, int steps, bool explicitStep) {
    FeModelSpec spec;
    if (which == "cantilever473") {
        spec = cantilever(473);
    } else {
        const SpineAnatomy anatomy = buildSpine(defaultSpineSpec());
        SpineFeOptions o;
        o.elementsPerDisc = 28;
        SpineFeModel m = buildSpineFeModel(anatomy, SpineFeParameters::loadDefault(), o);
        m.fixPelvis();
        FeForceSpec f;
        f.at.node = m.nodeOf("T1");
        f.force = Eigen::Vector3d(40, 0, 0);
        m.spec.forces.push_back(f);
        spec = m.spec;
    }
    auto model = FeModel::compile(spec);
    FeWorkspace ws(*model);
    FeState s = FeState::initial(*model, 1.0);
    if (explicitStep) {
        const double dtc = FeExplicitIntegrator::stableTimeStep(*model, s, ws);
        FeExplicitIntegrator ex(*model, 0.5 * dtc);
        ex.initialize(s, ws);
        for (int i = 0; i < steps; ++i) {
            ex.step(s, ws);
        }
    } else {
        FeImplicitOptions o;
        o.dt = 1e-3;
        o.maxIterations = 1;
        o.acceptUnconverged = true;
        FeImplicitIntegrator im(*model, o);
        im.initialize(s, ws);
        for (int i = 0; i < steps; ++i) {
            im.step(s, ws);
        }
    }
    double sum = 0;
    for (const Eigen::Vector3d& u : s.u) {
        sum += u.norm();
    }
    std::printf("%s: %d %s steps, sum |u| %.12g m\n", which.c_str(), steps,
                explicitStep ? "explicit" : "implicit", sum);
    return 0;
}

// --phases MODEL: the cost of the parts of one implicit step (assembly with tangent, block
// factorisation, solve), each repeated on the same data.
int phases(const std::string& which) {
    FeModelSpec spec;
    if (which == "cantilever473") {
        spec = cantilever(473);
    } else {
        const SpineAnatomy anatomy = buildSpine(defaultSpineSpec());
        SpineFeOptions o;
        o.elementsPerDisc = 28;
        SpineFeModel m = buildSpineFeModel(anatomy, SpineFeParameters::loadDefault(), o);
        m.fixPelvis();
        FeForceSpec f;
        f.at.node = m.nodeOf("T1");
        f.force = Eigen::Vector3d(40, 0, 0);
        m.spec.forces.push_back(f);
        spec = m.spec;
    }
    auto model = FeModel::compile(spec);
    FeWorkspace ws(*model);
    FeState s = FeState::initial(*model, 1.0);
    FeAssembler::Options opt;
    opt.massFactor = 4e6;
    const double ta = stepsPerSecond([&] { FeAssembler::assemble(*model, s, ws, opt); }, 0.5);
    ws.residual6n = ws.fext - ws.fint;
    const double tf = stepsPerSecond(
        [&] {
            FeAssembler::assemble(*model, s, ws, opt);
            ws.blockSolver.factorize(model->blocks);
        },
        0.5);
    ws.delta6n = ws.residual6n;
    FeConfiguration::maskFixed(*model, ws.delta6n);
    const double ts = stepsPerSecond(
        [&] {
            ws.delta6n = ws.residual6n;
            FeConfiguration::maskFixed(*model, ws.delta6n);
            ws.blockSolver.solveInPlace(model->blocks, ws.delta6n);
        },
        0.5);
    std::printf("%s: assembly %.1f us, factorisation %.1f us, solve %.1f us\n", which.c_str(),
                1e6 / ta, 1e6 / tf - 1e6 / ta, 1e6 / ts);
    return 0;
}

int main(int argc, char** argv) {
    if (argc >= 3 && std::string(argv[1]) == "--phases") {
        return phases(argv[2]);
    }
    if (argc >= 4 && std::string(argv[1]) == "--profile") {
        return profile(argv[2], std::stoi(argv[3]), argc >= 5 && std::string(argv[4]) == "explicit");
    }
    const double seconds = argc > 1 ? std::stod(argv[1]) : 1.0;
    std::printf("| %-34s | %6s | %6s | %12s | %12s | %10s |\n", "model", "nodes", "DOFs",
                "implicit/s", "explicit/s", "explicit dt");
    std::printf("|%s|%s|%s|%s|%s|%s|\n", std::string(36, '-').c_str(), std::string(8, '-').c_str(),
                std::string(8, '-').c_str(), std::string(14, '-').c_str(),
                std::string(14, '-').c_str(), std::string(12, '-').c_str());
    for (const int n : {473, 2000, 8000}) {
        row("cantilever " + std::to_string(n), cantilever(n), seconds);
        std::fflush(stdout);
    }
    const SpineAnatomy anatomy = buildSpine(defaultSpineSpec());
    const SpineFeParameters p = SpineFeParameters::loadDefault();
    // 28 beams/disc: the chapter's 473-node size (478 nodes); 117 and 470: ~2,000 and ~8,000 nodes;
    // 2: the default static model.
    for (const int epd : {28, 117, 470, 2}) {
        SpineFeOptions o;
        o.elementsPerDisc = epd;
        SpineFeModel m = buildSpineFeModel(anatomy, p, o);
        m.fixPelvis();
        FeForceSpec f;
        f.at.node = m.nodeOf("T1");
        f.force = Eigen::Vector3d(40, 0, 0);
        m.spec.forces.push_back(f);
        try {
            row("spine T1-pelvis, " + std::to_string(epd) + " beams/disc", m.spec, seconds);
        } catch (const FeModelError& e) {
            std::printf("| spine T1-pelvis, %d beams/disc: %d nodes, refused by compile: %.80s\n",
                        epd, static_cast<int>(m.spec.nodes.size()), e.what());
        }
        std::fflush(stdout);
    }
    return 0;
}
