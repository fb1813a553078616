// The load case's rules (engine/cases/case_rules.h) and their use by validateCase and the case
// file parser: bounds included, a violation named with its field, the same message everywhere.
#include "engine/cases/case_rules.h"
#include "engine/cases/case_validation.h"
#include "engine/cases/spine_case.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

namespace spine::engine {
namespace {

SpineCase pelvisFixedCase() {
    return parseSpineCase(R"({"format": "spinelab-case", "version": 1,
                               "boundary_conditions": [{"preset": "pelvis_fixed"}],
                               "loads": [{"type": "force", "level": "T1", "force_N": [40, 0, 0]}]})",
                          "rules.json", ".");
}

bool mentions(const std::vector<CaseProblem>& problems, const std::string& field,
              const std::string& text) {
    for (const CaseProblem& p : problems)
        if (p.severity == CaseProblem::Severity::Error && p.field == field &&
            p.message.find(text) != std::string::npos)
            return true;
    return false;
}

TEST(CaseRules, BoundsAreIncluded) {
    EXPECT_FALSE(checkLoadComponent(kMaxLoadComponent));
    EXPECT_FALSE(checkLoadComponent(-kMaxLoadComponent));
    EXPECT_EQ(checkLoadComponent(std::nextafter(kMaxLoadComponent, 1e6))->rule,
              CaseRule::LoadBeyondPhysiology);
    EXPECT_EQ(checkLoadComponent(INFINITY)->rule, CaseRule::NotANumber);
    EXPECT_EQ(checkFollowerForce(0)->rule, CaseRule::FollowerNotCompressive);
    EXPECT_FALSE(checkFollowerForce(1e-3));
    EXPECT_FALSE(checkPrescribedDisplacement(kMaxPrescribedDisplacement));
    EXPECT_EQ(checkPrescribedDisplacement(0.2001)->rule, CaseRule::DisplacementBeyondSpine);
    EXPECT_FALSE(checkPrescribedRotation(90 * std::numbers::pi / 180));
    EXPECT_EQ(checkPrescribedRotation(91 * std::numbers::pi / 180)->rule,
              CaseRule::RotationBeyondModel);
    EXPECT_NE(checkPrescribedRotation(2.0)->message().find("at most 90 deg"), std::string::npos);
}

TEST(CaseRules, ValidateCaseRefusesWhatTheRulesRefuse) {
    SpineCase c = pelvisFixedCase();
    EXPECT_FALSE(hasErrors(validateCase(c))) << formatProblems(validateCase(c));
    c.loads[0].vector.x() = 2e5;
    const auto over = validateCase(c);
    EXPECT_TRUE(mentions(over, "loads[0].force_N", checkLoadComponent(2e5)->message()))
        << formatProblems(over);

    c = pelvisFixedCase();
    CaseConstraint k;
    k.field = "boundary_conditions[1]";
    k.level = "T1";
    k.fixed = {true, false, false, false, false, false};
    k.value[0] = 0.3;
    c.constraints.push_back(k);
    const auto far = validateCase(c);
    EXPECT_TRUE(
        mentions(far, "boundary_conditions[1].values", checkPrescribedDisplacement(0.3)->message()))
        << formatProblems(far);

    c = parseSpineCase(R"({"format": "spinelab-case", "version": 1,
                           "boundary_conditions": [{"preset": "pelvis_fixed"}],
                           "loads": [{"type": "force", "level": "T1", "force_N": [40, 0, 0]},
                                     {"type": "follower_load", "from": "T1", "to": "Sacrum",
                                      "force_N": 400}]})",
                       "follower.json", ".");
    c.loads.at(1).magnitude = -5;
    const auto pull = validateCase(c);
    EXPECT_TRUE(mentions(pull, "loads[1].force_N", checkFollowerForce(-5)->message()))
        << formatProblems(pull);
}

TEST(CaseRules, CaseFileParserAppliesTheFollowerRule) {
    try {
        parseSpineCase(R"({"format": "spinelab-case", "version": 1,
                           "boundary_conditions": [{"preset": "pelvis_fixed"}],
                           "loads": [{"type": "follower_load", "from": "T1", "to": "Sacrum",
                                      "force_N": 0}]})",
                       "zero.json", ".");
        FAIL() << "a follower load of 0 N was accepted";
    } catch (const CaseFileError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("zero.json: loads[0].force_N: " + checkFollowerForce(0)->message()),
                  std::string::npos)
            << what;
    }
}

} // namespace
} // namespace spine::engine
