// Small reference models for the FE tests and the static solve they share.
#pragma once

#include "engine/fe/fe_model.h"
#include "engine/fe/fe_model_spec.h"
#include "engine/fe/fe_state.h"
#include "engine/fe/fe_static_solver.h"
#include "engine/fe/fe_workspace.h"

#include <cmath>
#include <memory>
#include <numbers>
#include <string>

namespace spine::engine::test {

struct CantileverParams {
    int elements = 20;
    double length = 0.45; ///< m
    double radius = 0.01; ///< m
    double E = 1e8;       ///< Pa
    double nu = 0.4;
    double totalMass = 0; ///< kg, lumped through the density
};

inline double circleArea(double r) {
    return std::numbers::pi * r * r;
}
inline double circleI(double r) {
    return std::numbers::pi * std::pow(r, 4) / 4.0;
}

/// A straight cantilever along +X from the origin, base node 0 fixed in 6 DOF; tip = last node.
inline FeModelSpec cantilever(const CantileverParams& p) {
    FeModelSpec s;
    for (int i = 0; i <= p.elements; ++i) {
        FeNodeSpec n;
        n.name = std::string("n").append(std::to_string(i));
        n.position = Eigen::Vector3d(p.length * i / p.elements, 0, 0);
        s.addNode(n);
    }
    const double A = circleArea(p.radius);
    const double I = circleI(p.radius);
    for (int i = 0; i < p.elements; ++i) {
        FeBeamSpec b;
        b.a.node = i;
        b.b.node = i + 1;
        b.E = p.E;
        b.G = p.E / (2 * (1 + p.nu));
        b.A = A;
        b.Iy = I;
        b.Iz = I;
        b.J = 2 * I;
        b.density = p.totalMass / (A * p.length);
        b.axis2 = Eigen::Vector3d::UnitY();
        s.beams.push_back(b);
    }
    FeConstraintSpec c;
    c.node = 0;
    c.fixed.fill(true);
    s.constraints.push_back(c);
    return s;
}

/// A model solved statically to load scale 1 from the reference configuration.
struct Solved {
    std::shared_ptr<const FeModel> model;
    FeState state;
    FeSolveReport report;
};

/// Static Newton solve in `increments` equal load steps (tolerance: the solver's, by default).
inline Solved solveStatic(const FeModelSpec& spec, int increments,
                          double tolerance = FeStaticOptions().tolerance) {
    auto model = FeModel::compile(spec);
    FeState st = FeState::initial(*model, 0.0);
    FeWorkspace ws(*model);
    FeStaticOptions opt;
    opt.increments = increments;
    opt.tolerance = tolerance;
    FeSolveReport r = FeStaticSolver::solve(*model, st, ws, 1.0, opt);
    return {model, st, r};
}

} // namespace spine::engine::test
