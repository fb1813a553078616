// The radiograph study saved with a project, and the patient spec a biplanar fit gives.
#include "synthetic_radiograph.h"

#include "engine/anatomy/measures.h"
#include "engine/anatomy/spine_builder.h"
#include "engine/anatomy/template_data.h"
#include "engine/io/biplanar_fit.h"
#include "engine/io/radiograph_study.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

using namespace spine::engine;
using namespace spine::test;

namespace {

constexpr double kDeg = std::numbers::pi / 180;

bool sameBits(double a, double b) {
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

void expectSame(const StudyImage& a, const StudyImage& b) {
    EXPECT_EQ(a.path, b.path);
    EXPECT_EQ(a.orientation, b.orientation);
    EXPECT_EQ(a.width, b.width);
    EXPECT_EQ(a.height, b.height);
    EXPECT_TRUE(sameBits(a.pixelSpacingX, b.pixelSpacingX));
    EXPECT_TRUE(sameBits(a.pixelSpacingY, b.pixelSpacingY));
    EXPECT_EQ(a.spacingSource, b.spacingSource);
    ASSERT_EQ(a.marker.has_value(), b.marker.has_value());
    if (a.marker) {
        EXPECT_EQ(a.marker->p0, b.marker->p0);
        EXPECT_EQ(a.marker->p1, b.marker->p1);
        EXPECT_TRUE(sameBits(a.marker->length, b.marker->length));
    }
    ASSERT_EQ(a.marks.size(), b.marks.size());
    for (std::size_t i = 0; i < a.marks.size(); ++i) {
        EXPECT_EQ(a.marks[i].level, b.marks[i].level);
        ASSERT_EQ(a.marks[i].upper.has_value(), b.marks[i].upper.has_value());
        ASSERT_EQ(a.marks[i].lower.has_value(), b.marks[i].lower.has_value());
        if (a.marks[i].upper) {
            EXPECT_EQ(a.marks[i].upper->p0, b.marks[i].upper->p0);
            EXPECT_EQ(a.marks[i].upper->p1, b.marks[i].upper->p1);
        }
        if (a.marks[i].lower) {
            EXPECT_EQ(a.marks[i].lower->p0, b.marks[i].lower->p0);
            EXPECT_EQ(a.marks[i].lower->p1, b.marks[i].lower->p1);
        }
    }
}

} // namespace

TEST(RadiographStudy, JsonRoundTripIsExact) {
    std::mt19937 rng(77);
    std::uniform_real_distribution<double> px(0, 2000);
    RadiographStudy s;
    s.topRowHeight = 0.7123456789;
    s.coronal.path = "/data/patient 1/ap é.dcm";
    s.coronal.orientation = ImageOrientation::CoronalPa;
    s.coronal.width = 750;
    s.coronal.height = 1900;
    s.coronal.pixelSpacingX = s.coronal.pixelSpacingY = 0.4e-3 / 3;
    s.coronal.spacingSource = SpacingSource::DicomPixelSpacing;
    s.sagittal.path = "lat.png";
    s.sagittal.orientation = ImageOrientation::LateralFacingLeft;
    s.sagittal.width = 760;
    s.sagittal.height = 1910;
    s.sagittal.pixelSpacingX = 0.1e-3 * std::numbers::pi;
    s.sagittal.pixelSpacingY = 0.1e-3 * std::numbers::e;
    s.sagittal.spacingSource = SpacingSource::Marker;
    s.sagittal.marker = CalibrationMarker{{px(rng), px(rng)}, {px(rng), px(rng)}, 0.1 / 3};
    for (const char* level : {"T1", "T5", "L5", "Sacrum"}) {
        VertebraMarks m{level, EndplateLine{{px(rng), px(rng)}, {px(rng), px(rng)}}, {}};
        if (std::string(level) != "Sacrum")
            m.lower = EndplateLine{{px(rng), px(rng)}, {px(rng), px(rng)}};
        s.coronal.marks.push_back(m);
        s.sagittal.marks.push_back(m);
    }
    const RadiographStudy back = radiographStudyFromJson(radiographStudyToJson(s), "mem");
    EXPECT_TRUE(sameBits(back.topRowHeight, s.topRowHeight));
    expectSame(back.coronal, s.coronal);
    expectSame(back.sagittal, s.sagittal);
    EXPECT_EQ(back.coronal.plane(), ViewPlane::Coronal);
    EXPECT_EQ(back.sagittal.plane(), ViewPlane::Sagittal);
}

TEST(RadiographStudy, BadFilesNameTheField) {
    auto message = [](const std::string& text) {
        try {
            radiographStudyFromJson(text, "study.json");
        } catch (const StudyFileError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_NE(message("{oops").find("not valid JSON"), std::string::npos);
    EXPECT_NE(message(R"({"format":"spinelab-spine"})").find("format"), std::string::npos);
    EXPECT_NE(message(R"({"format":"spinelab-radiographs","version":9})").find("newer"),
              std::string::npos);
    const std::string badLevel =
        message(R"({"format":"spinelab-radiographs","coronal":{"marks":[{"level":"T13"}]}})");
    EXPECT_NE(badLevel.find("coronal.marks[0].level"), std::string::npos) << badLevel;
    const std::string badOrientation =
        message(R"({"format":"spinelab-radiographs","sagittal":{"orientation":"coronal_ap"}})");
    EXPECT_NE(badOrientation.find("sagittal.orientation"), std::string::npos) << badOrientation;
    const std::string badPoint = message(
        R"({"format":"spinelab-radiographs","coronal":{"marks":[{"level":"T1","upper_px":[[1,2],[3]]}]}})");
    EXPECT_NE(badPoint.find("coronal.marks[0].upper_px[1]"), std::string::npos) << badPoint;
}

TEST(RadiographStudy, ViewsFollowTheImageOrientation) {
    StudyImage ap;
    ap.width = 800;
    ap.height = 2000;
    ap.pixelSpacingX = ap.pixelSpacingY = 0.5e-3;
    const RadiographView v = studyView(ap, 0.8);
    // The patient's right (+Z) appears on the left of an AP image; rows go down from 0.8 m.
    EXPECT_LT(v.project({0, 0.5, 0.05}).x(), 400);
    EXPECT_NEAR(v.project({0, 0.5, 0}).y(), 0.3 / 0.5e-3, 1e-9);
    ap.orientation = ImageOrientation::CoronalPa;
    EXPECT_GT(studyView(ap, 0.8).project({0, 0.5, 0.05}).x(), 400);
    StudyImage lat = ap;
    lat.orientation = ImageOrientation::LateralFacingRight;
    EXPECT_GT(studyView(lat, 0.8).project({0.05, 0.5, 0}).x(), 400);
    lat.orientation = ImageOrientation::LateralFacingLeft;
    EXPECT_LT(studyView(lat, 0.8).project({0.05, 0.5, 0}).x(), 400);
}

TEST(RadiographStudy, FittedSpecReproducesTheKnownSpinesCurves) {
    // A known scoliotic spine, its exact marks in two study views, the fit, the spec, the spine
    // built from the spec: its curves are those of the known spine.
    const SpineAnatomy templ = buildSpine(defaultSpineSpec());
    const SpineAnatomy truth = makeScoliotic(templ);
    StudyImage ap, lat;
    ap.width = lat.width = 750;
    ap.height = lat.height = 2000;
    ap.pixelSpacingX = ap.pixelSpacingY = lat.pixelSpacingX = lat.pixelSpacingY = 0.4e-3;
    lat.orientation = ImageOrientation::LateralFacingRight;
    const RadiographView apView = studyView(ap, 0.8), latView = studyView(lat, 0.8);
    const BiplanarFitResult fit =
        fitBiplanar(templ, trueMarks(truth, markedLevels(), apView), apView,
                    trueMarks(truth, markedLevels(), latView), latView);
    ASSERT_EQ(fit.levels.size(), markedLevels().size());
    const SpineAnatomy fitted = applyBiplanarFit(templ, fit);
    const FittedSpec fs = specFromFittedSpine(defaultSpineSpec(), fitted, markedLevels());
    ASSERT_FALSE(fs.spec.coronalCurves.empty());
    const SpineAnatomy rebuilt = buildSpine(fs.spec);
    for (const CoronalCurve& c : fs.spec.coronalCurves) {
        // The truth: the known spine's own Cobb angle between the same end vertebrae.
        const double known = std::abs(
            coronalCobb(truth, c.upperEnd, EndplateSide::Upper, c.lowerEnd, EndplateSide::Lower));
        const double built = std::abs(
            coronalCobb(rebuilt, c.upperEnd, EndplateSide::Upper, c.lowerEnd, EndplateSide::Lower));
        std::printf("[figures] curve %s-%s-%s: known %.2f deg, spec %.2f deg, rebuilt %.2f deg\n",
                    c.upperEnd.c_str(), c.apex.c_str(), c.lowerEnd.c_str(), known / kDeg,
                    c.cobb / kDeg, built / kDeg);
        EXPECT_NEAR(c.cobb, known, 2 * kDeg) << c.upperEnd << "-" << c.lowerEnd;
        EXPECT_NEAR(built, c.cobb, 0.5 * kDeg);
    }
    // The largest curve is the thoracic, convex to the right as the known spine's.
    const auto largest = std::max_element(
        fs.spec.coronalCurves.begin(), fs.spec.coronalCurves.end(),
        [](const CoronalCurve& a, const CoronalCurve& b) { return a.cobb < b.cobb; });
    EXPECT_EQ(largest->convexity, CurveSide::Right);
    EXPECT_EQ(regionOfLevel(largest->apex), Region::Thoracic);
    // Kyphosis is taken from the fit; lordosis needs the sacrum and is kept, with a note.
    EXPECT_NEAR(fs.spec.sagittal.thoracicKyphosis, measureSagittal(truth).thoracicKyphosis,
                2 * kDeg);
    EXPECT_EQ(fs.spec.sagittal.lumbarLordosis, defaultSpineSpec().sagittal.lumbarLordosis);
    bool noted = false;
    for (const auto& n : fs.notes)
        noted |= n.find("lumbar lordosis kept") != std::string::npos;
    EXPECT_TRUE(noted);
}
