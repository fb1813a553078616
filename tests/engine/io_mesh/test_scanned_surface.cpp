// The reference a project keeps for a scanned level: re-reading the file gives back exactly the
// registered surface; a moved, changed or corrupt file is named and nothing is shown in its place.
#include "mesh_test_support.h"

#include "engine/geometry/mesh_io.h"
#include "engine/io/mesh_import_level.h"
#include "engine/io/scanned_surface.h"

#include <gtest/gtest.h>

#include <fstream>

namespace spine::engine {
namespace {

using test::defaultSpine;
using test::rotationDeg;

/// A scan of the level at the coarse resolution (fast to register).
TriMesh scanOf(const Vertebra& v, const Eigen::Isometry3d& X_SV, double sizeFactor) {
    return test::scanOf(v, X_SV, sizeFactor, MeshResolution::coarse());
}

Eigen::Isometry3d scannerPose() {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = rotationDeg(8, {0.3, 0.9, -0.1});
    X.translation() = Eigen::Vector3d(0.004, -0.006, 0.002);
    return X;
}

void expectSameMesh(const TriMesh& a, const TriMesh& b) {
    ASSERT_EQ(a.vertices.size(), b.vertices.size());
    ASSERT_EQ(a.triangles.size(), b.triangles.size());
    ASSERT_EQ(a.normals.size(), b.normals.size());
    for (std::size_t i = 0; i < a.vertices.size(); ++i) {
        ASSERT_EQ(a.vertices[i], b.vertices[i]) << "vertex " << i;
        ASSERT_EQ(a.normals[i], b.normals[i]) << "normal " << i;
    }
    for (std::size_t i = 0; i < a.triangles.size(); ++i)
        ASSERT_EQ(a.triangles[i], b.triangles[i]) << "triangle " << i;
}

struct Registered {
    ScannedVertebra scanned;
    ScannedSurfaceRef ref;
};

Registered registerFile(const Vertebra& level, const std::filesystem::path& file,
                        const ScannedVertebraOptions& options = {}) {
    Registered r;
    r.scanned = importScannedVertebra(level, file, options);
    EXPECT_TRUE(r.scanned.ok) << r.scanned.message;
    std::string error;
    const auto ref = scannedSurfaceRef(level.name, file, r.scanned, "2026-12-14T01:30:00Z", &error);
    EXPECT_TRUE(ref.has_value()) << error;
    if (ref)
        r.ref = *ref;
    return r;
}

TEST(ScannedSurface, FingerprintIsFnv1aOfTheBytes) {
    const auto dir = test::testDirectory();
    test::writeBytes(dir / "empty.bin", "");
    test::writeBytes(dir / "a.bin", "a");
    test::writeBytes(dir / "foobar.bin", "foobar");
    // Published FNV-1a 64 test vectors (Fowler, Noll, Vo; IETF draft-eastlake-fnv).
    EXPECT_EQ(fileFingerprint(dir / "empty.bin")->hash, 0xcbf29ce484222325ULL);
    EXPECT_EQ(fileFingerprint(dir / "a.bin")->hash, 0xaf63dc4c8601ec8cULL);
    EXPECT_EQ(fileFingerprint(dir / "foobar.bin")->hash, 0x85944171f73967e8ULL);
    EXPECT_EQ(fileFingerprint(dir / "foobar.bin")->bytes, 6u);
    EXPECT_FALSE(fileFingerprint(dir / "missing.bin").has_value());
}

TEST(ScannedSurface, UnitsNamesRoundTrip) {
    for (MeshUnits u :
         {MeshUnits::Metres, MeshUnits::Millimetres, MeshUnits::Centimetres, MeshUnits::Inches})
        EXPECT_EQ(meshUnitsFromName(unitsName(u)), u);
    EXPECT_FALSE(meshUnitsFromName("furlongs").has_value());
}

TEST(ScannedSurface, ReloadGivesTheRegisteredSurfaceExactly) {
    const Vertebra& l2 = defaultSpine().vertebra("L2");
    const auto dir = test::testDirectory();
    writeStl(scanOf(l2, scannerPose(), 1.0), dir / "l2.stl", 1000.0);
    const Registered r = registerFile(l2, dir / "l2.stl");
    EXPECT_EQ(r.ref.units, MeshUnits::Millimetres);
    EXPECT_EQ(r.ref.fileToLevel.scale, 1.0);

    const ScannedSurfaceLoad load = loadScannedSurface(r.ref, dir);
    ASSERT_TRUE(load.ok()) << load.message;
    EXPECT_EQ(load.problem, ScannedSurfaceProblem::None);
    expectSameMesh(*load.meshLocal, r.scanned.meshLocal);
    // The placement is the inverse of the scanner pose (what the registration found).
    const Eigen::Isometry3d X_SV = scannerPose();
    Eigen::Isometry3d X_VS = Eigen::Isometry3d::Identity();
    X_VS.linear() = r.ref.fileToLevel.rotation;
    X_VS.translation() = r.ref.fileToLevel.translation;
    const Eigen::Isometry3d err = X_VS * X_SV;
    EXPECT_LT(Eigen::AngleAxisd(err.linear()).angle() * 180 / M_PI, 0.5);
    EXPECT_LT(err.translation().norm(), 0.3e-3);
}

TEST(ScannedSurface, ScaledFitIsReproducedToo) {
    // Resized to the template (keepScannedSize off): the stored similarity carries the scale.
    const Vertebra& t9 = defaultSpine().vertebra("T9");
    const auto dir = test::testDirectory();
    writeStl(scanOf(t9, scannerPose(), 1.07), dir / "t9.stl", 1000.0);
    ScannedVertebraOptions options;
    options.registration.estimateScale = true;
    options.keepScannedSize = false;
    const Registered r = registerFile(t9, dir / "t9.stl", options);
    EXPECT_NEAR(r.ref.fileToLevel.scale, 1 / 1.07, 0.01);
    const ScannedSurfaceLoad load = loadScannedSurface(r.ref, dir);
    ASSERT_TRUE(load.ok()) << load.message;
    expectSameMesh(*load.meshLocal, r.scanned.meshLocal);
}

TEST(ScannedSurface, RelativePathResolvesAgainstTheProjectDirectory) {
    const Vertebra& l2 = defaultSpine().vertebra("L2");
    const auto dir = test::testDirectory();
    std::filesystem::create_directories(dir / "scans");
    writeStl(scanOf(l2, scannerPose(), 1.0), dir / "scans" / "l2.stl", 1000.0);
    Registered r = registerFile(l2, dir / "scans" / "l2.stl");
    r.ref.file = "scans/l2.stl";
    EXPECT_TRUE(loadScannedSurface(r.ref, dir).ok());
    const ScannedSurfaceLoad elsewhere = loadScannedSurface(r.ref, dir / "scans");
    EXPECT_EQ(elsewhere.problem, ScannedSurfaceProblem::FileMissing);
}

TEST(ScannedSurface, MissingChangedAndCorruptFilesAreNamed) {
    const Vertebra& l2 = defaultSpine().vertebra("L2");
    const auto dir = test::testDirectory();
    const auto file = dir / "l2.stl";
    writeStl(scanOf(l2, scannerPose(), 1.0), file, 1000.0);
    const Registered r = registerFile(l2, file);

    // Another scan written over the file: same format, different content.
    writeStl(scanOf(l2, scannerPose(), 1.02), file, 1000.0);
    ScannedSurfaceLoad load = loadScannedSurface(r.ref, dir);
    EXPECT_FALSE(load.ok());
    EXPECT_EQ(load.problem, ScannedSurfaceProblem::FileChanged);
    EXPECT_NE(load.message.find("L2"), std::string::npos) << load.message;
    EXPECT_NE(load.message.find("l2.stl"), std::string::npos) << load.message;
    EXPECT_NE(load.message.find("changed"), std::string::npos) << load.message;

    std::filesystem::remove(file);
    load = loadScannedSurface(r.ref, dir);
    EXPECT_EQ(load.problem, ScannedSurfaceProblem::FileMissing);
    EXPECT_NE(load.message.find("not there"), std::string::npos) << load.message;

    // A file that matches the stored fingerprint but does not parse (a reference edited by hand to
    // a corrupt file's fingerprint): refused by the importer, with its reason.
    test::writeBytes(file, "solid broken\n facet normal 0 0 1\n");
    ScannedSurfaceRef corrupt = r.ref;
    const auto print = fileFingerprint(file);
    ASSERT_TRUE(print.has_value());
    corrupt.fileBytes = print->bytes;
    corrupt.contentHash = print->hash;
    load = loadScannedSurface(corrupt, dir);
    EXPECT_EQ(load.problem, ScannedSurfaceProblem::Unreadable);
    EXPECT_FALSE(load.message.empty());
}

TEST(ScannedSurface, LevelSurfacesUseTheScanWhereThereIsOne) {
    const SpineAnatomy& spine = defaultSpine();
    auto scan = std::make_shared<const TriMesh>(test::icosphere(0.02, 2));
    const auto surfaces = levelSurfaces(spine, {{"L4", scan}}, MeshResolution::coarse());
    ASSERT_EQ(surfaces.size(), spine.vertebrae.size());
    for (std::size_t i = 0; i < spine.vertebrae.size(); ++i) {
        if (spine.vertebrae[i].name == "L4") {
            EXPECT_EQ(surfaces[i], scan);
        } else {
            EXPECT_EQ(surfaces[i]->vertices.size(),
                      levelMesh(spine.vertebrae[i], MeshResolution::coarse()).vertices.size());
        }
    }
}

} // namespace
} // namespace spine::engine
