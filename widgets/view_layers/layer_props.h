// VTK helpers shared by the display layers: engine meshes and poses to VTK (m -> mm), the surface
// actor every layer starts from, colours.
#pragma once

#include "engine/geometry/tri_mesh.h"

#include <QColor>

#include <Eigen/Geometry>

#include <vtkSmartPointer.h>

class vtkActor;
class vtkMatrix4x4;
class vtkPolyData;

namespace spine::widgets {

/// Engine mesh (m) -> VTK polydata (mm), with normals (the mesh's, or computed).
vtkSmartPointer<vtkPolyData> toPolyData(const engine::TriMesh& mesh);
/// X (m) -> VTK matrix (mm).
vtkSmartPointer<vtkMatrix4x4> toVtkMatrix(const Eigen::Isometry3d& X);
/// Translation-only VTK matrix (mm).
vtkSmartPointer<vtkMatrix4x4> translationMatrix(const Eigen::Vector3d& d_mm);
/// A Phong-shaded surface actor of `poly` (no scalar colouring).
vtkSmartPointer<vtkActor> makeSurfaceActor(vtkPolyData* poly);
void setActorColor(vtkActor* actor, const QColor& c);
/// The colour of an actor's property (invalid for null).
QColor actorColorOf(vtkActor* actor);

} // namespace spine::widgets
