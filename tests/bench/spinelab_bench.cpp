// spinelab-bench: steps per second of the implicit step (assembly + one Newton iteration + solve)
// and of the explicit step, for the reference cantilever (473 / 2,000 / 8,000 nodes, L 0.45 m,
// r 0.01 m, E 1e8 Pa, nu 0.4, 3 kg lumped, base fixed, 5 N tip force, implicit dt 1 ms) and for
// the spine models built from the default template (40 N on T1, pelvis fixed).
//
//   spinelab-bench [SECONDS [FILTER]]  the table (SECONDS of each kind of step per model, default
//                                      1; FILTER: only the rows whose name contains it)
//   spinelab-bench --gbench [FLAGS]    the same steps as Google Benchmark benchmarks (FLAGS:
//                                      --benchmark_filter=..., --benchmark_min_time=..., ...)
//   spinelab-bench --phases MODEL      assembly / factorisation / solve cost of one implicit step
//   spinelab-bench --profile MODEL STEPS [explicit]
//                                      STEPS steps and nothing else (valgrind --tool=callgrind)
//   spinelab-bench --grab MODEL        the cost of changing the state's load inputs (a spring
//                                      attached at a new node and offset, a force's new value and
//                                      point) against a full compile of the model
// MODEL: cantilever473 or spine28. Steps per second are given per CPU second of the benchmark
// thread (one core's capacity, robust on a shared machine) and per wall-clock second.
#include "engine/anatomy/spine_builder.h"
#include "engine/anatomy/template_data.h"
#include "engine/cases/spine_fe_model.h"
#include "engine/fe/fe_assembler.h"
#include "engine/fe/fe_configuration.h"
#include "engine/fe/fe_explicit_integrator.h"
#include "engine/fe/fe_implicit_integrator.h"
#include "engine/fe/fe_model.h"

#if defined(SPINELAB_HAVE_GBENCH)
#include <benchmark/benchmark.h>
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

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

const SpineAnatomy& anatomy() {
    static const SpineAnatomy a = buildSpine(defaultSpineSpec());
    return a;
}

// T1-pelvis with `elementsPerDisc` beams per disc, pelvis fixed, 40 N posterior-anterior on T1.
FeModelSpec spine(int elementsPerDisc) {
    SpineFeOptions o;
    o.elementsPerDisc = elementsPerDisc;
    SpineFeModel m = buildSpineFeModel(anatomy(), SpineFeParameters::loadDefault(), o);
    m.fixPelvis();
    FeForceSpec f;
    f.at.node = m.nodeOf("T1");
    f.force = Eigen::Vector3d(40, 0, 0);
    m.spec.forces.push_back(f);
    return m.spec;
}

struct Case {
    std::string name;
    std::function<FeModelSpec()> spec;
};

// The table's rows. 28 beams/disc: the chapter's 473-node size (478 nodes); 117 and 470: ~2,000
// and ~8,000 nodes; 2: the default static model.
std::vector<Case> cases() {
    std::vector<Case> c;
    for (const int n : {473, 2000, 8000}) {
        c.push_back({"cantilever " + std::to_string(n), [n] { return cantilever(n); }});
    }
    for (const int epd : {28, 117, 470, 2}) {
        c.push_back({"spine T1-pelvis, " + std::to_string(epd) + " beams/disc",
                     [epd] { return spine(epd); }});
    }
    return c;
}

// One model with an implicit (HHT-alpha/Newmark, one Newton iteration per step) and an explicit
// integrator, each on its own state.
struct Stepper {
    std::shared_ptr<const FeModel> model;
    std::unique_ptr<FeWorkspace> ws;
    FeState implicitState, explicitState;
    std::unique_ptr<FeImplicitIntegrator> implicitStep;
    std::unique_ptr<FeExplicitIntegrator> explicitStep;
    double explicitDt = 0;

    explicit Stepper(const FeModelSpec& spec) : model(FeModel::compile(spec)) {
        ws = std::make_unique<FeWorkspace>(*model);
        implicitState = FeState::initial(*model, 1.0);
        FeImplicitOptions o;
        o.dt = 1e-3;
        o.maxIterations = 1;
        o.acceptUnconverged = true;
        implicitStep = std::make_unique<FeImplicitIntegrator>(*model, o);
        implicitStep->initialize(implicitState, *ws);
        explicitState = FeState::initial(*model, 1.0);
        explicitDt = 0.5 * FeExplicitIntegrator::stableTimeStep(*model, explicitState, *ws);
        explicitStep = std::make_unique<FeExplicitIntegrator>(*model, explicitDt);
        explicitStep->initialize(explicitState, *ws);
        implicitStep->initialize(implicitState, *ws); // the workspace is shared: redo
        implicitStart = implicitState;
        explicitStart = explicitState;
    }
    // Every kRestart steps the run starts again from the initial state (initialize() included in
    // the timing: ~0.2 % of the steps' cost). With one Newton iteration per step and no damping
    // the 473-node cantilever (0.19 m static tip deflection under 5 N) gains energy and blows up
    // after ~4,000 implicit steps (sum |u| 19 m at 4,000 steps, 4e9 m at 5,000): without the
    // restart a one-second run measured steps of a diverged state (huge rotations: sin/cos with
    // argument reduction instead of the series).
    static constexpr int kRestart = 1000;
    int implicitSteps = 0, explicitSteps = 0;
    FeState implicitStart, explicitStart;

    void implicit() {
        if (++implicitSteps == kRestart) {
            implicitSteps = 0;
            implicitState.assign(implicitStart);
            implicitStep->initialize(implicitState, *ws);
        }
        implicitStep->step(implicitState, *ws);
    }
    void explicit_() {
        if (++explicitSteps == kRestart) {
            explicitSteps = 0;
            explicitState.assign(explicitStart);
            explicitStep->initialize(explicitState, *ws);
        }
        explicitStep->step(explicitState, *ws);
    }
};

double threadSeconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Rate {
    double perCpuSecond = 0;
    double perWallSecond = 0;
};

template <class F>
Rate stepsPerSecond(F&& step, double seconds) {
    using Clock = std::chrono::steady_clock;
    for (int k = 0; k < 10; ++k) { // warm-up
        step();
    }
    long n = 0;
    const auto t0 = Clock::now();
    const double c0 = threadSeconds();
    double elapsed = 0;
    while (elapsed < seconds) {
        for (int k = 0; k < 10; ++k) {
            step();
        }
        n += 10;
        elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
    }
    const double cpu = threadSeconds() - c0;
    return {static_cast<double>(n) / cpu, static_cast<double>(n) / elapsed};
}

void row(const Case& c, double seconds) {
    try {
        Stepper s(c.spec());
        // The implicit integrator reuses its last evaluation: run each kind in its own block.
        const Rate imp = stepsPerSecond([&] { s.implicit(); }, seconds);
        s.explicitStep->initialize(s.explicitState, *s.ws);
        const Rate exp = stepsPerSecond([&] { s.explicit_(); }, seconds);
        std::printf("| %-34s | %6d | %6d | %10.0f | %10.0f | %10.0f | %10.0f | %10.3g |\n",
                    c.name.c_str(), s.model->nodeCount(), s.model->freeDofCount(), imp.perCpuSecond,
                    exp.perCpuSecond, imp.perWallSecond, exp.perWallSecond, s.explicitDt);
    } catch (const FeModelError& e) {
        std::printf("| %s: refused by compile: %.80s\n", c.name.c_str(), e.what());
    }
    std::fflush(stdout);
}

int table(double seconds, const std::string& filter) {
    std::printf("| %-34s | %6s | %6s | %10s | %10s | %10s | %10s | %10s |\n", "model", "nodes",
                "DOFs", "implicit/s", "explicit/s", "impl. wall", "expl. wall", "explicit dt");
    std::printf(
        "|%s|%s|%s|%s|%s|%s|%s|%s|\n", std::string(36, '-').c_str(), std::string(8, '-').c_str(),
        std::string(8, '-').c_str(), std::string(12, '-').c_str(), std::string(12, '-').c_str(),
        std::string(12, '-').c_str(), std::string(12, '-').c_str(), std::string(12, '-').c_str());
    for (const Case& c : cases()) {
        if (c.name.find(filter) != std::string::npos) {
            row(c, seconds);
        }
    }
    std::printf("(steps per CPU second of the benchmark thread; 'wall': per wall-clock second)\n");
    return 0;
}

// --phases / --profile models: spine (28 beams per disc), spineN (N beams per disc),
// cantileverN (N nodes). False if the name is none of these.
bool named(const std::string& which, FeModelSpec& out) {
    auto count = [&](const std::string& prefix, int& n) {
        if (which.rfind(prefix, 0) != 0 || which.size() == prefix.size() ||
            which.find_first_not_of("0123456789", prefix.size()) != std::string::npos ||
            which.size() > prefix.size() + 5) {
            return false;
        }
        n = std::stoi(which.substr(prefix.size()));
        return n >= 2;
    };
    int n = 0;
    if (which == "spine") {
        out = spine(28);
    } else if (count("spine", n)) {
        out = spine(n);
    } else if (count("cantilever", n)) {
        out = cantilever(n);
    } else {
        return false;
    }
    return true;
}

// STEPS steps of one model and nothing else, for valgrind --tool=callgrind.
int profile(const std::string& which, const FeModelSpec& spec, int steps, bool explicitStep) {
    Stepper s(spec);
    double sum = 0;
    if (explicitStep) {
        s.explicitStep->initialize(s.explicitState, *s.ws);
        for (int i = 0; i < steps; ++i) {
            s.explicit_();
        }
        for (const Eigen::Vector3d& u : s.explicitState.u) {
            sum += u.norm();
        }
    } else {
        for (int i = 0; i < steps; ++i) {
            s.implicit();
        }
        for (const Eigen::Vector3d& u : s.implicitState.u) {
            sum += u.norm();
        }
    }
    std::printf("%s: %d %s steps, sum |u| %.12g m\n", which.c_str(), steps,
                explicitStep ? "explicit" : "implicit", sum);
    return 0;
}

// The cost of the parts of one implicit step (assembly with tangent, block factorisation,
// solve), each repeated on the same data.
int phases(const std::string& which, const FeModelSpec& spec) {
    auto model = FeModel::compile(spec);
    FeWorkspace ws(*model);
    FeState s = FeState::initial(*model, 1.0);
    FeAssembler::Options opt;
    opt.massFactor = 4e6; // dt = 1 ms
    FeAssembler::Options forcesOnly = opt;
    forcesOnly.tangent = false;
    const double tr =
        stepsPerSecond([&] { FeAssembler::assemble(*model, s, ws, forcesOnly); }, 0.5).perCpuSecond;
    const double ta =
        stepsPerSecond([&] { FeAssembler::assemble(*model, s, ws, opt); }, 0.5).perCpuSecond;
    const double tf = stepsPerSecond(
                          [&] {
                              FeAssembler::assemble(*model, s, ws, opt);
                              ws.blockSolver.factorize(model->blocks);
                          },
                          0.5)
                          .perCpuSecond;
    ws.residual6n = ws.fext - ws.fint;
    FeConfiguration::maskFixed(*model, ws.residual6n);
    const double ts = stepsPerSecond(
                          [&] {
                              ws.delta6n = ws.residual6n;
                              ws.blockSolver.solveInPlace(model->blocks, ws.delta6n);
                          },
                          0.5)
                          .perCpuSecond;
    std::string groups;
    for (const FeBlockStructure::LaneGroup& g : model->blocks.laneGroups) {
        groups += (groups.empty() ? "" : ", ") + std::to_string(g.lanes) + " runs of " +
                  std::to_string(g.steps) + (g.assembled ? " (assembled in lanes)" : "");
    }
    std::printf("%s: assembly %.1f us (forces only %.1f us), factorisation %.1f us, solve %.1f us "
                "(CPU time); %d nodes in the system, %d blocks; lane groups: %s (%d pivots)\n",
                which.c_str(), 1e6 / ta, 1e6 / tr, 1e6 / tf - 1e6 / ta, 1e6 / ts,
                model->blocks.positions, model->blocks.blockCount,
                groups.empty() ? "none" : groups.c_str(), model->blocks.lanePositions);
    return 0;
}

// The cost of the load inputs (FeLoadInputs) against a full compile: the model with one spring
// slot (off, at its first node) is stepped implicitly with inputs unchanged, with the spring on,
// dragged (target moved every step), grabbed at a new node and offset every step (every node in
// turn, disc nodes included), and with the force's value and point changed every step.
int grab(const std::string& which, FeModelSpec spec) {
    FeSpringSpec slot;
    slot.at.node = 0;
    spec.springs.push_back(slot);
    using Clock = std::chrono::steady_clock;
    double compileCpu = INFINITY, workspaceCpu = INFINITY, compileWall = INFINITY;
    for (int k = 0; k < 5; ++k) {
        const auto w0 = Clock::now();
        const double c0 = threadSeconds();
        auto model = FeModel::compile(spec);
        const double c1 = threadSeconds();
        FeWorkspace ws(*model);
        FeState st = FeState::initial(*model, 1.0);
        const double c2 = threadSeconds();
        compileCpu = std::min(compileCpu, c1 - c0);
        workspaceCpu = std::min(workspaceCpu, c2 - c1);
        compileWall =
            std::min(compileWall, std::chrono::duration<double>(Clock::now() - w0).count());
    }
    Stepper s(spec);
    const FeModel& model = *s.model;
    FeState& st = s.implicitState;
    const int nodes = model.nodeCount();
    const double k = 1e3; // N/m
    int next = 0;
    // A new grab: the next node (cycling through all), an offset that changes with it, the target
    // 1 mm away from the grabbed point.
    auto grabNext = [&] {
        next = (next + 7) % nodes;
        const auto n = static_cast<std::size_t>(next);
        const Eigen::Vector3d p =
            st.x[n] + Eigen::Vector3d(0.002 * (next % 5), 0.001, -0.002 * (next % 3));
        st.springAt[0] = st.attachment(next, p);
        st.springTarget[0] = p + Eigen::Vector3d(0.001, 0, 0);
        st.springStiffness[0] = k;
    };
    // The input write alone.
    volatile double sink = 0; // keeps the input writes
    const double write = stepsPerSecond(
                             [&] {
                                 grabNext();
                                 sink = sink + st.springAt[0].offset.x();
                             },
                             0.2)
                             .perCpuSecond;
    // Each kind of step in five rounds of 0.2 s, interleaved; the best round (a noisy machine).
    auto best = [](double& rate, double r) { rate = std::max(rate, r); };
    double steady = 0, on = 0, drag = 0, grabbed = 0, forced = 0;
    const std::size_t fo = 0;
    const bool hasForce = !model.forces.empty();
    const Eigen::Vector3d f0 = hasForce ? st.force[fo] : Eigen::Vector3d::Zero();
    int i = 0;
    for (int round = 0; round < 5; ++round) {
        s.implicitStep->initialize(st, *s.ws);
        st.springStiffness[0] = 0;
        best(steady, stepsPerSecond([&] { s.implicit(); }, 0.2).perCpuSecond);
        st.springStiffness[0] = k;
        s.implicitStart.springStiffness[0] = k;
        best(on, stepsPerSecond([&] { s.implicit(); }, 0.2).perCpuSecond);
        best(drag, stepsPerSecond(
                       [&] {
                           st.springTarget[0].y() += 1e-7;
                           s.implicit();
                       },
                       0.2)
                       .perCpuSecond);
        best(grabbed, stepsPerSecond(
                          [&] {
                              grabNext();
                              s.implicit();
                          },
                          0.2)
                          .perCpuSecond);
        s.implicitStart.springStiffness[0] = 0;
        st.springStiffness[0] = 0;
        if (hasForce) {
            best(forced, stepsPerSecond(
                             [&] {
                                 ++i;
                                 st.force[fo] = f0 * (1.0 + 1e-3 * (i % 10));
                                 st.forceAt[fo].offset = Eigen::Vector3d(0.001 * (i % 4), 0, 0);
                                 s.implicit();
                             },
                             0.2)
                             .perCpuSecond);
            st.force[fo] = f0;
            st.forceAt[fo].offset.setZero();
        }
    }
    const double us = 1e6;
    std::printf("%s (%d nodes): full compile %.2f ms CPU (FeModel::compile %.2f ms + workspace "
                "and state %.2f ms; %.2f ms wall)\n",
                which.c_str(), nodes, 1e3 * (compileCpu + workspaceCpu), 1e3 * compileCpu,
                1e3 * workspaceCpu, 1e3 * compileWall);
    std::printf(
        "  input write of a grab (springAt from a world point, target, stiffness): %.3f us\n",
        us / write);
    std::printf("  implicit step, inputs unchanged, spring off:               %7.1f us\n",
                us / steady);
    std::printf("  implicit step, spring on, unchanged:                       %7.1f us\n", us / on);
    std::printf("  implicit step, spring dragged (target moved every step):   %7.1f us\n",
                us / drag);
    std::printf("  implicit step, grabbed at a new node and offset every step: %6.1f us "
                "(the grab: %+.1f us on the step with the spring on)\n",
                us / grabbed, us / grabbed - us / on);
    if (hasForce) {
        std::printf("  implicit step, force value and point changed every step:  %7.1f us "
                    "(%+.1f us on the unchanged step)\n",
                    us / forced, us / forced - us / steady);
    }
    std::printf("(CPU time of the benchmark thread; best of 5 compiles and of 5 interleaved rounds "
                "of 0.2 s per kind of step)\n");
    return 0;
}

#if defined(SPINELAB_HAVE_GBENCH)
int gbench(int argc, char** argv) {
    // Steppers are built once per model and shared by the two benchmarks of the model.
    static std::vector<std::unique_ptr<Stepper>> steppers;
    for (const Case& c : cases()) {
        const std::size_t i = steppers.size();
        steppers.push_back(nullptr);
        auto get = [c, i]() -> Stepper& {
            if (!steppers[i]) {
                steppers[i] = std::make_unique<Stepper>(c.spec());
            }
            return *steppers[i];
        };
        benchmark::RegisterBenchmark(("implicit/" + c.name).c_str(), [get](benchmark::State& st) {
            Stepper& s = get();
            for (auto _ : st) {
                s.implicit();
            }
            st.counters["nodes"] = s.model->nodeCount();
        });
        benchmark::RegisterBenchmark(("explicit/" + c.name).c_str(), [get](benchmark::State& st) {
            Stepper& s = get();
            s.explicitStep->initialize(s.explicitState, *s.ws);
            for (auto _ : st) {
                s.explicit_();
            }
            st.counters["nodes"] = s.model->nodeCount();
        });
    }
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
#endif

} // namespace

constexpr const char* kUsage =
    "usage: spinelab-bench [SECONDS [FILTER]]   the table: implicit and explicit steps per second\n"
    "                                           of each model (SECONDS per row and kind, default "
    "1;\n"
    "                                           FILTER: only the rows whose name contains it)\n"
    "       spinelab-bench --phases MODEL       assembly, factorisation and solve of one implicit\n"
    "                                           step (MODEL: spine = spine28, spineN: N beams per\n"
    "                                           disc, cantileverN: N nodes)\n"
    "       spinelab-bench --profile MODEL STEPS [explicit]   STEPS steps, for valgrind/perf\n"
    "       spinelab-bench --grab MODEL         the cost of a grab (a spring attached at a new\n"
    "                                           node and offset) and of a changed force against\n"
    "                                           a full compile of the model\n"
    "       spinelab-bench --gbench [Google Benchmark options]\n";

int main(int argc, char** argv) {
    const std::string first = argc > 1 ? argv[1] : "";
    if (first == "--help" || first == "-h") {
        std::fputs(kUsage, stdout);
        return 0;
    }
    if (first == "--profile" || first == "--phases" || first == "--grab") {
        const std::string model = argc > 2 ? argv[2] : "";
        FeModelSpec spec;
        if (!named(model, spec)) {
            std::fprintf(stderr,
                         "spinelab-bench: %s needs a model: spine, spineN (N beams per disc) or "
                         "cantileverN (N nodes)\n%s",
                         first.c_str(), kUsage);
            return 2;
        }
        if (first == "--phases") {
            return phases(model, spec);
        }
        if (first == "--grab") {
            return grab(model, spec);
        }
        char* end = nullptr;
        const long steps = argc > 3 ? std::strtol(argv[3], &end, 10) : 0;
        if (argc <= 3 || *end != '\0' || steps < 1 || steps > 100000000) {
            std::fprintf(stderr, "spinelab-bench: --profile needs a number of steps\n%s", kUsage);
            return 2;
        }
        return profile(model, spec, static_cast<int>(steps),
                       argc >= 5 && std::string(argv[4]) == "explicit");
    }
    if (first == "--gbench") {
#if defined(SPINELAB_HAVE_GBENCH)
        argv[1] = argv[0];
        return gbench(argc - 1, argv + 1);
#else
        std::fprintf(stderr, "spinelab-bench was built without Google Benchmark\n");
        return 2;
#endif
    }
    double seconds = 1.0;
    if (argc > 1) {
        char* end = nullptr;
        seconds = std::strtod(argv[1], &end);
        if (end == argv[1] || *end != '\0' || !(seconds > 0) || seconds > 3600) {
            std::fprintf(stderr, "spinelab-bench: '%s' is not a number of seconds per row\n%s",
                         argv[1], kUsage);
            return 2;
        }
    }
    return table(seconds, argc > 2 ? argv[2] : "");
}
