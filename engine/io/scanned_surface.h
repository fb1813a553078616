// A level shown with a scanned surface instead of its template mesh, as a project stores it: the
// file (never copied into the project), how it was read, where the registration placed it and a
// fingerprint of its content, so that opening the project re-reads exactly the surface that was
// registered, or says why it cannot.
#pragma once

#include "engine/anatomy/spine_anatomy.h"
#include "engine/document/file_fingerprint.h"
#include "engine/geometry/spine_meshes.h"
#include "engine/geometry/tri_mesh.h"
#include "engine/io/icp.h"
#include "engine/io/mesh_import.h"
#include "engine/io/mesh_import_level.h"

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace spine::engine {

/// The reference a project keeps for a scanned level.
struct ScannedSurfaceRef {
    std::string level;          ///< e.g. "L4"
    std::filesystem::path file; ///< as imported (absolute, or relative to the project file)
    MeshUnits units = MeshUnits::Millimetres; ///< the units it was read in (detected or given)
    bool repaired = true;                     ///< read with the safe repairs (MeshImportOptions)
    /// Scan (file, converted to metres) -> the level's frame V: p_V = scale * R * p + t.
    Similarity3d fileToLevel;
    std::uint64_t fileBytes = 0;   ///< size of the file when imported
    std::uint64_t contentHash = 0; ///< FNV-1a (64 bit) of the file's bytes when imported
    std::string imported;          ///< ISO 8601 UTC

    bool operator==(const ScannedSurfaceRef& o) const;
};

/// "millimetres" etc. back to the units (unitsName's inverse); nullopt for anything else.
std::optional<MeshUnits> meshUnitsFromName(std::string_view name);

/// The reference for a successful registration `scanned` of `file` (read in `units`) onto
/// `level`. Fingerprints the file; nullopt (with *error) if it cannot be read any more.
std::optional<ScannedSurfaceRef> scannedSurfaceRef(const std::string& level,
                                                   const std::filesystem::path& file,
                                                   const ScannedVertebra& scanned,
                                                   const std::string& importedUtc,
                                                   std::string* error = nullptr);

/// Why a stored scan could not be shown.
enum class ScannedSurfaceProblem { None, FileMissing, FileChanged, Unreadable };

struct ScannedSurfaceLoad {
    std::shared_ptr<const TriMesh> meshLocal; ///< in the level's frame V (m); null on failure
    ScannedSurfaceProblem problem = ScannedSurfaceProblem::None;
    std::string message; ///< names the level and the file; empty on success
    bool ok() const { return meshLocal != nullptr; }
};

/// Re-reads the file of `ref` (a relative path resolved against `baseDir`, the project file's
/// directory), checks it is the file that was registered (size and hash) and places it in the
/// level's frame exactly as the registration did. Never throws for bad input.
ScannedSurfaceLoad loadScannedSurface(const ScannedSurfaceRef& ref,
                                      const std::filesystem::path& baseDir);

/// The mesh the registration produced, recomputed from the imported scan (metres) and the stored
/// placement: identical to ScannedVertebra::meshLocal.
TriMesh placeScan(const TriMesh& scanMetres, const Similarity3d& fileToLevel);

/// The surface of every level of `spine` in its frame V: the scanned one where `scans` holds one
/// for the level's name, else the template mesh at `resolution` (for export and the solid model).
std::vector<std::shared_ptr<const TriMesh>>
levelSurfaces(const SpineAnatomy& spine,
              const std::map<std::string, std::shared_ptr<const TriMesh>>& scans,
              MeshResolution resolution = {});

} // namespace spine::engine
