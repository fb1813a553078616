// spinelab-cli export-surfaces: the patient's surfaces (a scanned L4 included) written headless;
// bad arguments, existing files and an unreadable scan are refused and nothing is written.
#include "cli_test_support.h"

#include "engine/anatomy/spine_builder.h"
#include "engine/anatomy/template_data.h"
#include "engine/geometry/mesh_io.h"
#include "engine/geometry/spine_meshes.h"
#include "engine/io/mesh_import.h"
#include "engine/io/mesh_import_level.h"
#include "engine/io/scanned_surface.h"
#include "engine/project/project.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <fstream>

namespace spine::tests {
namespace {

namespace fs = std::filesystem;
namespace eng = spine::engine;

class CliSurfaces : public CliTestDirectory {
protected:
    CliSurfaces() : CliTestDirectory("spinelab_cli_surfaces_") {}

    /// A project whose L4 is drawn with a scan (its template surface, turned and moved, in mm).
    fs::path scannedProject() {
        eng::Project p = eng::defaultProject();
        const eng::SpineAnatomy spine = eng::buildSpine(p.spine);
        const eng::Vertebra& l4 = spine.vertebra("L4");
        Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
        X.rotate(Eigen::AngleAxisd(0.12, Eigen::Vector3d(0.1, 1, 0.3).normalized()));
        X.translation() = Eigen::Vector3d(0.004, -0.002, 0.003);
        eng::TriMesh scan = eng::levelMesh(l4, eng::MeshResolution::coarse()).transformed(X);
        scan.normals.clear();
        m_scan = m_dir / "l4 scan.stl";
        eng::writeStl(scan, m_scan, 1000.0);
        const eng::ScannedVertebra reg = eng::importScannedVertebra(l4, m_scan);
        EXPECT_TRUE(reg.ok) << reg.message;
        m_l4World = reg.meshLocal.transformed(l4.X_WV);
        p.scannedSurfaces.push_back(*eng::scannedSurfaceRef("L4", m_scan, reg, "now"));
        const fs::path file = m_dir / "patient.spinelab";
        eng::saveProject(file, p);
        return file;
    }

    fs::path m_scan;
    eng::TriMesh m_l4World;
};

TEST_F(CliSurfaces, WritesEveryLevelWithTheScanAndAManifest) {
    const fs::path project = scannedProject();
    const fs::path out = m_dir / "surfaces";
    const CliRun r = cli(
        {"export-surfaces", project.string(), "--output", out.string(), "--coarse", "--no-discs"});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_NE(r.out.find("1 from scans"), std::string::npos) << r.out;
    const auto manifest = nlohmann::json::parse(readFile(out / "surfaces.json"));
    const std::size_t levels = eng::buildSpine(eng::defaultSpineSpec()).vertebrae.size();
    EXPECT_EQ(manifest["files"].size(), levels);
    // L4.stl is the registered scan where the spine has L4 (world frame, mm).
    eng::MeshImportOptions o;
    o.units = eng::MeshUnits::Millimetres;
    o.repair = false;
    const eng::MeshImportResult l4 = eng::importSurfaceMesh(out / "L4.stl", o);
    ASSERT_TRUE(l4.ok()) << l4.message;
    ASSERT_EQ(l4.mesh->triangles.size(), m_l4World.triangles.size());
    double worst = 0;
    for (std::size_t t = 0; t < m_l4World.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k)
            worst = std::max(worst, (l4.mesh->vertices[l4.mesh->triangles[t][k]] -
                                     m_l4World.vertices[m_l4World.triangles[t][k]])
                                        .norm());
    EXPECT_LT(worst, 1e-6);
    EXPECT_TRUE(fs::exists(out / "Pelvis.stl"));
    EXPECT_FALSE(fs::exists(out / "L4-L5.stl"));
}

TEST_F(CliSurfaces, RefusalsWriteNothing) {
    const fs::path project = scannedProject();
    // Bad arguments.
    EXPECT_EQ(cli({"export-surfaces", project.string()}).rc, 2);
    EXPECT_EQ(cli({"export-surfaces", project.string(), "-o", "x", "--format", "step"}).rc, 2);
    EXPECT_EQ(cli({"export-surfaces", project.string(), "-o", "x", "--colour"}).rc, 2);
    // A broken project file.
    const fs::path broken = m_dir / "broken.spinelab";
    {
        std::ofstream f(broken);
        f << "{\"format\": \"spinelab-project\", \"version\": 1, \"spine\": ";
    }
    CliRun r = cli({"export-surfaces", broken.string(), "-o", (m_dir / "a").string()});
    EXPECT_EQ(r.rc, 1);
    EXPECT_NE(r.err.find("broken.spinelab"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(m_dir / "a"));
    // The scan moved: refused naming L4, nothing written; --template-if-missing warns and writes.
    fs::rename(m_scan, m_dir / "moved.stl");
    r = cli({"export-surfaces", project.string(), "-o", (m_dir / "b").string(), "--coarse"});
    EXPECT_EQ(r.rc, 1);
    EXPECT_NE(r.err.find("L4"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(m_dir / "b"));
    r = cli({"export-surfaces", project.string(), "-o", (m_dir / "b").string(), "--coarse",
             "--no-discs", "--template-if-missing"});
    EXPECT_EQ(r.rc, 0) << r.err;
    EXPECT_NE(r.err.find("warning"), std::string::npos) << r.err;
    EXPECT_NE(r.out.find("0 from scans"), std::string::npos) << r.out;
    // Again into the same directory: the files exist, refused unless --force.
    r = cli({"export-surfaces", project.string(), "-o", (m_dir / "b").string(), "--coarse",
             "--no-discs", "--template-if-missing"});
    EXPECT_EQ(r.rc, 1);
    EXPECT_NE(r.err.find("exists"), std::string::npos) << r.err;
    r = cli({"export-surfaces", project.string(), "-o", (m_dir / "b").string(), "--coarse",
             "--no-discs", "--template-if-missing", "--force"});
    EXPECT_EQ(r.rc, 0) << r.err;
}

} // namespace
} // namespace spine::tests
