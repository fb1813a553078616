// Grabbing the spine model at run time: a spring or a dead force that the state attaches to a
// disc node inside an assembled lane group, where nothing but the chain's beams acts at compile
// (FeBlockStructure::laneDiagTerms 0: its node block is unused and the load's terms go to the
// group's lane input), gives the tangent and the solution of the same load declared in the spec
// at that node (whose node block then carries it).
#include "engine/anatomy/spine_builder.h"
#include "engine/anatomy/template_data.h"
#include "engine/cases/spine_fe_model.h"
#include "engine/fe/fe_assembler.h"
#include "engine/fe/fe_model.h"
#include "engine/fe/fe_state.h"
#include "engine/fe/fe_static_solver.h"
#include "engine/fe/fe_workspace.h"

#include "spine_test_models.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

namespace spine::engine {
namespace {

// The nodes of the assembled lane groups' pivots whose node blocks are unused.
std::vector<int> bareLaneNodes(const FeModel& model) {
    const FeWorkspace ws(model);
    std::vector<int> nodes;
    for (int p = 0; p < model.blocks.lanePositions; ++p) {
        if (ws.blockSolver.laneInputIndex(p) >= 0 &&
            !model.blocks.laneDiagTerms[static_cast<std::size_t>(p)]) {
            nodes.push_back(model.blocks.order[static_cast<std::size_t>(p)]);
        }
    }
    return nodes;
}

struct Solution {
    FeState state;
    bool ok = false;
};

Solution solve(const FeModel& model, const FeState& inputs) {
    Solution s{FeState::initial(model, 0.0)};
    s.state.assignInputs(inputs);
    s.state.loadScale = 0.0;
    FeWorkspace ws(model);
    FeStaticOptions o;
    o.increments = 4;
    const FeSolveReport r = FeStaticSolver::solve(model, s.state, ws, 1.0, o);
    EXPECT_TRUE(r.ok()) << r.message;
    s.ok = r.ok();
    return s;
}

double maxDisplacementDifference(const FeState& a, const FeState& b, double& scale) {
    double d = 0;
    scale = 0;
    for (std::size_t n = 0; n < a.u.size(); ++n) {
        d = std::max(d, (a.u[n] - b.u[n]).norm());
        scale = std::max(scale, a.u[n].norm());
    }
    return d;
}

class SpineGrab : public ::testing::TestWithParam<int> {};

TEST_P(SpineGrab, LoadAttachedToABareDiscNodeIsTheDeclaredLoad) {
    const int elementsPerDisc = GetParam();
    const SpineFeModel base = spineWithT1Force(elementsPerDisc);
    const int t1 = base.nodeOf("T1");
    // The grab model: a spring slot and a second force slot, both idle at T1.
    FeModelSpec grabSpec = base.spec;
    FeSpringSpec idleSpring;
    idleSpring.at.node = t1;
    grabSpec.springs.push_back(idleSpring);
    FeForceSpec idleForce;
    idleForce.at.node = t1;
    grabSpec.forces.push_back(idleForce);
    auto grab = FeModel::compile(grabSpec);
    const std::vector<int> bare = bareLaneNodes(*grab);
    ASSERT_FALSE(bare.empty()) << "no assembled lane group with an unused pivot block";
    const int node = bare[bare.size() / 2];
    const Eigen::Vector3d point =
        grab->X0[static_cast<std::size_t>(node)] + Eigen::Vector3d(0.004, 0.001, 0.006);

    for (const bool spring : {true, false}) {
        const std::string what = spring ? "spring" : "dead force at an offset";
        FeState in = FeState::initial(*grab);
        FeModelSpec declaredSpec = base.spec;
        if (spring) {
            in.springAt[0] = in.attachment(node, point);
            in.springStiffness[0] = 2e4;
            in.springTarget[0] = point + Eigen::Vector3d(0.003, 0, -0.002);
            FeSpringSpec sp;
            sp.at.node = node;
            sp.at.point = point;
            sp.stiffness = in.springStiffness[0];
            sp.target = in.springTarget[0];
            declaredSpec.springs.push_back(sp);
        } else {
            in.forceAt[1] = in.attachment(node, point);
            in.force[1] = Eigen::Vector3d(-10, 20, 30);
            FeForceSpec f;
            f.at.node = node;
            f.at.point = point;
            f.force = in.force[1];
            declaredSpec.forces.push_back(f);
        }
        auto declared = FeModel::compile(declaredSpec);
        const std::vector<int> declaredBare = bareLaneNodes(*declared);
        ASSERT_EQ(std::count(declaredBare.begin(), declaredBare.end(), node), 0)
            << "the declared load's node block is used";

        const Solution a = solve(*grab, in);
        const Solution b = solve(*declared, FeState::initial(*declared));
        ASSERT_TRUE(a.ok && b.ok) << what;
        double scale = 0;
        const double d = maxDisplacementDifference(a.state, b.state, scale);
        EXPECT_LE(d, 1e-8 * scale) << what << ": " << d << " m of " << scale << " m";
        const Solution none = solve(*grab, FeState::initial(*grab));
        EXPECT_GT(maxDisplacementDifference(a.state, none.state, scale), 1e-5) << what;

        // The tangents at the grabbed solution (with the mass term of a 1 ms implicit step).
        if (elementsPerDisc <= 5) {
            FeState sb = FeState::initial(*declared, 1.0); // a's configuration, b's loads
            sb.u = a.state.u;
            sb.x = a.state.x;
            sb.R = a.state.R;
            FeWorkspace wa(*grab);
            FeWorkspace wb(*declared);
            FeAssembler::Options o;
            o.massFactor = 4e6;
            FeAssembler::assemble(*grab, a.state, wa, o);
            FeAssembler::assemble(*declared, sb, wb, o);
            const Eigen::MatrixXd Ka = FeAssembler::denseTangent(*grab, wa);
            const Eigen::MatrixXd Kb = FeAssembler::denseTangent(*declared, wb);
            EXPECT_LE((Ka - Kb).cwiseAbs().maxCoeff(), 1e-12 * Kb.cwiseAbs().maxCoeff()) << what;
            EXPECT_LE((wa.fint - wb.fint).norm(), 1e-12 * wb.fint.norm()) << what;
            EXPECT_LE((wa.fext - wb.fext).norm(), 1e-12 * wb.fext.norm()) << what;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Discretisations, SpineGrab, ::testing::Values(5, 28),
                         [](const ::testing::TestParamInfo<int>& i) {
                             return std::to_string(i.param) + "BeamsPerDisc";
                         });

} // namespace
} // namespace spine::engine
