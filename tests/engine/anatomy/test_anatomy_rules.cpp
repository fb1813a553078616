// The anatomy's rules (engine/anatomy/anatomy_rules.h): subject sizes with their bounds included,
// the normal range of every dimension (template scaled to the subject, +/-30 %, angles at least
// +/-5 deg), impossible values, and the spine file reader applying the same subject rule.
#include "engine/anatomy/anatomy_rules.h"
#include "engine/anatomy/spec_json.h"
#include "engine/anatomy/spine_builder.h"
#include "engine/anatomy/subject_scaling.h"
#include "engine/anatomy/template_data.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace spine::engine {
namespace {

TEST(AnatomyRules, SubjectBoundsAreIncludedEverywhere) {
    EXPECT_FALSE(subjectHeightProblem(kMinSubjectHeight));
    EXPECT_FALSE(subjectHeightProblem(kMaxSubjectHeight));
    EXPECT_TRUE(subjectHeightProblem(std::nextafter(kMaxSubjectHeight, 3.0)));
    EXPECT_TRUE(subjectHeightProblem(std::nan("")));
    EXPECT_FALSE(subjectMassProblem(kMinSubjectMass));
    EXPECT_FALSE(subjectMassProblem(kMaxSubjectMass));
    EXPECT_TRUE(subjectMassProblem(9.99));
    ASSERT_TRUE(subjectMassProblem(301.0));
    EXPECT_NE(subjectMassProblem(301.0)->find("between 10 and 300 kg"), std::string::npos);

    // What the rule accepts, the reader and the scaling accept; what it refuses, they refuse.
    const SpineSpec base = defaultSpineSpec();
    for (double h : {kMinSubjectHeight, kMaxSubjectHeight}) {
        const std::string text = "{\"format\": \"spinelab-spine\", \"version\": 1, \"subject\": "
                                 "{\"height_m\": " +
                                 std::to_string(h) + ", \"mass_kg\": 300}}";
        EXPECT_NO_THROW(specFromJson(text, base, "bound.json")) << h;
        SubjectSpec s;
        s.height = h;
        s.mass = kMaxSubjectMass;
        EXPECT_NO_THROW(scaleToSubject(base, s, loadSegmentMassFractions(defaultDataDirectory())));
    }
    const std::string over = R"({"format": "spinelab-spine", "version": 1,
                                 "subject": {"height_m": 2.6}})";
    try {
        specFromJson(over, base, "over.json");
        FAIL() << "a 2.6 m subject was accepted";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("subject.height_m"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("between 0.5 and 2.5 m"), std::string::npos);
    }
}

TEST(AnatomyRules, TheTemplateIsInsideItsNormalRanges) {
    const SpineSpec spec = defaultSpineSpec();
    const auto violations = checkDimensions(spec);
    for (const auto& v : violations)
        ADD_FAILURE() << v.message();
    EXPECT_TRUE(violations.empty());
}

TEST(AnatomyRules, NormalRangeIsThirtyPercentOfTheScaledTemplate) {
    SpineSpec spec = defaultSpineSpec();
    const std::size_t l3 = static_cast<std::size_t>(spec.indexOf("L3"));
    const DimensionParameter& pw = *findDimensionParameter("pedicle_width");
    const double t = spec.levels[l3].dims.pedicleWidth;
    const SpineSpec ref = normalReference(spec);
    const auto r = normalRange(ref, l3, pw);
    ASSERT_TRUE(r);
    EXPECT_NEAR(r->templateValue, t, 1e-15);
    EXPECT_NEAR(r->low, 0.7 * t, 1e-15);
    EXPECT_NEAR(r->high, 1.3 * t, 1e-15);
    EXPECT_FALSE(checkDimensionValue(ref, spec, l3, pw, 1.3 * t));
    const auto v = checkDimensionValue(ref, spec, l3, pw, 1.31 * t);
    ASSERT_TRUE(v);
    EXPECT_EQ(v->rule, DimensionRule::OutsideNormalRange);
    EXPECT_EQ(v->level, "L3");
    EXPECT_NE(v->message().find("L3: Pedicle width"), std::string::npos) << v->message();
    EXPECT_EQ(checkDimensionValue(ref, spec, l3, pw, -1e-3)->rule, DimensionRule::NotPositive);
    EXPECT_EQ(checkDimensionValue(ref, spec, l3, pw, std::nan(""))->rule,
              DimensionRule::NotANumber);

    // A smaller subject: the template scaled to her size is the reference (lengths with stature).
    spec.subject.height = 1.50;
    const SpineSpec small = normalReference(spec);
    const auto rs = normalRange(small, l3, pw);
    ASSERT_TRUE(rs);
    EXPECT_LT(rs->templateValue, t);
    EXPECT_NEAR(rs->high, 1.3 * rs->templateValue, 1e-15);

    // An angle near zero keeps at least +/-5 degrees.
    const DimensionParameter& angle = *findDimensionParameter("transverse_process_angle");
    const auto ra = normalRange(ref, l3, angle);
    ASSERT_TRUE(ra);
    EXPECT_GE(ra->high - ra->templateValue, kMinAngleHalfRange - 1e-15);
}

TEST(AnatomyRules, CanalWiderThanTheTransverseSpanIsImpossible) {
    SpineSpec spec = defaultSpineSpec();
    const std::size_t t8 = static_cast<std::size_t>(spec.indexOf("T8"));
    const SpineSpec ref = normalReference(spec);
    const DimensionParameter& span = *findDimensionParameter("transverse_process_span");
    // A span narrower than the canal but inside its own normal range cannot exist: set the canal
    // just under the lowest normal span first.
    const double lowSpan = normalRange(ref, t8, span)->low;
    spec.levels[t8].dims.canalWidth = lowSpan;
    const auto v = checkDimensionValue(ref, spec, t8, span, lowSpan);
    ASSERT_TRUE(v);
    EXPECT_EQ(v->rule, DimensionRule::CanalNotNarrowerThanSpan);
    EXPECT_NE(v->message().find("narrower than the transverse process span"), std::string::npos);
    // checkDimensions reports the canal rule once for the level.
    spec.levels[t8].dims.transverseProcessSpan = lowSpan;
    int canal = 0;
    for (const auto& x : checkDimensions(spec))
        canal += x.rule == DimensionRule::CanalNotNarrowerThanSpan ? 1 : 0;
    EXPECT_EQ(canal, 1);
}

TEST(AnatomyRules, CurveAndSagittalLimitsIncludeTheirBounds) {
    const double deg = std::numbers::pi / 180.0;
    // The message buildSpine refuses `spec` with ("" if it builds).
    auto refusal = [](const SpineSpec& spec) -> std::string {
        try {
            buildSpine(spec);
            return {};
        } catch (const std::exception& e) {
            return e.what();
        }
    };
    SpineSpec spec = defaultSpineSpec();
    CoronalCurve c;
    c.upperEnd = "T5";
    c.apex = "T8";
    c.lowerEnd = "T11";
    c.cobb = kMaxCurveCobbDeg * deg;
    spec.coronalCurves = {c};
    // On the bound the Cobb rule holds (such a curve may still be refused by the discs' rules).
    EXPECT_EQ(refusal(spec).find("Cobb angle must"), std::string::npos) << refusal(spec);
    spec.coronalCurves[0].cobb = std::nextafter(kMaxCurveCobbDeg * deg, 10.0);
    EXPECT_NE(refusal(spec).find("Cobb angle must be more than 0 and at most 100"),
              std::string::npos)
        << refusal(spec);
    spec.coronalCurves[0].cobb = 0;
    EXPECT_NE(refusal(spec).find("Cobb angle must"), std::string::npos);
    spec.coronalCurves[0].cobb = 30 * deg;
    spec.coronalCurves[0].apicalRotation = kMaxApicalRotationDeg * deg;
    EXPECT_EQ(refusal(spec), ""); // a 30 deg curve with the largest apical rotation builds
    spec.coronalCurves[0].apicalRotation = std::nextafter(kMaxApicalRotationDeg * deg, 10.0);
    EXPECT_NE(refusal(spec).find("apical rotation must"), std::string::npos);

    SpineSpec sagittal = defaultSpineSpec();
    sagittal.sagittal.cervicalLordosis = -kMaxCervicalLordosisDeg * deg;
    EXPECT_EQ(refusal(sagittal).find("sagittal curves must"), std::string::npos)
        << refusal(sagittal);
    sagittal.sagittal.thoracicKyphosis = std::nextafter(kMaxThoracolumbarCurveDeg * deg, 10.0);
    EXPECT_NE(refusal(sagittal).find("sagittal curves must"), std::string::npos);
    sagittal = defaultSpineSpec();
    sagittal.sagittal.pelvicIncidence = std::nextafter(kMinPelvicIncidenceDeg * deg, 0.0);
    EXPECT_NE(refusal(sagittal).find("pelvic incidence must"), std::string::npos);
}

} // namespace
} // namespace spine::engine
