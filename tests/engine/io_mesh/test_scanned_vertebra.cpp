#include "mesh_test_support.h"

#include "engine/geometry/mesh_check.h"
#include "engine/geometry/mesh_io.h"
#include "engine/io/mesh_import_level.h"

#include <gtest/gtest.h>

#include <cstdio>

namespace spine::engine {
namespace {

using test::defaultSpine;
using test::rotationDeg;
using test::scanOf;

Eigen::Isometry3d scannerPose() {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = rotationDeg(10, {0.4, 0.8, -0.2});
    X.translation() = Eigen::Vector3d(0.006, -0.008, 0.0); // 10 mm
    return X;
}

double maxDistanceToTemplate(const TriMesh& m, const TriMesh& templ, std::size_t samples) {
    double worst = 0;
    const std::size_t step = std::max<std::size_t>(1, m.vertices.size() / samples);
    for (std::size_t i = 0; i < m.vertices.size(); i += step)
        worst = std::max(worst, distanceToSurface(templ, m.vertices[i]));
    return worst;
}

TEST(ScannedVertebra, StlScanOfL3ReplacesTheTemplateInTheLevelFrame) {
    const Vertebra& l3 = defaultSpine().vertebra("L3");
    const Eigen::Isometry3d X_SV = scannerPose();
    const auto dir = test::testDirectory();
    writeStl(scanOf(l3, X_SV), dir / "l3_scan.stl", 1000.0); // a scanner writes mm
    const Landmarks before = l3.landmarksLocal;

    const ScannedVertebra s = importScannedVertebra(l3, dir / "l3_scan.stl");
    ASSERT_TRUE(s.ok) << s.message;
    std::printf("%s\n", s.message.c_str());
    EXPECT_EQ(s.importReport.units, MeshUnits::Millimetres);
    // The pose found is the inverse of the scanner pose.
    const Eigen::Isometry3d err = s.X_VS * X_SV;
    const double deg = Eigen::AngleAxisd(err.linear()).angle() * 180 / M_PI;
    std::printf("L3 scan: %d ICP iterations, RMS %.4f mm, pose error %.4f deg / %.4f mm, %.1f ms\n",
                s.registration.icp.iterations, s.registration.icp.rms * 1e3, deg,
                err.translation().norm() * 1e3, s.registration.seconds * 1e3);
    EXPECT_LT(deg, 0.5);
    EXPECT_LT(err.translation().norm(), 0.3e-3);
    // The replacement lies on the template surface, is closed and outward.
    const TriMesh templ = levelMesh(l3, MeshResolution::fine());
    EXPECT_LT(maxDistanceToTemplate(s.meshLocal, templ, 300), 0.3e-3);
    EXPECT_TRUE(checkClosedManifold(s.meshLocal).ok());
    EXPECT_GT(signedVolume(s.meshLocal), 0);
    EXPECT_EQ(s.meshLocal.normals.size(), s.meshLocal.vertices.size());
    // Its landmarks are the template's, within 2 mm; the updated copy carries them.
    EXPECT_TRUE(s.extracted.complete()) << s.extracted.message;
    for (int i = 0; i < 5; ++i) {
        EXPECT_LT(s.landmarkShift[static_cast<std::size_t>(i)], 2e-3) << "landmark "
                                                                      << "ABCDE"[i];
        EXPECT_EQ(s.vertebra.landmarksLocal[i], s.extracted.landmarks[i]);
        EXPECT_EQ(l3.landmarksLocal[i], before[i]); // the caller's level is untouched
    }
    EXPECT_EQ(s.vertebra.upperLocal.centre, s.extracted.landmarks.A);
    EXPECT_EQ(s.vertebra.X_WV.matrix(), l3.X_WV.matrix());
}

TEST(ScannedVertebra, LargerPatientVertebraKeepsItsOwnSize) {
    // A T8 scan 8 % larger than the template: the scaled fit registers it, the replacement keeps
    // the patient's size, and the landmarks spread accordingly.
    const Vertebra& t8 = defaultSpine().vertebra("T8");
    const TriMesh scan = scanOf(t8, scannerPose(), 1.08);
    ScannedVertebraOptions o;
    o.registration.estimateScale = true;
    const TriMesh templ = levelMesh(t8, MeshResolution::coarse());
    const ScannedVertebra s = scannedVertebraFromMesh(t8, scan, templ, o);
    ASSERT_TRUE(s.ok) << s.message;
    EXPECT_NEAR(s.scaleToTemplate, 1 / 1.08, 0.003);
    const double templDiag = boundingBox(templ).diagonal().norm();
    EXPECT_NEAR(boundingBox(s.meshLocal).diagonal().norm() / templDiag, 1.08, 0.01);
    const double span = (s.extracted.landmarks.D - s.extracted.landmarks.C).norm();
    const double templSpan = (t8.landmarksLocal.D - t8.landmarksLocal.C).norm();
    EXPECT_NEAR(span / templSpan, 1.08, 0.02);
    EXPECT_NEAR(signedVolume(s.meshLocal) / signedVolume(scan), 1.0, 1e-9); // rigid placement
}

TEST(ScannedVertebra, FailuresLeaveTheLevelAsItWas) {
    const Vertebra& l3 = defaultSpine().vertebra("L3");
    const auto dir = test::testDirectory();
    test::writeBytes(dir / "broken.stl", std::string(84, '\x01') + "not a mesh");
    const ScannedVertebra s = importScannedVertebra(l3, dir / "broken.stl");
    EXPECT_FALSE(s.ok);
    EXPECT_NE(s.message.find("broken.stl"), std::string::npos) << s.message;
    EXPECT_TRUE(s.meshLocal.empty());
    for (int i = 0; i < 5; ++i)
        EXPECT_EQ(s.vertebra.landmarksLocal[i], l3.landmarksLocal[i]);

    // A metres-sized sphere is no vertebra: refused by the size check, with the reason.
    test::writeOff(test::icosphere(0.6, 2), dir / "ball.off");
    const ScannedVertebra ball = importScannedVertebra(l3, dir / "ball.off");
    EXPECT_FALSE(ball.ok);
    EXPECT_EQ(ball.importReport.fileTriangles, 320);
    EXPECT_NE(ball.message.find("fits no vertebra"), std::string::npos) << ball.message;
}

TEST(ScannedVertebra, ASurfaceThatIsNotThisVertebraIsRefused) {
    // A 60 mm sphere has a vertebra's size but not its shape: the registration cannot fit it.
    const Vertebra& l3 = defaultSpine().vertebra("L3");
    const ScannedVertebra s = scannedVertebraFromMesh(l3, test::icosphere(0.03, 3),
                                                      levelMesh(l3, MeshResolution::coarse()));
    EXPECT_FALSE(s.ok);
    EXPECT_NE(s.message.find("does not fit the template"), std::string::npos) << s.message;
}

} // namespace
} // namespace spine::engine
