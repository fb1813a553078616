// The spine beam model built from the default template: discretisation, constraint checks, the beam
// analogy, the chapter's 40 N T1 load case and segmental range of motion vs published data.
#include "engine/anatomy/csv_table.h"
#include "engine/anatomy/spine_builder.h"
#include "engine/anatomy/template_data.h"
#include "engine/cases/spine_fe_model.h"
#include "engine/cases/spine_fe_results.h"
#include "engine/fe/fe_model.h"
#include "engine/fe/fe_static_solver.h"
#include "engine/fe/so3.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <numbers>
#include <tuple>

namespace spine::engine {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

const SpineAnatomy& anatomy() {
    static const SpineAnatomy a = buildSpine(defaultSpineSpec());
    return a;
}
const SpineFeParameters& parameters() {
    static const SpineFeParameters p = SpineFeParameters::loadDefault();
    return p;
}

TEST(SpineModel, ChapterT1PelvisDiscretisationHasAtLeast473Nodes) {
    SpineFeOptions chapter;
    chapter.elementsPerDisc = 28;
    const SpineFeModel m = buildSpineFeModel(anatomy(), parameters(), chapter);
    EXPECT_GE(m.spec.nodes.size(), 473u);
    EXPECT_GE(m.spec.beams.size() + m.spec.trusses.size(), 472u);
    EXPECT_EQ(m.bodies.front().name, "T1");
    EXPECT_EQ(m.bodies.back().name, "Pelvis");
    EXPECT_EQ(m.discs.size(), 17u); // T1-T2 .. L5-S1
    EXPECT_GE(m.ligaments.size(), 17u);
    SpineFeOptions o;
    o.topLevel = "C1";
    const SpineFeModel c = buildSpineFeModel(anatomy(), parameters(), o);
    EXPECT_EQ(c.bodies.front().name, "C1");
    EXPECT_EQ(c.discs.size(), 24u); // C1-C2 .. L5-S1
}

TEST(SpineModel, UnderConstrainedModelIsRefusedNamingTheFreeMotions) {
    SpineFeModel m = buildSpineFeModel(anatomy(), parameters());
    try {
        FeModel::compile(m.spec);
        FAIL() << "an unconstrained spine compiled";
    } catch (const FeModelError& e) {
        const std::string w = e.what();
        EXPECT_NE(w.find("free motions"), std::string::npos) << w;
        EXPECT_NE(w.find("translation X"), std::string::npos) << w;
        EXPECT_NE(w.find("rotation"), std::string::npos) << w;
    }
    FeConstraintSpec c;
    c.node = m.nodeOf("Pelvis");
    c.fixed = {true, true, true, false, false, false};
    m.spec.constraints.push_back(c);
    try {
        FeModel::compile(m.spec);
        FAIL() << "a pinned spine compiled";
    } catch (const FeModelError& e) {
        const std::string w = e.what();
        EXPECT_EQ(w.find("translation"), std::string::npos) << w;
        EXPECT_NE(w.find("rotation about"), std::string::npos) << w;
    }
    m.fixPelvis();
    EXPECT_NO_THROW(FeModel::compile(m.spec));
}

// Beam analogy: a disc's bending stiffness about its lateral axis is K_f and its torsional
// stiffness is K_t (disc_stiffness.csv), when the ligaments are left out.
TEST(SpineModel, DiscBeamsReproduceTheDiscStiffnessByBeamAnalogy) {
    SpineFeOptions o;
    o.ligaments = false;
    for (const char* level : {"L3", "T6"}) {
        SpineFeModel m = buildSpineFeModel(anatomy(), parameters(), o);
        const int b = m.bodyIndex(level);
        const SpineFeDisc& d = m.discs[static_cast<std::size_t>(b)];
        const auto& k = parameters().discs.at(d.name);
        const int lower = m.bodies[static_cast<std::size_t>(d.lowerBody)].node;
        FeConstraintSpec c;
        c.node = lower;
        c.fixed.fill(true);
        m.spec.constraints.push_back(c);
        const int upper = m.nodeOf(level);
        const Eigen::Vector3d axis =
            (m.landmark(level, 'B') - m.spec.nodes[static_cast<std::size_t>(lower)].position)
                .normalized();
        (void)axis;
        const FeNodeSpec& un = m.spec.nodes[static_cast<std::size_t>(upper)];
        const Eigen::Vector3d dAxis =
            (m.landmark(level, 'B') -
             m.landmark(m.bodies[static_cast<std::size_t>(d.lowerBody)].name, 'A'))
                .normalized();
        const Eigen::Vector3d lateral = dAxis.cross(un.orientation.col(0)).normalized();
        for (int q = 0; q < 2; ++q) {
            FeModelSpec s = m.spec;
            FeMomentSpec mo;
            mo.node = upper;
            const double M = 0.05;
            mo.moment = M * (q == 0 ? lateral : dAxis);
            s.moments.push_back(mo);
            auto model = FeModel::compile(s);
            FeState st = FeState::initial(*model, 0.0);
            FeWorkspace ws(*model);
            ASSERT_TRUE(FeStaticSolver::solve(*model, st, ws, 1.0).ok());
            const Eigen::Vector3d rot =
                logSo3(st.R[static_cast<std::size_t>(upper)] *
                       model->R0[static_cast<std::size_t>(upper)].transpose());
            const double expected = M / (q == 0 ? k.flexionExtension : k.axialRotation);
            EXPECT_NEAR(rot.dot(q == 0 ? lateral : dAxis), expected, 0.02 * expected)
                << level << (q == 0 ? " bending" : " torsion");
        }
    }
}

// Chapter 4.3: 40 N on T1 from the rear to the front, pelvis fixed.
TEST(SpineModel, T1FortyNewtonPosteriorAnteriorLoadGivesSmoothPlausibleResponse) {
    SpineFeModel m = buildSpineFeModel(anatomy(), parameters());
    m.fixPelvis();
    FeForceSpec f;
    f.at.node = m.nodeOf("T1");
    f.force = Eigen::Vector3d(40.0, 0, 0);
    m.spec.forces.push_back(f);
    auto model = FeModel::compile(m.spec);
    FeState st = FeState::initial(*model, 0.0);
    FeWorkspace ws(*model);
    const FeSolveReport r = FeStaticSolver::solve(*model, st, ws, 1.0);
    ASSERT_TRUE(r.ok()) << r.message;
    SpineResults out;
    SpineFeResults::compute(m, *model, st, ws, out);
    // Equilibrium: the pelvis reaction balances the load.
    ASSERT_EQ(out.reactions.size(), 1u);
    EXPECT_NEAR(out.reactions[0].force.x(), -40.0, 1e-6 * 40);
    EXPECT_NEAR(out.reactions[0].force.y(), 0.0, 1e-6 * 40);
    // Smooth: the anterior translation grows monotonically from the pelvis to T1.
    std::cout << "level  dX(mm)  dY(mm)  rotZ(deg)\n";
    for (std::size_t i = 0; i < out.vertebrae.size(); ++i) {
        const VertebraResult& v = out.vertebrae[i];
        std::cout << v.name << "  " << 1e3 * v.translation.x() << "  " << 1e3 * v.translation.y()
                  << "  " << kDeg * v.rotation.z() << "\n";
        if (i + 1 < out.vertebrae.size()) {
            EXPECT_GE(v.translation.x(), out.vertebrae[i + 1].translation.x() - 1e-9) << v.name;
        }
    }
    const double t1 = out.vertebrae.front().translation.x();
    EXPECT_GT(t1, 0.005);
    EXPECT_LT(t1, 0.25);
    // The flexion moment in the discs grows towards the pelvis (lever arm of the T1 load).
    EXPECT_GT(std::abs(out.discs.back().flexionMoment), std::abs(out.discs.front().flexionMoment));
}

// Segmental range of motion under pure moments, per level, vs published ranges (mean +/- 2 SD of at
// least one source), resources/data/fe/range_of_motion_validation.csv.
void checkRangeOfMotion(bool axialRotation) {
    const CsvTable t =
        CsvTable::read(defaultDataDirectory() / "fe" / "range_of_motion_validation.csv");
    SpineFeOptions o;
    o.topLevel = "C1";
    const SpineFeModel base = buildSpineFeModel(anatomy(), parameters(), o);
    struct Key {
        std::string level, motion;
        double moment;
        bool operator<(const Key& k) const {
            return std::tie(level, motion) < std::tie(k.level, k.motion);
        }
    };
    std::map<Key, std::vector<std::pair<double, double>>> published;
    for (const auto& row : t.rows()) {
        published[{t.field(row, "level"), t.field(row, "motion"), t.number(row, "moment_Nm")}]
            .emplace_back(t.number(row, "value_deg"), t.number(row, "sd_deg"));
    }
    ASSERT_GE(published.size(), 14u);
    for (const auto& [key, refs] : published) {
        if ((key.motion == "axial_rotation") != axialRotation) {
            continue;
        }
        const std::string upperName = key.level.substr(0, key.level.find('-'));
        const int bu = base.bodyIndex(upperName);
        ASSERT_GE(bu, 0) << key.level;
        const SpineFeDisc& d = base.discs[static_cast<std::size_t>(bu)];
        const int lowerNode = base.bodies[static_cast<std::size_t>(d.lowerBody)].node;
        const int upperNode = base.bodies[static_cast<std::size_t>(bu)].node;
        const Eigen::Matrix3d Ru = base.spec.nodes[static_cast<std::size_t>(upperNode)].orientation;
        const Eigen::Vector3d axis = key.motion == "flexion_extension" ? Eigen::Vector3d(Ru.col(2))
                                     : key.motion == "lateral_bending" ? Eigen::Vector3d(Ru.col(0))
                                                                       : Eigen::Vector3d(Ru.col(1));
        double rom = 0;
        for (const double sign : {1.0, -1.0}) {
            FeModelSpec s = base.spec;
            FeConstraintSpec c;
            c.node = lowerNode;
            c.fixed.fill(true);
            s.constraints.push_back(c);
            FeMomentSpec mo;
            mo.node = upperNode;
            mo.moment = sign * key.moment * axis;
            s.moments.push_back(mo);
            auto model = FeModel::compile(s);
            FeState st = FeState::initial(*model, 0.0);
            FeWorkspace ws(*model);
            const FeSolveReport r = FeStaticSolver::solve(*model, st, ws, 1.0);
            ASSERT_TRUE(r.ok()) << key.level << " " << r.message;
            const auto u = static_cast<std::size_t>(upperNode);
            rom += std::abs(logSo3(st.R[u] * model->R0[u].transpose()).dot(axis));
        }
        rom *= kDeg;
        bool inside = false;
        std::string ranges;
        for (const auto& [mean, sd] : refs) {
            inside = inside || (rom >= mean - 2 * sd && rom <= mean + 2 * sd);
            ranges +=
                " [" + std::to_string(mean - 2 * sd) + ", " + std::to_string(mean + 2 * sd) + "]";
        }
        std::cout << key.level << " " << key.motion << " at " << key.moment << " N m: " << rom
                  << " deg; published" << ranges << "\n";
        EXPECT_TRUE(inside) << key.level << " " << key.motion << ": " << rom << " deg vs" << ranges;
    }
}

TEST(SpineModel, SegmentalFlexionExtensionAndLateralBendingWithinPublishedRanges) {
    checkRangeOfMotion(false);
}

// Axial rotation. This test was disabled while the cervical discs carried Moroney's (1988)
// intact-segment stiffness (1.16 N m/deg): the model reproduced it exactly (GJ = K_t h: 2.59 deg
// at +-1.5 N m at every cervical level, ligaments contributing nothing in axial rotation), below
// both published C4-C5 ranges (Panjabi 6.8 +- 1.3, Ito 11.5 +- 3.8 deg). That value is disc +
// posterior arches + ligaments, while the model's disc beams are the disc alone (the posterior
// ligaments are explicit trusses): a parameter error. The discs now carry Moroney's disc-segment
// values (posterior elements removed, 0.42 N m/deg in axial rotation), as AnyBody's AMMR does
// when the cervical ligaments are modelled; 7.1 deg at C4-C5. Remaining mismatch: the model has
// one stiffness for C2-C3..C6-C7 while Panjabi's axial rotation varies by level (3.3 .. 6.8 deg),
// so C2-C3, C5-C6 and C6-C7 lie above Panjabi's mean + 2 SD (inside Ito's ranges); facet contact,
// which stiffens axial rotation, is not modelled (docs/fe.md).
TEST(SpineModel, SegmentalAxialRotationWithinPublishedRanges) {
    checkRangeOfMotion(true);
}

} // namespace
} // namespace spine::engine
