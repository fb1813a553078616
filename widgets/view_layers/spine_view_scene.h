// What the display layers of SpineView draw from: the spine, its meshes and the pose and display
// state of every level (shared by all layers, owned by the view).
#pragma once

#include "engine/anatomy/spine_anatomy.h"
#include "engine/geometry/spine_mesh_cache.h"

#include <QColor>

#include <Eigen/Geometry>

#include <cstddef>
#include <optional>
#include <vector>

namespace spine::widgets {

/// What is selected in the view: nothing, a level (vertebra, sacrum, pelvis) or a disc.
struct SpineSelection {
    enum class Kind { None, Level, Disc };
    Kind kind = Kind::None;
    int index = -1;

    static SpineSelection none() { return {}; }
    static SpineSelection level(int i) { return {Kind::Level, i}; }
    static SpineSelection disc(int i) { return {Kind::Disc, i}; }
    bool operator==(const SpineSelection&) const = default;
};

/// The scene of a SpineView. The view fills it and tells its layers what changed; the layers only
/// read it. Lengths in metres (engine frame W); the layers draw in millimetres.
struct SpineViewScene {
    engine::SpineAnatomy spine;
    /// The meshes of `spine` (levels in V, discs in W); null before the first spine.
    const engine::SpineMeshes* meshes = nullptr;
    /// Per level: drawn with a scanned surface instead of its template mesh.
    std::vector<bool> scanned;
    /// Per level, the pose it is drawn at (the anatomy pose, or a deformed one); empty before a
    /// spine is set.
    std::vector<Eigen::Isometry3d> displayedPoses;
    /// True while the spine is drawn deformed (results).
    bool deformed = false;
    /// Per level while deformed: in the FE model (levels outside it are drawn faded, the discs
    /// joining them to the model hidden). Empty: every level.
    std::vector<bool> inModel;
    /// Per level: a colour drawn instead of the region colour (a results colour map); empty or
    /// nullopt: the region colour.
    std::vector<std::optional<QColor>> levelColours;

    std::size_t levelCount() const { return spine.vertebrae.size(); }
    /// The pose level `level` is drawn at (identity if out of range).
    Eigen::Isometry3d displayedPose(int level) const;
    /// The pose of level `level` in the anatomy (identity if out of range).
    Eigen::Isometry3d restPose(int level) const;
    /// Drawn faded: outside the FE model while deformed.
    bool outsideModel(int level) const;
    bool isScanned(int level) const;
    /// Poses the scene at the anatomy (undeformed, no colours).
    void resetDisplay();
};

} // namespace spine::widgets
