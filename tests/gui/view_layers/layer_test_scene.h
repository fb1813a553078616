// What the display-layer tests share (under Xvfb): the default spine with its meshes in a scene,
// a VTK renderer in an off-screen window of its own (no Qt widget) with a camera on the spine, and
// the context a layer is attached with.
#pragma once

#include "engine/anatomy/spine_anatomy.h"
#include "engine/geometry/spine_mesh_cache.h"
#include "widgets/view_layers/spine_view_layer.h"
#include "widgets/view_layers/spine_view_scene.h"

#include <Eigen/Geometry>

#include <vtkNew.h>

#include <QPointF>

class vtkActor;
class vtkRenderWindow;
class vtkRenderer;

namespace spine::tests {

/// The default spine and its meshes, built once per test program.
const engine::SpineAnatomy& defaultSpine();
const engine::SpineMeshes& defaultMeshes();

/// A scene of the default spine at rest, a renderer (600 x 900 pixels) looking at it from the
/// patient's left (X anterior to screen-left, Y up), and a context on them.
class LayerTestScene {
public:
    LayerTestScene();
    ~LayerTestScene();

    widgets::SpineViewLayerContext context();
    vtkRenderer* renderer() const { return m_renderer; }
    vtkRenderWindow* window() const;
    void render();

    /// Moves level `level` by `d_m` (world, m) in the scene's displayed poses and marks the scene
    /// deformed (the caller then tells the layers: posesChanged()).
    void translateLevel(int level, const Eigen::Vector3d& d_m);
    /// A world point (m) projected to display pixels (origin bottom-left) and to widget pixels
    /// (origin top-left, the context's default).
    Eigen::Vector2d toDisplay(const Eigen::Vector3d& p_W) const;
    QPointF toWidget(const Eigen::Vector3d& p_W) const;
    /// A pointer event at a world point (m).
    widgets::SpineViewPointerEvent eventAt(const Eigen::Vector3d& p_W,
                                           Qt::MouseButton button = Qt::LeftButton) const;
    /// A pointer event at a widget position.
    widgets::SpineViewPointerEvent eventAtWidget(const QPointF& position,
                                                 Qt::MouseButton button = Qt::LeftButton) const;

    int level(const char* name) const { return scene.spine.indexOf(name); }

    widgets::SpineViewScene scene;

private:
    vtkNew<vtkRenderer> m_renderer;
    vtkRenderWindow* m_window = nullptr;
};

/// The pose of an actor's user matrix (m; identity without one).
Eigen::Isometry3d actorPose(vtkActor* actor);
/// The number of props of a renderer.
int propCount(vtkRenderer* renderer);

} // namespace spine::tests
