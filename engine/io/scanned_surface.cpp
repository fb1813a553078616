#include "engine/io/scanned_surface.h"

#include "engine/io/mesh_repair.h"

#include <array>
#include <fstream>
#include <system_error>

namespace spine::engine {

bool ScannedSurfaceRef::operator==(const ScannedSurfaceRef& o) const {
    return level == o.level && file == o.file && units == o.units && repaired == o.repaired &&
           fileToLevel.rotation == o.fileToLevel.rotation &&
           fileToLevel.translation == o.fileToLevel.translation &&
           fileToLevel.scale == o.fileToLevel.scale && fileBytes == o.fileBytes &&
           contentHash == o.contentHash && imported == o.imported;
}

std::optional<MeshUnits> meshUnitsFromName(std::string_view name) {
    for (MeshUnits u :
         {MeshUnits::Metres, MeshUnits::Millimetres, MeshUnits::Centimetres, MeshUnits::Inches}) {
        if (name == unitsName(u)) {
            return u;
        }
    }
    return std::nullopt;
}

std::optional<ScannedSurfaceRef> scannedSurfaceRef(const std::string& level,
                                                   const std::filesystem::path& file,
                                                   const ScannedVertebra& scanned,
                                                   const std::string& importedUtc,
                                                   std::string* error) {
    const std::optional<FileFingerprint> print = fileFingerprint(file);
    if (!print) {
        if (error != nullptr) {
            *error = file.string() + ": the scanned file can no longer be read";
        }
        return std::nullopt;
    }
    ScannedSurfaceRef ref;
    ref.level = level;
    ref.file = file;
    ref.units = scanned.importReport.units;
    ref.repaired = true;
    ref.fileToLevel = scanned.fileToLevel;
    ref.fileBytes = print->bytes;
    ref.contentHash = print->hash;
    ref.imported = importedUtc;
    return ref;
}

TriMesh placeScan(const TriMesh& scanMetres, const Similarity3d& fileToLevel) {
    TriMesh out;
    if (fileToLevel.scale == 1.0) {
        Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
        X.linear() = fileToLevel.rotation;
        X.translation() = fileToLevel.translation;
        out = scanMetres.transformed(X);
        if (out.normals.size() != out.vertices.size()) {
            out.normals = vertexNormals(out);
        }
        return out;
    }
    out.triangles = scanMetres.triangles;
    out.vertices.reserve(scanMetres.vertices.size());
    for (const Eigen::Vector3d& p : scanMetres.vertices) {
        out.vertices.push_back(fileToLevel * p);
    }
    out.normals = vertexNormals(out);
    return out;
}

ScannedSurfaceLoad loadScannedSurface(const ScannedSurfaceRef& ref,
                                      const std::filesystem::path& baseDir) {
    ScannedSurfaceLoad out;
    const std::filesystem::path file =
        ref.file.is_absolute() || baseDir.empty() ? ref.file : baseDir / ref.file;
    const std::string what = ref.level + ": the scanned surface " + file.string();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) {
        out.problem = ScannedSurfaceProblem::FileMissing;
        out.message = what + " is not there any more (moved or deleted)";
        return out;
    }
    const std::optional<FileFingerprint> print = fileFingerprint(file);
    if (!print) {
        out.problem = ScannedSurfaceProblem::Unreadable;
        out.message = what + " cannot be read";
        return out;
    }
    if (print->bytes != ref.fileBytes || print->hash != ref.contentHash) {
        out.problem = ScannedSurfaceProblem::FileChanged;
        const std::string how = print->bytes == ref.fileBytes
                                    ? "same size, different content"
                                    : std::to_string(print->bytes) + " bytes now, " +
                                          std::to_string(ref.fileBytes) + " then";
        out.message =
            what + " has changed since it was registered (" + how + "); import it again to use it";
        return out;
    }
    MeshImportOptions options;
    options.units = ref.units;
    options.repair = ref.repaired;
    MeshImportResult imported = importSurfaceMesh(file, options);
    if (!imported.ok()) {
        out.problem = ScannedSurfaceProblem::Unreadable;
        out.message = what + ": " + imported.message;
        return out;
    }
    out.meshLocal = std::make_shared<const TriMesh>(placeScan(*imported.mesh, ref.fileToLevel));
    return out;
}

std::vector<std::shared_ptr<const TriMesh>>
levelSurfaces(const SpineAnatomy& spine,
              const std::map<std::string, std::shared_ptr<const TriMesh>>& scans,
              MeshResolution resolution) {
    std::vector<std::shared_ptr<const TriMesh>> out;
    out.reserve(spine.vertebrae.size());
    for (const Vertebra& v : spine.vertebrae) {
        const auto it = scans.find(v.name);
        if (it != scans.end() && it->second != nullptr) {
            out.push_back(it->second);
        } else {
            out.push_back(std::make_shared<const TriMesh>(levelMesh(v, resolution)));
        }
    }
    return out;
}

} // namespace spine::engine
