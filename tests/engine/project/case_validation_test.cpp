// validateCase against hand-made cases: each problem is found with its vertebra, DOF and field,
// the shipped cases are clean, and the under-constraint check agrees with the solver (a case the
// check calls under-constrained is refused by FeModel::compile, and the other way round).
#include "engine/anatomy/template_data.h"
#include "engine/cases/case_validation.h"
#include "engine/cases/spine_case.h"
#include "engine/fe/fe_model.h"
#include "engine/project/project.h"

#include <gtest/gtest.h>

#include <random>
#include <string>

namespace spine::engine {
namespace {

using Severity = CaseProblem::Severity;

SpineCase baseCase() {
    SpineCase c;
    c.spine = defaultSpineSpec();
    c.origin = "hand.json";
    c.model.elementsPerDisc = 2; // fast; the checks do not depend on it
    return c;
}

CaseConstraint fix(const std::string& level, std::initializer_list<int> dofs,
                   std::array<double, 6> values = {}) {
    CaseConstraint k;
    k.level = level;
    for (int d : dofs) {
        k.fixed[static_cast<std::size_t>(d)] = true;
    }
    k.value = values;
    return k;
}

CaseConstraint pelvisFixed() {
    return fix("Pelvis", {0, 1, 2, 3, 4, 5});
}

CaseLoad force(const std::string& level, const Eigen::Vector3d& f, char point = 0) {
    CaseLoad l;
    l.kind = CaseLoad::Kind::Force;
    l.level = level;
    l.vector = f;
    l.point = point;
    return l;
}

std::vector<CaseProblem> validate(SpineCase c) {
    renumberCaseFields(c);
    return validateCase(c);
}

std::string dump(const std::vector<CaseProblem>& p) {
    return formatProblems(p);
}

bool underConstrained(const std::vector<CaseProblem>& p) {
    for (const CaseProblem& q : p) {
        if (q.severity == Severity::Error && q.message.find("under-constrained") == 0) {
            return true;
        }
    }
    return false;
}

/// Does the solver's model refuse the constraints?
bool solverRefuses(SpineCase c) {
    renumberCaseFields(c);
    try {
        FeModel::compile(buildCaseModel(c).spec);
        return false;
    } catch (const FeModelError&) {
        return true;
    }
}

TEST(CaseValidation, ShippedCasesAreClean) {
    const std::vector<SpineCase> cases = defaultLoadCases();
    ASSERT_EQ(cases.size(), 3u);
    for (const SpineCase& c : cases) {
        const std::vector<CaseProblem> p = validateCase(c);
        EXPECT_TRUE(p.empty()) << c.name << ":\n" << dump(p);
    }
}

TEST(CaseValidation, UnknownLevelsAreNamed) {
    SpineCase c = baseCase();
    c.model.topLevel = "T5";
    c.constraints = {pelvisFixed(), fix("L9", {0})};
    c.loads = {force("T1", {10, 0, 0})}; // above the model's top level
    CaseLoad f;
    f.kind = CaseLoad::Kind::FollowerLoad;
    f.from = "T6";
    f.to = "Coccyx";
    f.magnitude = 100;
    c.loads.push_back(f);
    const std::vector<CaseProblem> p = validate(c);
    ASSERT_EQ(p.size(), 3u) << dump(p);
    EXPECT_EQ(p[0].level, "L9");
    EXPECT_EQ(p[0].field, "boundary_conditions[1].level");
    EXPECT_EQ(p[1].level, "T1");
    EXPECT_EQ(p[1].field, "loads[0].level");
    EXPECT_NE(p[1].message.find("from T5"), std::string::npos) << p[1].message;
    EXPECT_EQ(p[2].field, "loads[1].to");
    EXPECT_EQ(p[2].level, "Coccyx");
    // The model builder refuses the same case.
    EXPECT_THROW(buildCaseModel(c), CaseFileError);
}

TEST(CaseValidation, ContradictoryValuesOfOneDofAreErrorsAndRepeatsWarnings) {
    SpineCase c = baseCase();
    c.constraints = {pelvisFixed(), fix("L3", {0}, {1e-3, 0, 0, 0, 0, 0}),
                     fix("L3", {0, 2}, {2e-3, 0, 0, 0, 0, 0}), fix("Pelvis", {1})};
    c.loads = {force("T1", {10, 0, 0})};
    const std::vector<CaseProblem> p = validate(c);
    ASSERT_EQ(p.size(), 2u) << dump(p);
    EXPECT_EQ(p[0].severity, Severity::Error);
    EXPECT_EQ(p[0].level, "L3");
    EXPECT_EQ(p[0].dof, 0);
    EXPECT_EQ(p[0].field, "boundary_conditions[2].fixed");
    EXPECT_NE(p[0].message.find("contradictory"), std::string::npos);
    EXPECT_NE(p[0].message.find("boundary_conditions[1]"), std::string::npos) << p[0].message;
    EXPECT_EQ(p[1].severity, Severity::Warning);
    EXPECT_EQ(p[1].level, "Pelvis");
    EXPECT_EQ(p[1].dof, 1);
}

TEST(CaseValidation, PrescribedRotationNeedsAllThreeRotationsAsTheSolverDoes) {
    SpineCase c = baseCase();
    c.constraints = {pelvisFixed(), fix("T1", {3, 5}, {0, 0, 0, 0, 0, 0.05})};
    const std::vector<CaseProblem> p = validate(c);
    ASSERT_EQ(p.size(), 1u) << dump(p);
    EXPECT_EQ(p[0].level, "T1");
    EXPECT_EQ(p[0].dof, 4); // ry is the one missing
    EXPECT_EQ(p[0].field, "boundary_conditions[1].values");
    EXPECT_TRUE(solverRefuses(c));
    c.constraints[1] = fix("T1", {3, 4, 5}, {0, 0, 0, 0, 0, 0.05});
    EXPECT_TRUE(validate(c).empty()) << dump(validate(c));
    EXPECT_FALSE(solverRefuses(c));
}

TEST(CaseValidation, LoadOnAFullyFixedVertebraIsAWarning) {
    SpineCase c = baseCase();
    c.constraints = {pelvisFixed(), fix("L2", {0, 1, 2, 3, 4, 5})};
    c.loads = {force("L2", {0, -100, 0}), force("T1", {5, 0, 0})};
    const std::vector<CaseProblem> p = validate(c);
    ASSERT_EQ(p.size(), 1u) << dump(p);
    EXPECT_EQ(p[0].severity, Severity::Warning);
    EXPECT_EQ(p[0].level, "L2");
    EXPECT_EQ(p[0].field, "loads[0]");
    // And indeed L2 does not move: the force goes into its support.
    SpineCase only = c;
    only.loads = {force("L2", {0, -100, 0})};
    only.loadSteps = 1;
    renumberCaseFields(only);
    const CaseOutcome o = solveSpineCase(only);
    ASSERT_TRUE(o.report.ok()) << o.report.message;
    for (const VertebraResult& v : o.frames.back().results.vertebrae) {
        EXPECT_LT(v.translation.norm(), 1e-12) << v.name;
    }
}

TEST(CaseValidation, FollowerLoadMustRunCranialToCaudal) {
    SpineCase c = baseCase();
    c.constraints = {pelvisFixed()};
    CaseLoad f;
    f.kind = CaseLoad::Kind::FollowerLoad;
    f.from = "L5";
    f.to = "T1";
    f.magnitude = 300;
    c.loads = {f};
    const std::vector<CaseProblem> p = validate(c);
    ASSERT_EQ(p.size(), 1u) << dump(p);
    EXPECT_EQ(p[0].field, "loads[0].to");
    EXPECT_THROW(buildCaseModel(c), CaseFileError);
}

TEST(CaseValidation, ForceAtAnUnknownLandmark) {
    SpineCase c = baseCase();
    c.constraints = {pelvisFixed()};
    c.loads = {force("T3", {1, 0, 0}, 'F'), force("T3", {1, 0, 0}, 'E')};
    const std::vector<CaseProblem> p = validate(c);
    ASSERT_EQ(p.size(), 1u) << dump(p);
    EXPECT_EQ(p[0].field, "loads[0].point");
    EXPECT_EQ(p[0].level, "T3");
    renumberCaseFields(c);
    EXPECT_THROW(buildCaseModel(c), CaseFileError);
}

TEST(CaseValidation, NothingToSolveIsAWarning) {
    SpineCase c = baseCase();
    c.constraints = {pelvisFixed()};
    c.loads = {force("T1", {0, 0, 0})};
    const std::vector<CaseProblem> p = validate(c);
    ASSERT_EQ(p.size(), 1u) << dump(p);
    EXPECT_EQ(p[0].severity, Severity::Warning);
    EXPECT_NE(p[0].message.find("nothing to solve"), std::string::npos);
    // A prescribed displacement is a load.
    c.constraints.push_back(fix("T1", {0}, {0.001, 0, 0, 0, 0, 0}));
    EXPECT_TRUE(validate(c).empty()) << dump(validate(c));
}

TEST(CaseValidation, NoConstraintsLeaveAllSixRigidMotionsFree) {
    SpineCase c = baseCase();
    c.loads = {force("T1", {10, 0, 0})};
    const std::vector<CaseProblem> p = validate(c);
    ASSERT_EQ(p.size(), 6u) << dump(p);
    for (int k = 0; k < 6; ++k) {
        EXPECT_EQ(p[static_cast<std::size_t>(k)].dof, k) << dump(p);
        EXPECT_EQ(p[static_cast<std::size_t>(k)].field, "boundary_conditions");
    }
    EXPECT_NE(p[0].message.find("translate freely along X (anterior"), std::string::npos)
        << p[0].message;
    EXPECT_NE(p[4].message.find("vertical axis"), std::string::npos) << p[4].message;
    EXPECT_TRUE(solverRefuses(c));
    EXPECT_THROW(solveSpineCase(c), CaseFileError);
}

TEST(CaseValidation, HeldAtOnePointTheSpineRotatesAboutAxesThroughThatVertebra) {
    SpineCase c = baseCase();
    c.constraints = {fix("L3", {0, 1, 2})};
    c.loads = {force("T1", {10, 0, 0})};
    const std::vector<CaseProblem> p = validate(c);
    ASSERT_EQ(p.size(), 3u) << dump(p);
    for (int k = 0; k < 3; ++k) {
        const CaseProblem& q = p[static_cast<std::size_t>(k)];
        EXPECT_EQ(q.dof, 3 + k);
        EXPECT_EQ(q.level, "L3");
        EXPECT_NE(q.message.find("rotate freely"), std::string::npos) << q.message;
        EXPECT_NE(q.message.find("through L3"), std::string::npos) << q.message;
    }
    EXPECT_NE(p[1].message.find("the vertical axis (Y"), std::string::npos) << p[1].message;
    EXPECT_TRUE(solverRefuses(c));
    // Fixing the rotations of any other vertebra removes them.
    c.constraints.push_back(fix("T8", {3, 4, 5}));
    EXPECT_TRUE(validate(c).empty()) << dump(validate(c));
    EXPECT_FALSE(solverRefuses(c));
}

TEST(CaseValidation, PelvisPinnedAndT1HeldHorizontallyLeaveTheRotationAboutTheirLine) {
    SpineCase c = baseCase();
    c.constraints = {fix("Pelvis", {0, 1, 2}), fix("T1", {0, 2})};
    c.loads = {force("T12", {10, 0, 0})};
    const std::vector<CaseProblem> p = validate(c);
    ASSERT_EQ(p.size(), 1u) << dump(p);
    // The free motion is the rotation about the line through the pelvis and T1 centres.
    const SpineFeModel m = buildCaseModel(c);
    const Eigen::Vector3d a = m.landmark("Pelvis", 0);
    const Eigen::Vector3d b = m.landmark("T1", 0);
    const Eigen::Vector3d axis = (b - a).normalized();
    int largest = 0;
    axis.cwiseAbs().maxCoeff(&largest);
    EXPECT_EQ(p[0].dof, 3 + largest) << p[0].message;
    EXPECT_TRUE(p[0].level == "Pelvis" || p[0].level == "T1" ||
                p[0].message.find("through") != std::string::npos)
        << p[0].message;
    EXPECT_TRUE(solverRefuses(c));
}

// Random constraint sets: the check calls a set under-constrained exactly when the solver's
// model compilation refuses it.
TEST(CaseValidation, UnderConstraintCheckAgreesWithTheSolver) {
    const char* levels[] = {"T1", "T4", "T9", "T12", "L2", "L5", "Sacrum", "Pelvis"};
    std::mt19937 rng(4);
    int refused = 0;
    int accepted = 0;
    for (int n = 0; n < 40; ++n) {
        SpineCase c = baseCase();
        const int nc = 1 + static_cast<int>(rng() % 3);
        for (int i = 0; i < nc; ++i) {
            CaseConstraint k;
            k.level = levels[rng() % 8];
            for (std::size_t q = 0; q < 6; ++q) {
                k.fixed[q] = rng() % 3 == 0;
            }
            c.constraints.push_back(k);
        }
        c.loads = {force("T1", {10, 0, 0})};
        const bool under = underConstrained(validate(c));
        const bool refuses = solverRefuses(c);
        EXPECT_EQ(under, refuses) << dump(validate(c));
        (refuses ? refused : accepted) += 1;
    }
    // Both outcomes were exercised.
    EXPECT_GT(refused, 0);
    EXPECT_GT(accepted, 0);
}

} // namespace
} // namespace spine::engine
