// The patient's bone and disc surfaces as files: every level's surface (its scanned surface where
// the project has one, else the template mesh) and every disc, placed in the world frame, in mm,
// for solid meshing (gmsh), CAD or another solver. `spinelab-cli export-surfaces`.
#pragma once

#include "engine/geometry/spine_meshes.h"
#include "engine/project/project.h"

#include <filesystem>
#include <string>
#include <vector>

namespace spine::engine {

struct SurfaceExportOptions {
    enum class Format { Stl, Obj };
    Format format = Format::Stl;
    MeshResolution resolution = MeshResolution::fine(); ///< of template levels and discs
    bool discs = true;                                  ///< also write the discs
    bool overwrite = false; ///< replace existing files (else refuse, writing nothing)
    /// A scan that cannot be read (moved, changed): write the template instead, with a warning,
    /// rather than refuse.
    bool templateIfScanMissing = false;
};

struct ExportedSurface {
    std::string name;           ///< level or disc, e.g. "L3", "L3-L4"
    std::string source;         ///< "template", "scan" or "disc"
    std::filesystem::path file; ///< written
    std::size_t triangles = 0;
};

struct SurfaceExportResult {
    /// Why nothing was written.
    enum class Problem { None, SpineInvalid, ScanUnreadable, FileExists, WriteFailed };
    bool ok = false;
    Problem problem = Problem::None;
    std::string subject; ///< the level (ScanUnreadable) or the file (FileExists, WriteFailed)
    std::string message; ///< why nothing was written (names the file or level); empty when ok
    std::vector<ExportedSurface> files;
    std::vector<std::string> warnings; ///< scans replaced by the template
    std::filesystem::path manifest;    ///< surfaces.json: units, frame, source of every file
};

/// Writes the surfaces of `project` into `outDir` (created if needed): one file per level
/// ("L3.stl") and per disc ("L3-L4.stl"), world frame W (ISB axes), millimetres, and
/// surfaces.json listing them. Scanned surfaces are read from their files (relative ones against
/// `projectDir`). Either everything is written or nothing (existing files, unreadable scans,
/// an unbuildable spine are refused first).
SurfaceExportResult exportSpineSurfaces(const Project& project,
                                        const std::filesystem::path& projectDir,
                                        const std::filesystem::path& outDir,
                                        const SurfaceExportOptions& options = {});

} // namespace spine::engine
