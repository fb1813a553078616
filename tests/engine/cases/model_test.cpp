// Consistency of the assembled spine tangent and of its factorisation.
#include "engine/anatomy/spine_builder.h"
#include "engine/anatomy/template_data.h"
#include "engine/cases/spine_fe_model.h"
#include "engine/fe/fe_assembler.h"
#include "engine/fe/fe_configuration.h"
#include "engine/fe/fe_model.h"

#include "spine_test_models.h"
#include <Eigen/LU>

#include <gtest/gtest.h>

#include <ostream>
#include <random>
#include <string>

namespace spine::engine {
namespace {

// The chapter discretisation (28 beams per disc): the factorised tangent solves the linear system
// and the Newton linearisation error is quadratic in the step (consistent tangent).
TEST(SpineTangent, ChapterDiscretisationTangentIsConsistent) {
    SpineFeModel m = spineWithT1Force(28, false);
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

// The block LDL^T eliminates the disc chains side by side, one chain per vector lane
// (FeBlockStructure::laneGroups). Its solution of the effective tangent K + 4/dt^2 M of an
// implicit step (dt = 1 ms: well conditioned) must agree with a dense LU of the same matrix, with
// the forward substitution inside the factorisation or after it, for chains of 1, 4 and 11
// pivots, groups with idle lanes, a partially fixed disc node inside a chain, and the non-
// symmetric tangent of a follower load (block LU, same elimination order).
struct LaneCase {
    int elementsPerDisc;
    bool fixDiscNode;
    bool follower;
};

void PrintTo(const LaneCase& c, std::ostream* os) {
    *os << c.elementsPerDisc << " beams per disc" << (c.fixDiscNode ? ", a disc node fixed" : "")
        << (c.follower ? ", follower load" : "");
}

class BlockSolverLanes : public ::testing::TestWithParam<LaneCase> {};

TEST_P(BlockSolverLanes, SolvesLikeADenseLu) {
    const LaneCase c = GetParam();
    SpineFeModel m = spineWithT1Force(c.elementsPerDisc, c.follower);
    if (c.fixDiscNode) { // the middle node of the L2-L3 disc: its rotations held
        int node = -1;
        for (std::size_t n = 0; n < m.spec.nodes.size(); ++n) {
            if (m.spec.nodes[n].name ==
                "L2-L3#" + std::to_string(std::max(1, c.elementsPerDisc / 2))) {
                node = static_cast<int>(n);
            }
        }
        ASSERT_GE(node, 0);
        FeConstraintSpec fix;
        fix.node = node;
        fix.fixed = {false, false, false, true, true, true};
        m.spec.constraints.push_back(fix);
    }
    auto model = FeModel::compile(m.spec);
    ASSERT_GT(model->blocks.lanePositions, 0) << "the disc chains should go side by side";
    EXPECT_EQ(model->nonSymmetricTangent, c.follower);
    // Groups assembled in lanes (beams straight into the lane input) where the chains have inner
    // beams and the tangent is symmetric; the group with the partially fixed node is not.
    int assembled = 0;
    for (const FeBlockStructure::LaneGroup& g : model->blocks.laneGroups) {
        assembled += g.assembled ? 1 : 0;
    }
    const bool innerBeams = c.elementsPerDisc > 2 && !c.follower;
    EXPECT_EQ(assembled > 0, innerBeams);
    if (c.fixDiscNode) {
        EXPECT_LT(assembled, static_cast<int>(model->blocks.laneGroups.size()));
    }

    FeState st = FeState::initial(*model, 1.0);
    FeWorkspace ws(*model);
    FeAssembler::Options o;
    o.massFactor = 4e6;
    ASSERT_TRUE(FeAssembler::assemble(*model, st, ws, o));
    const Eigen::MatrixXd K = FeAssembler::denseTangent(*model, ws);
    Eigen::VectorXd b(model->dofCount());
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    for (Eigen::Index i = 0; i < b.size(); ++i) {
        b(i) = uni(rng);
    }
    FeConfiguration::maskFixed(*model, b);
    Eigen::VectorXd bFree(model->freeDofCount());
    for (int d = 0; d < model->dofCount(); ++d) {
        const int q = model->dofToFree[static_cast<std::size_t>(d)];
        if (q >= 0) {
            bFree(q) = b(d);
        }
    }
    const Eigen::VectorXd xFree = K.partialPivLu().solve(bFree);

    Eigen::VectorXd fused = b;
    ASSERT_TRUE(ws.blockSolver.factorizeAndSolve(model->blocks, fused));
    ASSERT_TRUE(FeAssembler::assemble(*model, st, ws, o)); // the factorisation works in place
    ASSERT_TRUE(ws.blockSolver.factorize(model->blocks));
    Eigen::VectorXd separate = b;
    ws.blockSolver.solveInPlace(model->blocks, separate);
    double err = 0, errSeparate = 0, norm = 0;
    for (int d = 0; d < model->dofCount(); ++d) {
        const int q = model->dofToFree[static_cast<std::size_t>(d)];
        if (q < 0) {
            EXPECT_EQ(fused(d), 0.0) << "fixed DOF " << d;
            continue;
        }
        err = std::max(err, std::abs(fused(d) - xFree(q)));
        errSeparate = std::max(errSeparate, std::abs(separate(d) - xFree(q)));
        norm = std::max(norm, std::abs(xFree(q)));
    }
    EXPECT_LT(err, 1e-10 * norm);
    EXPECT_LT(errSeparate, 1e-10 * norm);
}

INSTANTIATE_TEST_SUITE_P(Discretisations, BlockSolverLanes,
                         ::testing::Values(LaneCase{2, false, false}, LaneCase{5, false, false},
                                           LaneCase{12, false, false}, LaneCase{12, true, false},
                                           LaneCase{5, false, true}),
                         [](const ::testing::TestParamInfo<LaneCase>& i) {
                             return std::to_string(i.param.elementsPerDisc) + "BeamsPerDisc" +
                                    (i.param.fixDiscNode ? "DiscNodeFixed" : "") +
                                    (i.param.follower ? "FollowerLoad" : "");
                         });

} // namespace
} // namespace spine::engine
