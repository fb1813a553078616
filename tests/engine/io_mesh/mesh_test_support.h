// Test support: small generated meshes, file writers for the formats under test, the default
// spine.
#pragma once

#include "engine/anatomy/spine_anatomy.h"
#include "engine/geometry/spine_meshes.h"
#include "engine/geometry/tri_mesh.h"

#include <filesystem>
#include <string>

namespace spine::engine::test {

/// Axis-aligned cube of edge `size` centred at `centre`, outward, 8 vertices, 12 triangles.
TriMesh cubeMesh(const Eigen::Vector3d& centre, double size);

/// Icosphere of `radius` (subdivided `levels` times), outward.
TriMesh icosphere(double radius, int levels);

/// Writers (coordinates multiplied by `scale`), independent of assimp.
void writeAsciiStl(const TriMesh& m, const std::filesystem::path& p, double scale = 1);
void writeAsciiPly(const TriMesh& m, const std::filesystem::path& p, double scale = 1);
void writeOff(const TriMesh& m, const std::filesystem::path& p, double scale = 1);
void writeBytes(const std::filesystem::path& p, const std::string& bytes);

/// A fresh empty directory under the system temp dir, named after the running test.
std::filesystem::path testDirectory();

/// The default spine (built once).
const SpineAnatomy& defaultSpine();

/// A "scan" of a level: its template surface at `resolution`, `sizeFactor` times its size, placed
/// in a scanner frame by `X_SV` (m), without normals (as a scanner's file has none).
TriMesh scanOf(const Vertebra& v, const Eigen::Isometry3d& X_SV, double sizeFactor = 1.0,
               MeshResolution resolution = MeshResolution::fine());

/// Rotation by `degrees` about `axis` (normalised here).
Eigen::Matrix3d rotationDeg(double degrees, const Eigen::Vector3d& axis);

} // namespace spine::engine::test
