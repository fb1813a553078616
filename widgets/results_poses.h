// Rigid motions of the spine levels from a solved case, for drawing the deformed spine: the pose of
// every anatomy level after the motion of its body centre, and displacement magnification.
#pragma once

#include "engine/anatomy/spine_anatomy.h"
#include "engine/cases/spine_fe_results.h"

#include <Eigen/Geometry>

#include <vector>

namespace spine::widgets {

/// One pose per level of `anatomy` (same order): X_WV' = T(result) * X_WV, where T is the rigid
/// motion of the level's body centre c0 (initial position = result.position - translation):
/// p -> c0 + translation + exp(rotation) (p - c0). Levels absent from the results (e.g. cervical
/// levels above the model's top level) keep their initial pose. Levels are matched by name.
std::vector<Eigen::Isometry3d> deformedLevelPoses(const engine::SpineAnatomy& anatomy,
                                                  const engine::SpineResults& results);

/// Magnified motion from X0 to X1: origin X0.t + scale (X1.t - X0.t), rotation
/// exp(scale log(R1 R0^T)) R0. scale = 1 gives X1, 0 gives X0.
Eigen::Isometry3d magnifiedPose(const Eigen::Isometry3d& X0, const Eigen::Isometry3d& X1,
                                double scale);

/// Per level of `anatomy`: whether it is in the results (a body of the FE model).
std::vector<bool> levelsInResults(const engine::SpineAnatomy& anatomy,
                                  const engine::SpineResults& results);

/// |translation| (m) of each level of `anatomy` (same order); 0 for levels absent from the results.
std::vector<double> levelDisplacements(const engine::SpineAnatomy& anatomy,
                                       const engine::SpineResults& results);

} // namespace spine::widgets
