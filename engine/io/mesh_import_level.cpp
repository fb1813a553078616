#include "engine/io/mesh_import_level.h"

#include "engine/document/units.h"
#include "engine/geometry/mesh_check.h"
#include "engine/io/mesh_repair.h"
#include "engine/io/scanned_surface.h"

#include <cstdio>

namespace spine::engine {
namespace {

std::string mm(double m) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f mm", m * kMmPerM);
    return buf;
}

Eigen::Vector3d centroid(const TriMesh& m) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const auto& p : m.vertices)
        c += p;
    return m.vertices.empty() ? c : Eigen::Vector3d(c / static_cast<double>(m.vertices.size()));
}

} // namespace

ScannedVertebra scannedVertebraFromMesh(const Vertebra& level, const TriMesh& scan,
                                        const TriMesh& templateLocal,
                                        const ScannedVertebraOptions& options) {
    ScannedVertebra out;
    out.vertebra = level;
    if (scan.empty() || templateLocal.empty()) {
        out.message =
            level.name + ": " + (scan.empty() ? "the scan" : "the template") + " surface is empty";
        return out;
    }
    out.registration = registerSurface(scan, templateLocal, options.registration);
    const SurfaceRegistrationResult& reg = out.registration;
    if (!reg.ok) {
        out.message = level.name + ": " + reg.message;
        return out;
    }
    if (reg.icp.pointRms > options.maxRms || reg.icp.inlierFraction < options.minInlierFraction) {
        out.message = level.name + ": the scan does not fit the template vertebra (RMS " +
                      mm(reg.icp.pointRms) + ", " +
                      std::to_string(static_cast<int>(100 * reg.icp.inlierFraction + 0.5)) +
                      " % of the points matched; accepted up to " + mm(options.maxRms) +
                      "): is it the right level, and complete?";
        return out;
    }
    const Similarity3d& T = reg.transform;
    out.scaleToTemplate = T.scale;
    if (options.registration.estimateScale && options.keepScannedSize) {
        out.X_VS = T.rigidAbout(centroid(scan));
        out.fileToLevel.rotation = out.X_VS.linear();
        out.fileToLevel.translation = out.X_VS.translation();
    } else {
        out.X_VS = Eigen::Isometry3d::Identity();
        out.X_VS.linear() = T.rotation;
        out.X_VS.translation() = T.translation;
        out.fileToLevel.rotation = T.rotation;
        out.fileToLevel.translation = T.translation;
    }
    if (options.registration.estimateScale && !options.keepScannedSize)
        out.fileToLevel.scale = T.scale;
    out.meshLocal = placeScan(scan, out.fileToLevel);

    out.extracted = extractLandmarks(out.meshLocal, level, options.landmarks);
    out.vertebra.landmarksLocal = out.extracted.landmarks;
    out.vertebra.upperLocal = out.extracted.upper;
    out.vertebra.lowerLocal = out.extracted.lower;
    for (int i = 0; i < 5; ++i)
        out.landmarkShift[static_cast<std::size_t>(i)] =
            (out.extracted.landmarks[i] - level.landmarksLocal[i]).norm();
    out.ok = true;
    out.message = level.name + ": " + reg.message + "; landmarks: " + out.extracted.message;
    return out;
}

ScannedVertebra importScannedVertebra(const Vertebra& level, const std::filesystem::path& path,
                                      const ScannedVertebraOptions& options) {
    MeshImportResult imported = importSurfaceMesh(path, options.import);
    if (!imported.ok()) {
        ScannedVertebra out;
        out.vertebra = level;
        out.importReport = imported.report;
        out.message = imported.message;
        return out;
    }
    const TriMesh templateLocal = levelMesh(level, options.templateResolution);
    ScannedVertebra out = scannedVertebraFromMesh(level, *imported.mesh, templateLocal, options);
    out.importReport = imported.report;
    if (out.ok)
        out.message = imported.report.summary() + "\n" + out.message;
    return out;
}

} // namespace spine::engine
