// exportSpineSurfaces: the patient's surfaces written in the world frame in mm, the scan where the
// project has one; refusals write nothing.
#include "engine/anatomy/spine_builder.h"
#include "engine/geometry/mesh_io.h"
#include "engine/geometry/spine_meshes.h"
#include "engine/io/mesh_import.h"
#include "engine/io/mesh_import_level.h"
#include "engine/io/scanned_surface.h"
#include "engine/project/surface_export.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <fstream>
#include <numbers>

namespace spine::engine {
namespace {

namespace fs = std::filesystem;

fs::path freshDir(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("spinelab_surface_export_" + name);
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

/// A project whose L3 is drawn with a scan (the template surface 5 % larger, in a scanner frame,
/// written in mm), registered as the workstation does.
struct ScannedProject {
    Project project;
    SpineAnatomy spine;
    TriMesh l3Local; ///< the registered scan in L3's frame
    fs::path scanFile;
};

ScannedProject scannedProject(const fs::path& dir) {
    ScannedProject s;
    s.project = defaultProject();
    s.spine = buildSpine(s.project.spine);
    const Vertebra& l3 = s.spine.vertebra("L3");
    Eigen::Isometry3d X_SV = Eigen::Isometry3d::Identity();
    X_SV.rotate(Eigen::AngleAxisd(0.15, Eigen::Vector3d(0.2, 1, 0.1).normalized()));
    X_SV.translation() = Eigen::Vector3d(0.005, 0.003, -0.004);
    TriMesh scan = levelMesh(l3, MeshResolution::coarse());
    for (auto& p : scan.vertices)
        p = X_SV * (1.05 * p);
    scan.normals.clear();
    s.scanFile = dir / "l3_scan.stl";
    writeStl(scan, s.scanFile, 1000.0);
    const ScannedVertebra reg = importScannedVertebra(l3, s.scanFile);
    EXPECT_TRUE(reg.ok) << reg.message;
    s.l3Local = reg.meshLocal;
    const auto ref = scannedSurfaceRef("L3", s.scanFile, reg, "2026-12-14T02:00:00Z");
    EXPECT_TRUE(ref.has_value());
    s.project.scannedSurfaces.push_back(*ref);
    return s;
}

nlohmann::json readJson(const fs::path& f) {
    std::ifstream in(f);
    return nlohmann::json::parse(in);
}

/// The largest distance between the corners of corresponding triangles (assimp joins identical
/// vertices on reading, so vertex indices differ but the triangles keep their order).
double maxCornerError(const TriMesh& read, const TriMesh& expected) {
    double worst = 0;
    for (std::size_t t = 0; t < read.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k)
            worst = std::max(worst, (read.vertices[read.triangles[t][k]] -
                                     expected.vertices[expected.triangles[t][k]])
                                        .norm());
    return worst;
}

TriMesh readBack(const fs::path& file) {
    MeshImportOptions o;
    o.units = MeshUnits::Millimetres;
    o.repair = false;
    MeshImportResult r = importSurfaceMesh(file, o);
    EXPECT_TRUE(r.ok()) << file << ": " << r.message;
    return r.ok() ? *r.mesh : TriMesh{};
}

TEST(SurfaceExport, WritesEveryLevelAndDiscInTheWorldFrameWithTheScanForL3) {
    const fs::path dir = freshDir("writes");
    const ScannedProject s = scannedProject(dir);
    SurfaceExportOptions options;
    options.resolution = MeshResolution::coarse();
    const SurfaceExportResult r = exportSpineSurfaces(s.project, dir, dir / "out", options);
    ASSERT_TRUE(r.ok) << r.message;
    EXPECT_TRUE(r.warnings.empty());
    std::size_t discs = 0;
    for (const Disc& d : s.spine.discs)
        discs += discMesh(s.spine, d, options.resolution).empty() ? 0 : 1;
    EXPECT_EQ(r.files.size(), s.spine.vertebrae.size() + discs);

    // L3: the registered scan, placed by L3's pose, in mm.
    const Vertebra& l3 = s.spine.vertebra("L3");
    const TriMesh l3Read = readBack(dir / "out" / "L3.stl");
    ASSERT_EQ(l3Read.triangles.size(), s.l3Local.triangles.size());
    const TriMesh l3World = s.l3Local.transformed(l3.X_WV);
    EXPECT_LT(maxCornerError(l3Read, l3World), 1e-6) << "m (float STL)";
    // ... and it is the patient's vertebra: its centroid near L3's body centre in W, 5 % larger.
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const auto& p : l3Read.vertices)
        c += p;
    c /= static_cast<double>(l3Read.vertices.size());
    const TriMesh templateL3 = levelMesh(l3, MeshResolution::coarse()).transformed(l3.X_WV);
    Eigen::Vector3d ct = Eigen::Vector3d::Zero();
    for (const auto& p : templateL3.vertices)
        ct += p;
    ct /= static_cast<double>(templateL3.vertices.size());
    EXPECT_LT((c - ct).norm(), 0.003);

    // L2: the template mesh placed by L2's pose.
    const Vertebra& l2 = s.spine.vertebra("L2");
    const TriMesh l2Read = readBack(dir / "out" / "L2.stl");
    const TriMesh l2World = levelMesh(l2, MeshResolution::coarse()).transformed(l2.X_WV);
    ASSERT_EQ(l2Read.triangles.size(), l2World.triangles.size());
    EXPECT_LT(maxCornerError(l2Read, l2World), 1e-6);
    EXPECT_TRUE(fs::exists(dir / "out" / "L3-L4.stl"));

    const nlohmann::json m = readJson(r.manifest);
    EXPECT_EQ(m["units"], "mm");
    bool sawL3 = false;
    for (const auto& f : m["files"]) {
        if (f["name"] == "L3") {
            sawL3 = true;
            EXPECT_EQ(f["source"], "scan");
            EXPECT_EQ(f["scan_file"], s.scanFile.generic_string());
        } else if (f["name"] == "L2") {
            EXPECT_EQ(f["source"], "template");
        }
    }
    EXPECT_TRUE(sawL3);
}

TEST(SurfaceExport, ObjFormatWithoutDiscs) {
    const fs::path dir = freshDir("obj");
    Project p = defaultProject();
    SurfaceExportOptions options;
    options.format = SurfaceExportOptions::Format::Obj;
    options.discs = false;
    options.resolution = MeshResolution::coarse();
    const SurfaceExportResult r = exportSpineSurfaces(p, dir, dir / "out", options);
    ASSERT_TRUE(r.ok) << r.message;
    EXPECT_EQ(r.files.size(), buildSpine(p.spine).vertebrae.size());
    EXPECT_TRUE(fs::exists(dir / "out" / "T7.obj"));
    EXPECT_FALSE(fs::exists(dir / "out" / "T7-T8.obj"));
}

TEST(SurfaceExport, ExistingFilesAndMissingScansWriteNothing) {
    const fs::path dir = freshDir("refusals");
    const ScannedProject s = scannedProject(dir);
    SurfaceExportOptions options;
    options.resolution = MeshResolution::coarse();
    options.discs = false;

    // An existing file: refused, naming it; the file keeps its content.
    fs::create_directories(dir / "out");
    {
        std::ofstream f(dir / "out" / "T5.stl");
        f << "mine";
    }
    SurfaceExportResult r = exportSpineSurfaces(s.project, dir, dir / "out", options);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.message.find("T5.stl"), std::string::npos) << r.message;
    EXPECT_FALSE(fs::exists(dir / "out" / "L3.stl"));
    {
        std::ifstream f(dir / "out" / "T5.stl");
        std::string text;
        f >> text;
        EXPECT_EQ(text, "mine");
    }
    options.overwrite = true;
    EXPECT_TRUE(exportSpineSurfaces(s.project, dir, dir / "out", options).ok);

    // The scan moved away: refused naming L3 and the file, nothing written ...
    fs::rename(s.scanFile, dir / "elsewhere.stl");
    r = exportSpineSurfaces(s.project, dir, dir / "out2", options);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.message.find("L3"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("l3_scan.stl"), std::string::npos) << r.message;
    EXPECT_FALSE(fs::exists(dir / "out2"));
    // ... unless the template may stand in, which is said.
    options.templateIfScanMissing = true;
    r = exportSpineSurfaces(s.project, dir, dir / "out2", options);
    ASSERT_TRUE(r.ok) << r.message;
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_NE(r.warnings[0].find("L3"), std::string::npos);
    for (const ExportedSurface& f : r.files) {
        if (f.name == "L3") {
            EXPECT_EQ(f.source, "template");
        }
    }
    EXPECT_EQ(readJson(r.manifest)["warnings"].size(), 1u);
}

} // namespace
} // namespace spine::engine
