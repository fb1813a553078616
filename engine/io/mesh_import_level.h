// Replacing a level's template surface by a scanned one: import (or take) the scan, register it
// onto the template vertebra in the level's frame V, extract its landmarks A-E.
#pragma once

#include "engine/anatomy/spine_anatomy.h"
#include "engine/geometry/spine_meshes.h"
#include "engine/geometry/tri_mesh.h"
#include "engine/io/icp_alignment.h"
#include "engine/io/landmark_extraction.h"
#include "engine/io/mesh_import.h"

#include <array>
#include <filesystem>
#include <string>

namespace spine::engine {

struct ScannedVertebraOptions {
    MeshImportOptions import;
    /// Registration of the scan (source, metres) onto the template (target, frame V). Landmark
    /// pairs, if given, are scan points -> points in V (e.g. the template's A-E).
    SurfaceRegistrationOptions registration;
    /// With registration.estimateScale: place the scan at its own size (the rigid part of the
    /// fit, about the scan's centroid) rather than resized to the template.
    bool keepScannedSize = true;
    LandmarkExtractionOptions landmarks;
    /// Resolution of the template mesh generated for the registration target.
    MeshResolution templateResolution = MeshResolution::coarse();
    /// Refuse a registration whose final point RMS exceeds this (m): the scan is probably not
    /// this level, or the initial alignment failed.
    double maxRms = 0.004;
    /// Refuse a registration that keeps less than this fraction of the scan's points.
    double minInlierFraction = 0.6;
};

/// The replacement for a level's template surface. On failure only `ok`, `message` and the
/// reports filled so far are meaningful; nothing of the caller's is changed either way.
struct ScannedVertebra {
    bool ok = false;
    std::string message;
    TriMesh meshLocal;            ///< the scan in the level's frame V (m, closed, outward)
    ExtractedLandmarks extracted; ///< landmarks of the scan, in V
    Vertebra vertebra;            ///< copy of the level with the scan's landmarks/endplates
    Eigen::Isometry3d X_VS = Eigen::Isometry3d::Identity(); ///< scan (file, metres) -> V
    /// The placement meshLocal was made with (X_VS, or the scaled fit when the scan is resized to
    /// the template): placeScan(scan, fileToLevel) gives meshLocal again.
    Similarity3d fileToLevel;
    double scaleToTemplate = 1; ///< the template's size / the scan's (1 unless estimated)
    std::array<double, 5> landmarkShift{}; ///< |extracted - template| of A-E (m)
    MeshImportReport importReport;
    SurfaceRegistrationResult registration;
};

/// Registers `scan` (metres, closed, outward, any pose) onto `templateLocal` (the level's
/// template surface in V) and extracts its landmarks.
ScannedVertebra scannedVertebraFromMesh(const Vertebra& level, const TriMesh& scan,
                                        const TriMesh& templateLocal,
                                        const ScannedVertebraOptions& options = {});

/// Imports the file (importSurfaceMesh), registers it onto levelMesh(level) and extracts its
/// landmarks.
ScannedVertebra importScannedVertebra(const Vertebra& level, const std::filesystem::path& path,
                                      const ScannedVertebraOptions& options = {});

} // namespace spine::engine
