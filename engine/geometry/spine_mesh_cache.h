// Meshes of a spine that are regenerated only where their inputs changed (per-level re-meshing).
#pragma once

#include "engine/anatomy/spine_anatomy.h"
#include "engine/geometry/spine_meshes.h"
#include "engine/geometry/tri_mesh.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace spine::engine {

/// The meshes of one spine state, as SpineView shows them: every level in its own frame V (place it
/// with the level's X_WV), every disc in the world frame (an empty mesh for a joint such as C1-C2).
/// A mesh that did not change between two updates keeps its pointer.
struct SpineMeshes {
    std::vector<std::shared_ptr<const TriMesh>> levels; ///< per vertebra, in V
    std::vector<std::shared_ptr<const TriMesh>> discs;  ///< per disc, in W
};

/// Returns the meshes of a SpineAnatomy and regenerates only those whose inputs changed since the
/// previous update, comparing the inputs themselves (bit for bit), never pointers:
/// - a level mesh (levelMesh) depends on the level's name, region, dimensions, local landmarks and
///   local endplates, and on the resolution; moving the level does not re-mesh it;
/// - a disc mesh (discMesh) depends on the disc (name, levels, height, width, depth, joint) and on
///   its two vertebrae's facing endplates and relative pose (to 1e-12: a product of world poses,
///   its last bits move with edits elsewhere). It is generated in the frame of the
///   lower vertebra and placed in the world with that vertebra's pose, so a disc whose two
///   vertebrae moved together (an edit lower down the spine) is moved, not re-meshed.
/// A level may show a replacement surface (a scanned vertebra) instead of its template mesh.
/// Not thread-safe; cheap to keep one per view.
class SpineMeshCache {
public:
    explicit SpineMeshCache(MeshResolution resolution = {});

    /// The meshes of `spine`, regenerating what changed since the last call.
    const SpineMeshes& update(const SpineAnatomy& spine);
    const SpineMeshes& meshes() const { return m_meshes; }

    /// Indices of the levels / discs re-meshed by the last update(); discs only moved into place
    /// (their vertebrae moved together) are listed in movedDiscs().
    const std::vector<int>& regeneratedLevels() const { return m_regeneratedLevels; }
    const std::vector<int>& regeneratedDiscs() const { return m_regeneratedDiscs; }
    const std::vector<int>& movedDiscs() const { return m_movedDiscs; }

    /// Shows `meshLocal` (in the level's frame V) for the level named `level` instead of its
    /// template mesh from the next update() on; a null mesh goes back to the template.
    void setLevelReplacement(const std::string& level, std::shared_ptr<const TriMesh> meshLocal);

    MeshResolution resolution() const { return m_resolution; }
    /// Changes the resolution; everything is regenerated at the next update().
    void setResolution(MeshResolution resolution);
    /// Forgets everything: the next update() regenerates every mesh.
    void clear();

private:
    struct LevelEntry {
        std::vector<double> key; ///< every input of levelMesh, flattened
        std::string name;
        int region = -1;
        std::shared_ptr<const TriMesh> replacement;
        std::shared_ptr<const TriMesh> mesh;
    };
    struct DiscEntry {
        std::vector<double> key;      ///< the disc and its vertebrae's facing endplates
        std::vector<double> poseKey;  ///< the upper vertebra's pose relative to the lower one
        std::vector<double> placeKey; ///< the lower vertebra's pose
        std::string name;
        std::shared_ptr<const TriMesh> meshLocal; ///< in the lower vertebra's frame
        std::shared_ptr<const TriMesh> mesh;      ///< in W
    };

    MeshResolution m_resolution;
    std::vector<LevelEntry> m_levels;
    std::vector<DiscEntry> m_discs;
    std::map<std::string, std::shared_ptr<const TriMesh>> m_replacements;
    SpineMeshes m_meshes;
    std::vector<int> m_regeneratedLevels;
    std::vector<int> m_regeneratedDiscs;
    std::vector<int> m_movedDiscs;
};

} // namespace spine::engine
