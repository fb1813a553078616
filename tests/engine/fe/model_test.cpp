// Consistency of the assembled spine tangent and of its factorisation.
#include "engine/anatomy/spine_builder.h"
#include "engine/anatomy/template_data.h"
#include "engine/fe/fe_assembler.h"
#include "engine/fe/fe_configuration.h"
#include "engine/fe/fe_model.h"
#include "engine/fe/spine_fe_model.h"

#include <gtest/gtest.h>

namespace spine::engine {
namespace {

// The chapter discretisation (28 beams per disc): the factorised tangent solves the linear system
// and the Newton linearisation error is quadratic in the step (consistent tangent).
TEST(SpineTangent, ChapterDiscretisationTangentIsConsistent) {
    SpineFeOptions opt;
    opt.elementsPerDisc = 28;
    SpineFeModel m =
        buildSpineFeModel(buildSpine(defaultSpineSpec()), SpineFeParameters::loadDefault(), opt);
    m.fixPelvis();
    FeForceSpec f;
    f.at.node = m.nodeOf("T1");
    f.force = Eigen::Vector3d(40.0, 0, 0);
    m.spec.forces.push_back(f);
    auto model = FeModel::compile(m.spec);
    FeState st = FeState::initial(*model, 1e-3);
    FeWorkspace ws(*model);
    FeAssembler::Options o;
    FeAssembler::assemble(*model, st, ws, o);
    Eigen::VectorXd r = ws.fext - ws.fint;
    FeConfiguration::maskFixed(*model, r);
    ASSERT_TRUE(ws.blockSolver.factorize(model->blocks));
    Eigen::VectorXd delta = r;
    ws.blockSolver.solveInPlace(model->blocks, delta);
    FeAssembler::assemble(*model, st, ws, o); // the factorisation works in place
    Eigen::VectorXd Kd(r.size());
    FeAssembler::tangentTimes(*model, ws, delta, Kd);
    EXPECT_LT((Kd - r).norm(), 1e-3 * r.norm()); // condition number ~1e12
    std::vector<double> errors;
    for (double al : {1e-1, 1e-2, 1e-3}) {
        FeState t = st;
        FeConfiguration::applyIncrement6n(*model, t, delta, al);
        FeAssembler::Options nk;
        nk.tangent = false;
        FeAssembler::assemble(*model, t, ws, nk);
        Eigen::VectorXd ra = ws.fext - ws.fint;
        FeConfiguration::maskFixed(*model, ra);
        const Eigen::VectorXd pred = (1 - al) * r;
        errors.push_back((ra - pred).norm());
    }
    // Consistent tangent: the linearisation error is second order in the step.
    EXPECT_NEAR(errors[1] / errors[0], 0.01, 0.002);
    EXPECT_NEAR(errors[2] / errors[1], 0.01, 0.002);
}

} // namespace
} // namespace spine::engine
