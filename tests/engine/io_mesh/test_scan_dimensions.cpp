// Dimensions from a scan's landmarks: the inverse of the template's landmark construction.
#include "engine/anatomy/spine_builder.h"
#include "engine/anatomy/template_data.h"
#include "engine/io/scan_dimensions.h"

#include <gtest/gtest.h>

using namespace spine::engine;

namespace {

ExtractedLandmarks allFound(const Landmarks& l) {
    ExtractedLandmarks e;
    e.landmarks = l;
    e.found = {true, true, true, true, true};
    return e;
}

} // namespace

TEST(ScanDimensions, TheTemplatesOwnLandmarksGiveItsDimensionsBack) {
    const SpineSpec spec = defaultSpineSpec();
    const SpineAnatomy spine = buildSpine(spec);
    for (const char* name : {"C1", "C4", "T6", "L3"}) {
        const LevelSpec& level = spec.level(name);
        const ScanDimensions sd =
            dimensionsFromScannedLandmarks(level, allFound(spine.vertebra(name).landmarksLocal));
        for (const auto& c : sd.changes)
            EXPECT_NEAR(c.after, c.before, 1e-12) << name << " " << c.key;
    }
}

TEST(ScanDimensions, ABiggerScanRebuildsToItsOwnLandmarks) {
    // The scan's landmarks: the template's L3 landmarks, 12 % bigger, the spinous tip 4 mm lower.
    SpineSpec spec = defaultSpineSpec();
    const SpineAnatomy spine = buildSpine(spec);
    Landmarks scan =
        spine.vertebra("L3").landmarksLocal.transformed(Eigen::Isometry3d(Eigen::Scaling(1.12)));
    scan.E.y() -= 0.004;
    const ScanDimensions sd = dimensionsFromScannedLandmarks(spec.level("L3"), allFound(scan));
    EXPECT_EQ(sd.changes.size(), 6u);
    spec.levels[static_cast<std::size_t>(spec.indexOf("L3"))].dims = sd.dims;
    // Independent truth: the builder's forward construction puts the landmarks where the scan has
    // them (A, B along the axis; C, D span and sweep; E exactly).
    const Landmarks rebuilt = buildSpine(spec).vertebra("L3").landmarksLocal;
    EXPECT_NEAR(rebuilt.A.y() - rebuilt.B.y(), scan.A.y() - scan.B.y(), 1e-12);
    EXPECT_NEAR(rebuilt.D.z() - rebuilt.C.z(), scan.D.z() - scan.C.z(), 1e-12);
    EXPECT_NEAR(rebuilt.C.x(), 0.5 * (scan.C.x() + scan.D.x()), 1e-9);
    EXPECT_LT((rebuilt.E - scan.E).norm(), 1e-9);
}

TEST(ScanDimensions, LandmarksNotFoundChangeNothing) {
    const SpineSpec spec = defaultSpineSpec();
    ExtractedLandmarks none;
    none.landmarks.A = {0, 1, 0};
    const ScanDimensions sd = dimensionsFromScannedLandmarks(spec.level("T8"), none);
    EXPECT_TRUE(sd.changes.empty());
}
